// `wedge-batched`, beyond the thesis: soft shadows from penumbra wedges with every wedge of
// a light in one instanced draw call, coverage summed in a 32-bit float buffer with
// additive blending (modern GL lifts the 8-bit limits of thesis 4.3.2), the common-plane
// projection and the analytic disk term E of LUT-CONVENTIONS section 1 in the shader:
//   C = [O inside P] - sum_e sigma_e E_e,   visible fraction = 1 - clamp(C, 0, 1).
// [O inside P] is the z-fail stencil count of the `hard` volumes (per loop, added), and
// sigma_e is decided per pixel from the plane through the pixel's point and the edge:
// the same plane whose crossing flips the stencil count, so the hard-shadow and the
// penumbra classifications agree (thesis 4.3.3) without splitting the wedges.
#include <glm/gtc/type_ptr.hpp>
#include <memory>

#include "viewer/coverage_table.h"
#include "viewer/gl/program.h"
#include "viewer/methods/method_factory.h"
#include "viewer/methods/stencil_volumes.h"
#include "viewer/wedges.h"

namespace wedge::viewer {

namespace {

// Each instance is one wedge; its 36 vertices draw the 12 triangles of its hull box.
const char* const kWedgeVertex = R"(#version 450 core
struct Wedge { vec4 a, b, witness; vec4 hull[8]; vec4 planes[6]; };
layout(std430, binding = 0) readonly buffer Wedges { Wedge wedges[]; };
uniform mat4 view_projection;
flat out int wedge_index;
const int kBox[36] = int[36](0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                             2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5);
void main() {
  wedge_index = gl_InstanceID;
  gl_Position = view_projection * vec4(wedges[gl_InstanceID].hull[kBox[gl_VertexID]].xyz, 1.0);
}
)";

// Every pixel of the hull's far side (back faces, so each view ray counts once, also with
// the eye inside a hull) adds -sigma_e E_e for the surface point it shows. Where the far
// side lies in front of the surface, the point is outside the hull: the early depth test
// (thesis 4.1.3) drops those fragments before the shader runs.
const char* const kWedgeFragmentHead = "#version 450 core\nlayout(early_fragment_tests) in;\n";
const char* const kWedgeFragmentBody = R"(
struct Wedge { vec4 a, b, witness; vec4 hull[8]; vec4 planes[6]; };
uniform int coverage_mode;  // 0 disk, 1 solid angle, 2 table
layout(std430, binding = 0) readonly buffer Wedges { Wedge wedges[]; };
layout(binding = 0) uniform sampler2D positions;
uniform vec3 light_center;
uniform float light_radius;
flat in int wedge_index;
layout(location = 0) out float coverage;
const float kPi = 3.14159265358979;
void main() {
  vec4 surface = texelFetch(positions, ivec2(gl_FragCoord.xy), 0);
  if (isnan(surface.x)) discard;
  vec3 p = surface.xyz;
  // Points in front of the hull's near side are outside it too: six plane tests are much
  // cheaper than the term they save.
  for (int face = 0; face < 6; ++face) {
    vec4 plane = wedges[wedge_index].planes[face];
    if (dot(plane.xyz, p) + plane.w > 1e-4) discard;
  }
  vec3 a = wedges[wedge_index].a.xyz, b = wedges[wedge_index].b.xyz;
  vec3 to_light = light_center - p;
  float D = length(to_light);
  if (D <= light_radius) discard;
  vec3 w = to_light / D;
  // Only the part of the edge in front of p (towards the light) can occlude it.
  float da = dot(a - p, w), db = dot(b - p, w), near = 1e-6 * D;
  if (da <= near && db <= near) discard;
  if (da < near) { a = mix(a, b, (near - da) / (db - da)); da = near; }
  if (db < near) { b = mix(b, a, (near - db) / (da - db)); db = near; }
  // Common plane (LUT-CONVENTIONS 6): central projection onto the plane through the light
  // centre normal to w, scaled by the tangent cone's radius rho to the unit disk.
  vec3 helper = abs(w.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0);
  vec3 u = normalize(cross(w, helper)), v = cross(w, u);
  float rho = light_radius * D / sqrt(D * D - light_radius * light_radius);
  vec3 qa = p + (a - p) * (D / da) - light_center, qb = p + (b - p) * (D / db) - light_center;
  vec2 A = vec2(dot(qa, u), dot(qa, v)) / rho, B = vec2(dot(qb, u), dot(qb, v)) / rho;
  // E for the unit disk (LUT-CONVENTIONS 1): positions along the line from the foot of
  // the perpendicular from O, clamped to the chord.
  vec2 direction = B - A;
  float len = length(direction);
  if (len == 0.0) discard;
  direction /= len;
  float d0 = abs(A.x * direction.y - A.y * direction.x);
  if (d0 >= 1.0) discard;
  float E;
  if (coverage_mode == 2) {
    E = table_edge_term(d0, dot(A, direction), dot(B, direction));
  } else {
    float h = sqrt(1.0 - d0 * d0);
    float lo = clamp(min(dot(A, direction), dot(B, direction)), -h, h);
    float hi = clamp(max(dot(A, direction), dot(B, direction)), -h, h);
    if (coverage_mode == 1) {
      // The cap in solid angle (lutgen/cap_edge_term.h, derived there), written without
      // cancellation: psi - asin(k sin psi) through one atan.
      float tan_cone = light_radius / sqrt(D * D - light_radius * light_radius);
      float s2 = d0 * d0 * tan_cone * tan_cone, k = inversesqrt(1.0 + s2), one_minus_k2 = s2 * k * k;
      float t2 = tan_cone * tan_cone, cos_max = inversesqrt(1.0 + t2);
      float one_minus_cos = t2 * cos_max * cos_max / (1.0 + cos_max);
      float psi_a = atan(lo, d0), psi_b = atan(hi, d0);
      float deficit = 0.0;
      for (int end = 0; end < 2; ++end) {
        float psi = end == 0 ? psi_b : psi_a, sp = sin(psi), cp = cos(psi);
        float ca = sqrt(max(0.0, 1.0 - k * k * sp * sp));
        float part = atan(sp * one_minus_k2 / (ca + k * cp), cp * ca + k * sp * sp);
        deficit += end == 0 ? part : -part;
      }
      E = clamp(((psi_b - psi_a) - deficit / one_minus_cos) / (2.0 * kPi), 0.0, 0.5);
    } else {
      E = (atan(hi, d0) - atan(lo, d0) - d0 * (hi - lo)) / (2.0 * kPi);
    }
  }
  if (E <= 0.0) discard;
  // sigma_e = +1 when O is on the loop's inner side: the caster's side of the plane
  // through p and the edge, which the edge's lit face marks.
  vec3 normal = cross(a - p, b - p);
  float light_side = dot(normal, light_center - p), caster_side = dot(normal, wedges[wedge_index].witness.xyz - p);
  float sigma = light_side * caster_side > 0.0 ? 1.0 : -1.0;
  coverage = -sigma * E;
}
)";

std::string wedge_fragment_source() {
  return std::string(kWedgeFragmentHead) + kCoverageLookupGlsl + kWedgeFragmentBody;
}

class WedgeBatched : public ShadowMethod {
 public:
  explicit WedgeBatched(const CoverageMode& coverage)
      : coverage_(coverage),
        wedges_("wedge-batched wedges", kWedgeVertex, wedge_fragment_source()) {}

  std::string name() const override { return "wedge-batched"; }

  void render_light(const GpuScene& scene, std::uint32_t light_index,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    const AssetLight& light = scene.asset->lights[light_index];
    // [O inside P], summed over loops, then every wedge of the light in one draw.
    volumes_.sum_hard_shadows(scene, light, casters, view_projection, frame, counters);
    // Every wedge of the light in one instanced draw.
    const std::vector<Wedge> wedges =
        wedges_for_light(*scene.asset, light_index, casters, scene.wedge_reach(light));
    counters.wedges += wedges.size();
    if (!wedges.empty()) {
      const Buffer buffer(wedges);
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer.id());
      glBindTextureUnit(0, frame.position_texture());
      glDisable(GL_STENCIL_TEST);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_GEQUAL);
      glDepthMask(GL_FALSE);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_FRONT);
      wedges_.use();
      glUniformMatrix4fv(wedges_.uniform("view_projection"), 1, GL_FALSE,
                         glm::value_ptr(view_projection));
      glUniform3f(wedges_.uniform("light_center"), float(light.position[0]),
                  float(light.position[1]), float(light.position[2]));
      glUniform1f(wedges_.uniform("light_radius"), float(light.radius));
      const bool table = coverage_.kind == CoverageMode::Kind::table && coverage_.table != nullptr;
      glUniform1i(wedges_.uniform("coverage_mode"),
                  table                                               ? 2
                  : coverage_.kind == CoverageMode::Kind::solid_angle ? 1
                                                                      : 0);
      if (table) {
        CoverageTable& lookup = *coverage_.table;
        lookup.upload();
        glBindTextureUnit(1, lookup.texture());
        glUniform1i(wedges_.uniform("param"), lookup.param_id());
        glUniform3f(wedges_.uniform("dims"), float(lookup.dims().n0), float(lookup.dims().n1),
                    float(lookup.dims().n2));
      }
      glBindVertexArray(volumes_.empty_vertex_array());
      glEnable(GL_DEPTH_CLAMP);
      glDrawArraysInstanced(GL_TRIANGLES, 0, 36, GLsizei(wedges.size()));
      glDisable(GL_DEPTH_CLAMP);
      ++counters.draw_calls;
      glDisable(GL_CULL_FACE);
    }
    volumes_.resolve_coverage(frame, counters);
  }

 private:
  CoverageMode coverage_;
  StencilVolumes volumes_;
  Program wedges_;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_wedge_batched(const CoverageMode& coverage) {
  return std::make_unique<WedgeBatched>(coverage);
}

}  // namespace wedge::viewer
