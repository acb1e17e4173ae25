#include "viewer/methods/wedge_shading.h"

#include <glm/gtc/type_ptr.hpp>

namespace wedge::viewer {

const char* const kWedgeBufferGlsl = R"(
struct Wedge { vec4 a, b, witness; vec4 hull[8]; vec4 planes[6]; };
layout(std430, binding = 0) readonly buffer Wedges { Wedge wedges[]; };
)";

namespace {

const char* const kWedgeVertex = R"(
uniform mat4 view_projection;
uniform int first_wedge;
flat out int wedge_index;
const int kBox[36] = int[36](0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                             2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5);
void main() {
  wedge_index = first_wedge + gl_InstanceID;
  gl_Position = view_projection * vec4(wedges[wedge_index].hull[kBox[gl_VertexID]].xyz, 1.0);
}
)";

// Early fragment tests: the depth test runs before the shader, which writes no depth.
const char* const kFragmentHead = "#version 450 core\nlayout(early_fragment_tests) in;\n";

const char* const kWedgeTerm = R"(
uniform int coverage_mode;  // 0 disk, 1 solid angle, 2 sphere3d table, 3 ama4d table
layout(binding = 0) uniform sampler2D positions;
uniform vec3 light_center;
uniform float light_radius;
const float kPi = 3.14159265358979;
float wedge_term(out float sigma) {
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
  } else if (coverage_mode == 3) {
    // The 4D table takes the endpoints clipped to the light along L (which leaves E as
    // it is, LUT-CONVENTIONS 1).
    float h = sqrt(1.0 - d0 * d0);
    vec2 foot = A - dot(A, direction) * direction;
    E = ama4d_edge_term(foot + clamp(dot(A, direction), -h, h) * direction,
                        foot + clamp(dot(B, direction), -h, h) * direction);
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
  // through p and the edge, which the edge's lit face marks. A tie (O in that plane, as
  // on a face whose plane holds the light's centre) counts as inner: the same symbolic
  // perturbation as the facing test's "coplanar is back-facing" (thesis 6.5), which moves
  // the light into every face plane's caster side, so the stencil's count agrees
  // (LUT-CONVENTIONS 1, exact ties).
  vec3 normal = cross(a - p, b - p);
  float light_side = dot(normal, light_center - p), caster_side = dot(normal, wedges[wedge_index].witness.xyz - p);
  sigma = light_side * caster_side >= 0.0 ? 1.0 : -1.0;
  return E;
}
)";

}  // namespace

std::string wedge_term_fragment_source(const char* index_declaration, const char* main_body) {
  return std::string(kFragmentHead) + kCoverageLookupGlsl + kWedgeBufferGlsl + index_declaration +
         kWedgeTerm + main_body;
}

void set_wedge_term_uniforms(const Program& program, const AssetLight& light,
                             const CoverageMode& coverage) {
  glUniform3f(program.uniform("light_center"), float(light.position[0]), float(light.position[1]),
              float(light.position[2]));
  glUniform1f(program.uniform("light_radius"), float(light.radius));
  glUniform1i(program.uniform("coverage_mode"), coverage.shader_mode());
  if (coverage.table != nullptr) coverage.table->bind(program);
}

WedgeShader::WedgeShader(const std::string& name, const char* main_body,
                         const CoverageMode& coverage)
    : coverage_(coverage),
      program_(name, std::string("#version 450 core\n") + kWedgeBufferGlsl + kWedgeVertex,
               wedge_term_fragment_source("flat in int wedge_index;\n", main_body)) {
  glCreateVertexArrays(1, &vertex_array_);
}

WedgeShader::~WedgeShader() { glDeleteVertexArrays(1, &vertex_array_); }

void WedgeShader::upload(const std::vector<Wedge>& wedges) {
  wedges_ = Buffer(wedges);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, wedges_.id());
}

void WedgeShader::begin(const AssetLight& light, const glm::mat4& view_projection,
                        const FrameTargets& frame) const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, wedges_.id());
  glBindTextureUnit(0, frame.position_texture());
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);  // at or behind the surface (reversed depth)
  glDepthMask(GL_FALSE);
  glEnable(GL_DEPTH_CLAMP);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glBindVertexArray(vertex_array_);
  program_.use();
  glUniformMatrix4fv(program_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  set_wedge_term_uniforms(program_, light, coverage_);
}

void WedgeShader::draw(size_t first, size_t count, MethodCounters& counters) const {
  if (count == 0) return;
  glUniform1i(program_.uniform("first_wedge"), GLint(first));
  glDrawArraysInstanced(GL_TRIANGLES, 0, 36, GLsizei(count));
  ++counters.draw_calls;
}

void WedgeShader::end() const {
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_CLAMP);
}

}  // namespace wedge::viewer
