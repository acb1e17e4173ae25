#include "viewer/methods/split_wedge_passes.h"

#include <glm/gtc/type_ptr.hpp>

#include "viewer/methods/stencil_volumes.h"
#include "viewer/methods/wedge_shading.h"

namespace wedge::viewer {

namespace {

const char* const kHalfVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
uniform mat4 view_projection;
void main() { gl_Position = view_projection * vec4(position, 1.0); }
)";

const char* const kNoColour = R"(#version 450 core
void main() {}
)";

// Thesis 4.2.2 and 6.3 in unit-sphere space: the geoPlane through the edge and p, the
// basePoint (the light's centre projected onto it), the lightPlane through the basePoint
// facing p, the endpoints projected orthogonally onto it; then the disk's E for the
// segment at height |d0| with endpoints -d1 or d1 (same side) and d2.
// Early fragment tests: the stencil is zeroed for every fragment of the half, also those
// the shader discards (a late test would leave their count for the next wedge).
const char* const kHalfFragment = R"(#version 450 core
layout(early_fragment_tests) in;
layout(binding = 0) uniform sampler2D positions;
uniform vec3 light_center;
uniform float light_radius;
uniform vec3 edge_a, edge_b;
uniform float sign_of_half;  // +1 outer (adds), -1 inner (subtracts)
layout(location = 0) out float coverage;
const float kPi = 3.14159265358979;
void main() {
  vec4 surface = texelFetch(positions, ivec2(gl_FragCoord.xy), 0);
  if (isnan(surface.x)) discard;
  float scale = 1.0 / light_radius;
  vec3 p = surface.xyz * scale, c = light_center * scale, a = edge_a * scale, b = edge_b * scale;
  vec3 normal = cross(a - p, b - p);
  if (length(normal) == 0.0) discard;
  normal = normalize(normal);
  float d0 = dot(c - a, normal);
  vec3 base = c - d0 * normal;
  vec3 towards = p - base;
  if (length(towards) == 0.0) discard;
  vec3 light_normal = normalize(towards);
  vec3 to_a = a - dot(a - base, light_normal) * light_normal - base;
  vec3 to_b = b - dot(b - base, light_normal) * light_normal - base;
  float d1 = length(to_a), d2 = length(to_b);
  bool same = dot(to_a, to_b) > 0.0;
  float height = abs(d0);
  if (height >= 1.0) discard;
  float h = sqrt(1.0 - height * height);
  float x1 = same ? d1 : -d1, x2 = d2;
  float lo = clamp(min(x1, x2), -h, h), hi = clamp(max(x1, x2), -h, h);
  float E = (atan(hi, height) - atan(lo, height) - height * (hi - lo)) / (2.0 * kPi);
  if (E <= 0.0) discard;
  coverage = sign_of_half * E;
}
)";

// The common-plane variant: the shared wedge term, signed by the half.
const char* const kCommonPlaneHalfMain = R"(
uniform float sign_of_half;
layout(location = 0) out float coverage;
void main() {
  float sigma;
  coverage = sign_of_half * wedge_term(sigma);
}
)";

}  // namespace

SplitWedgePasses::SplitWedgePasses(const std::optional<CoverageMode>& common_plane)
    : common_plane_(common_plane),
      marker_("wedge half", kHalfVertex, kNoColour),
      shader_("wedge half shading", kHalfVertex,
              common_plane
                  ? wedge_term_fragment_source("uniform int wedge_index;\n", kCommonPlaneHalfMain)
                  : std::string(kHalfFragment)) {
  glCreateVertexArrays(1, &vertex_array_);
}

SplitWedgePasses::~SplitWedgePasses() { glDeleteVertexArrays(1, &vertex_array_); }

void SplitWedgePasses::draw(const std::vector<Wedge>& wedges, const std::vector<size_t>& which,
                            const AssetLight& light, const glm::mat4& view_projection,
                            GLuint positions, MethodCounters& counters) {
  if (which.empty()) return;
  // Every half's triangles in one buffer, as the thesis sent a frame's wedges at once.
  std::vector<std::array<float, 3>> triangles;
  std::vector<std::array<GLint, 4>> ranges;  // outer first, count, inner first, count
  for (size_t w : which) {
    const SplitWedge halves = split_wedge(wedges[w], light.position);
    const auto outer = GLint(triangles.size());
    triangles.insert(triangles.end(), halves.outer.begin(), halves.outer.end());
    const auto inner = GLint(triangles.size());
    triangles.insert(triangles.end(), halves.inner.begin(), halves.inner.end());
    ranges.push_back({outer, inner - outer, inner, GLint(triangles.size()) - inner});
  }
  const Buffer buffer(triangles);
  glVertexArrayVertexBuffer(vertex_array_, 0, buffer.id(), 0, sizeof(float) * 3);
  glVertexArrayAttribFormat(vertex_array_, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vertex_array_, 0, 0);
  glEnableVertexArrayAttrib(vertex_array_, 0);
  glBindVertexArray(vertex_array_);
  glBindTextureUnit(0, positions);
  marker_.use();
  glUniformMatrix4fv(marker_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  shader_.use();
  glUniformMatrix4fv(shader_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  if (common_plane_) {
    set_wedge_term_uniforms(shader_, light, *common_plane_);
  } else {
    glUniform3f(shader_.uniform("light_center"), float(light.position[0]), float(light.position[1]),
                float(light.position[2]));
    glUniform1f(shader_.uniform("light_radius"), float(light.radius));
  }
  for (size_t k = 0; k < which.size(); ++k) {
    const Wedge& wedge = wedges[which[k]];
    if (common_plane_) {
      glUniform1i(shader_.uniform("wedge_index"), GLint(which[k]));
    } else {
      glUniform3f(shader_.uniform("edge_a"), wedge.a[0], wedge.a[1], wedge.a[2]);
      glUniform3f(shader_.uniform("edge_b"), wedge.b[0], wedge.b[1], wedge.b[2]);
    }
    draw_half(ranges[k][0], ranges[k][1], +1.0f, counters);
    draw_half(ranges[k][2], ranges[k][3], -1.0f, counters);
  }
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_CLAMP);
}

// Two draws: mark the pixels whose surface point is inside the half (z-fail count 1),
// then add sign * E on them while zeroing the stencil for the next half.
void SplitWedgePasses::draw_half(GLint first, GLsizei count, float sign, MethodCounters& counters) {
  if (count == 0) return;
  StencilVolumes::begin_zfail_counting();
  marker_.use();
  glDrawArrays(GL_TRIANGLES, first, count);
  ++counters.draw_calls;
  // Every ray that meets a convex half leaves it through one back face.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  shader_.use();
  glUniform1f(shader_.uniform("sign_of_half"), sign);
  glDrawArrays(GL_TRIANGLES, first, count);
  ++counters.draw_calls;
}

}  // namespace wedge::viewer
