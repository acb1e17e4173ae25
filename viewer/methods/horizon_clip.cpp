#include "viewer/methods/horizon_clip.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>

namespace wedge::viewer {

namespace {

const char* const kVertex = R"(#version 450 core
invariant gl_Position;
layout(location = 0) in vec3 position;
uniform mat4 view_projection;
out vec3 world_position;
void main() {
  world_position = position;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

// Keeps a triangle only when its plane passes within the light's radius of the centre.
const char* const kGeometry = R"(#version 450 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 world_position[];
uniform vec3 light_center;
uniform float light_radius;
void main() {
  vec3 n = cross(world_position[1] - world_position[0], world_position[2] - world_position[0]);
  float length_n = length(n);
  if (length_n == 0.0 || abs(dot(n / length_n, light_center - world_position[0])) >= light_radius)
    return;
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
)";

// The same closed form as horizon_fraction() below; the disk's segment for small lights,
// where the cap formula's terms cancel in float.
const char* const kFragment = R"(#version 450 core
layout(binding = 0) uniform sampler2D positions;
layout(binding = 4) uniform sampler2D normals;
uniform vec3 light_center;
uniform float light_radius;
uniform vec3 eye;
layout(location = 0) out float visible;
const float kPi = 3.14159265358979;
float horizon_fraction(float sin_elevation, float sin_max) {
  if (sin_elevation >= sin_max) return 1.0;
  if (sin_elevation <= -sin_max) return 0.0;
  float cos_max = sqrt(1.0 - sin_max * sin_max);
  if (sin_max < 0.05) {
    float t = sin_elevation / sin_max;
    return 1.0 - (acos(t) - t * sqrt(1.0 - t * t)) / kPi;
  }
  float cos_phi = -sin_elevation, sin_phi = sqrt(1.0 - cos_phi * cos_phi);
  float below = 2.0 * (kPi - acos(clamp(cos_phi / sin_max, -1.0, 1.0)) -
                       cos_max * acos(clamp(-cos_phi * cos_max / (sin_phi * sin_max), -1.0, 1.0)));
  float cap = 2.0 * kPi * sin_max * sin_max / (1.0 + cos_max);
  return clamp(1.0 - below / cap, 0.0, 1.0);
}
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 p = texelFetch(positions, pixel, 0).xyz;
  vec3 n = texelFetch(normals, pixel, 0).xyz;
  if (isnan(p.x) || dot(n, n) == 0.0) discard;
  n = normalize(n);
  if (dot(n, eye - p) < 0.0) n = -n;  // the side the eye sees
  vec3 to_light = light_center - p;
  float D = length(to_light);
  if (D <= light_radius) discard;
  float v = horizon_fraction(dot(n, to_light) / D, light_radius / D);
  if (v >= 1.0) discard;
  visible = v;
}
)";

}  // namespace

double horizon_fraction(double sin_elevation, double sin_max) {
  if (sin_elevation >= sin_max) return 1;
  if (sin_elevation <= -sin_max) return 0;
  const double pi = std::numbers::pi;
  const double cos_max = std::sqrt(1 - sin_max * sin_max);
  // The cone's cap has angular radius theta_max; the horizon is the hemisphere around n,
  // whose centre lies at angle phi from the cap's, cos(phi) = -sin(elevation) (the part
  // below the plane is the cap's overlap with the hemisphere around -n).
  const double cos_phi = -sin_elevation, sin_phi = std::sqrt(1 - cos_phi * cos_phi);
  const double below =
      2 * (pi - std::acos(std::clamp(cos_phi / sin_max, -1.0, 1.0)) -
           cos_max * std::acos(std::clamp(-cos_phi * cos_max / (sin_phi * sin_max), -1.0, 1.0)));
  const double cap = 2 * pi * (1 - cos_max);
  return std::clamp(1 - below / cap, 0.0, 1.0);
}

HorizonClip::HorizonClip() : program_("horizon clip", kVertex, kFragment, kGeometry) {}

void HorizonClip::apply(const GpuScene& scene, const AssetLight& light,
                        const glm::mat4& view_projection, FrameTargets& frame,
                        MethodCounters& counters) const {
  // The eye: view_projection maps it to (0, 0, c, 0), so it is the inverse image of +z.
  const glm::dvec4 eye = glm::inverse(glm::dmat4(view_projection)) * glm::dvec4(0, 0, 1, 0);
  frame.target_intensity();
  glEnable(GL_BLEND);
  glBlendEquation(GL_MIN);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GEQUAL);  // the visible surface (reversed depth), nudged nearer below
  glDepthMask(GL_FALSE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1, 1);
  glBindTextureUnit(0, frame.position_texture());
  glBindTextureUnit(4, frame.normal_texture());
  program_.use();
  glUniformMatrix4fv(program_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glUniform3f(program_.uniform("light_center"), float(light.position[0]), float(light.position[1]),
              float(light.position[2]));
  glUniform1f(program_.uniform("light_radius"), float(light.radius));
  glUniform3f(program_.uniform("eye"), float(eye.x / eye.w), float(eye.y / eye.w),
              float(eye.z / eye.w));
  scene.geometry.draw();
  ++counters.draw_calls;
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
}

}  // namespace wedge::viewer
