// `wedge-thesis`: the original penumbra-wedge algorithm, kept as the baseline (thesis 4.1,
// 4.2.2, 4.3.3; [AAM03]). Each wedge is split by its hard-shadow plane into an inner and
// an outer half; per half, a z-fail stencil pass finds the pixels whose surface point
// lies inside it and a second pass adds (outer) or subtracts (inner) that edge's E,
// evaluated with the thesis's per-edge lightPlane projection: four draws per wedge, on
// top of the hard-shadow count of the stencil volumes.
#include <glm/gtc/type_ptr.hpp>
#include <memory>

#include "viewer/gl/program.h"
#include "viewer/methods/method_factory.h"
#include "viewer/methods/stencil_volumes.h"
#include "viewer/wedges.h"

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
const char* const kHalfFragment = R"(#version 450 core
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

class WedgeThesis : public ShadowMethod {
 public:
  WedgeThesis()
      : marker_("wedge-thesis half", kHalfVertex, kNoColour),
        shader_("wedge-thesis shading", kHalfVertex, kHalfFragment) {
    glCreateVertexArrays(1, &vertex_array_);
  }
  ~WedgeThesis() override { glDeleteVertexArrays(1, &vertex_array_); }

  std::string name() const override { return "wedge-thesis"; }

  void render_light(const GpuScene& scene, std::uint32_t light_index,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    const AssetLight& light = scene.asset->lights[light_index];
    volumes_.sum_hard_shadows(scene, light, casters, view_projection, frame, counters);
    // The hard-shadow count is in colour now; the stencil is free for the half-wedges.
    glClearNamedFramebufferiv(frame.framebuffer(), GL_STENCIL, 0, std::array<GLint, 1>{0}.data());
    const std::vector<Wedge> wedges =
        wedges_for_light(*scene.asset, light_index, casters, scene.wedge_reach(light));
    counters.wedges += wedges.size();
    glBindTextureUnit(0, frame.position_texture());
    for (const Wedge& wedge : wedges) {
      const SplitWedge halves = split_wedge(wedge, light.position);
      draw_half(halves.outer, +1.0f, wedge, light, view_projection, counters);
      draw_half(halves.inner, -1.0f, wedge, light, view_projection, counters);
    }
    volumes_.resolve_coverage(frame, counters);
  }

 private:
  // Two draws: mark the pixels whose surface point is inside the half (z-fail count 1),
  // then add sign * E on them while zeroing the stencil for the next half.
  void draw_half(const std::vector<std::array<float, 3>>& triangles, float sign, const Wedge& wedge,
                 const AssetLight& light, const glm::mat4& view_projection,
                 MethodCounters& counters) {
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
    glUniform3f(shader_.uniform("light_center"), float(light.position[0]), float(light.position[1]),
                float(light.position[2]));
    glUniform1f(shader_.uniform("light_radius"), float(light.radius));
    glUniform3f(shader_.uniform("edge_a"), wedge.a[0], wedge.a[1], wedge.a[2]);
    glUniform3f(shader_.uniform("edge_b"), wedge.b[0], wedge.b[1], wedge.b[2]);
    glUniform1f(shader_.uniform("sign_of_half"), sign);
    glDrawArrays(GL_TRIANGLES, 0, count);
    ++counters.draw_calls;
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_CLAMP);
  }

  StencilVolumes volumes_;
  Program marker_, shader_;
  GLuint vertex_array_ = 0;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_wedge_thesis() { return std::make_unique<WedgeThesis>(); }

}  // namespace wedge::viewer
