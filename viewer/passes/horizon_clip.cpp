#include "viewer/passes/horizon_clip.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>

#include "shader_interface.h"
#include "viewer/camera.h"

namespace wedge::viewer {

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

HorizonClip::HorizonClip()
    : program_("horizon clip", {shaders::horizon_clip_vert, shaders::horizon_clip_geom,
                                shaders::horizon_clip_frag}) {}

void HorizonClip::apply(const GpuScene& scene, const AssetLight& light,
                        const glm::mat4& view_projection, FrameTargets& frame,
                        MethodCounters& counters) const {
  const glm::vec3 eye = eye_of(view_projection);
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
  glBindTextureUnit(gpu::texture_unit::positions, frame.position_texture());
  glBindTextureUnit(gpu::texture_unit::normals, frame.normal_texture());
  program_.use();
  glUniformMatrix4fv(program_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glUniform3f(program_.uniform("light_center"), float(light.position[0]), float(light.position[1]),
              float(light.position[2]));
  glUniform1f(program_.uniform("light_radius"), float(light.radius));
  glUniform3fv(program_.uniform("eye"), 1, glm::value_ptr(eye));
  scene.geometry.draw();
  ++counters.draw_calls;
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
}

}  // namespace wedge::viewer
