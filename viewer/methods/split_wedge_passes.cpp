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

void SplitWedgePasses::draw(const Wedge& wedge, size_t wedge_index, const AssetLight& light,
                            const glm::mat4& view_projection, GLuint positions,
                            MethodCounters& counters) {
  glBindTextureUnit(0, positions);
  const SplitWedge halves = split_wedge(wedge, light.position);
  draw_half(halves.outer, +1.0f, wedge, wedge_index, light, view_projection, counters);
  draw_half(halves.inner, -1.0f, wedge, wedge_index, light, view_projection, counters);
}

// Two draws: mark the pixels whose surface point is inside the half (z-fail count 1),
// then add sign * E on them while zeroing the stencil for the next half.
void SplitWedgePasses::draw_half(const std::vector<std::array<float, 3>>& triangles, float sign,
                                 const Wedge& wedge, size_t wedge_index, const AssetLight& light,
                                 const glm::mat4& view_projection, MethodCounters& counters) {
  if (triangles.empty()) return;
  const Buffer positions(triangles);
  glVertexArrayVertexBuffer(vertex_array_, 0, positions.id(), 0, sizeof(float) * 3);
  glVertexArrayAttribFormat(vertex_array_, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vertex_array_, 0, 0);
  glEnableVertexArrayAttrib(vertex_array_, 0);
  glBindVertexArray(vertex_array_);
  const auto count = GLsizei(triangles.size());

  StencilVolumes::begin_zfail_counting();
  marker_.use();
  glUniformMatrix4fv(marker_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glDrawArrays(GL_TRIANGLES, 0, count);
  ++counters.draw_calls;

  // Every ray that meets a convex half leaves it through one back face.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  shader_.use();
  glUniformMatrix4fv(shader_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  if (common_plane_) {
    set_wedge_term_uniforms(shader_, light, *common_plane_);
    glUniform1i(shader_.uniform("wedge_index"), GLint(wedge_index));
  } else {
    glUniform3f(shader_.uniform("light_center"), float(light.position[0]), float(light.position[1]),
                float(light.position[2]));
    glUniform1f(shader_.uniform("light_radius"), float(light.radius));
    glUniform3f(shader_.uniform("edge_a"), wedge.a[0], wedge.a[1], wedge.a[2]);
    glUniform3f(shader_.uniform("edge_b"), wedge.b[0], wedge.b[1], wedge.b[2]);
  }
  glUniform1f(shader_.uniform("sign_of_half"), sign);
  glDrawArrays(GL_TRIANGLES, 0, count);
  ++counters.draw_calls;
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_CLAMP);
}

}  // namespace wedge::viewer
