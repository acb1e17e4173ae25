#include "viewer/passes/planar_clip.h"

#include <glm/gtc/type_ptr.hpp>

#include "shader_interface.h"
#include "viewer/camera.h"
#include "viewer_shaders.h"

namespace wedge::viewer {

void set_light_plane_uniforms(const Program& program, const AssetLight& light) {
  glUniform3f(program.uniform("light_u"), float(light.axis_u[0]), float(light.axis_u[1]),
              float(light.axis_u[2]));
  glUniform3f(program.uniform("light_v"), float(light.axis_v[0]), float(light.axis_v[1]),
              float(light.axis_v[2]));
  glUniform2f(program.uniform("light_half_size"), float(light.half_size[0]),
              float(light.half_size[1]));
}

PlanarClip::PlanarClip()
    : uniform_light_("planar light clip", {shaders::full_screen_vert, shaders::planar_clip_frag},
                     "#define PLANAR_CLIP_UNIFORM_LIGHT 1\n"),
      textured_light_("planar light clip", {shaders::full_screen_vert, shaders::planar_clip_frag},
                      "#define PLANAR_CLIP_UNIFORM_LIGHT 0\n") {
  glCreateVertexArrays(1, &vertex_array_);
}

PlanarClip::~PlanarClip() { glDeleteVertexArrays(1, &vertex_array_); }

void PlanarClip::apply(const AssetLight& light, const glm::mat4& view_projection,
                       FrameTargets& frame, MethodCounters& counters) const {
  const glm::vec3 eye = eye_of(view_projection);
  frame.target_intensity();
  glEnable(GL_BLEND);
  glBlendEquation(GL_MIN);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glBindTextureUnit(gpu::texture_unit::positions, frame.position_texture());
  glBindTextureUnit(gpu::texture_unit::normals, frame.normal_texture());
  const Program& program = light.texture.png.empty() ? uniform_light_ : textured_light_;
  program.use();
  glUniform3f(program.uniform("light_center"), float(light.position[0]), float(light.position[1]),
              float(light.position[2]));
  set_light_plane_uniforms(program, light);
  glUniform3fv(program.uniform("eye"), 1, glm::value_ptr(eye));
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ++counters.draw_calls;
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
}

}  // namespace wedge::viewer
