#include "viewer/methods/wedge_shading.h"

#include <glm/gtc/type_ptr.hpp>

#include "shader_interface.h"
#include "viewer/methods/planar_clip.h"

namespace wedge::viewer {

void set_wedge_term_uniforms(const Program& program, const GpuScene& scene,
                             std::uint32_t light_index, const CoverageMode& coverage) {
  const AssetLight& light = scene.asset->lights[light_index];
  glUniform3f(program.uniform("light_center"), float(light.position[0]), float(light.position[1]),
              float(light.position[2]));
  glUniform1f(program.uniform("light_radius"), float(light.radius));
  const bool rect = light.shape == "rect";
  glUniform1i(program.uniform("light_shape"),
              rect ? gpu::light_shape::rect : gpu::light_shape::sphere);
  if (rect) set_light_plane_uniforms(program, light);
  const CoverageMode::ForLight mode =
      coverage.for_light(light, scene.light_tables[light_index].get());
  glUniform1i(program.uniform("coverage_mode"), mode.shader_mode);
  if (mode.table != nullptr) mode.table->bind(program);
}

WedgeShader::WedgeShader(const std::string& name, const shaders::StageSource& fragment,
                         const CoverageMode& coverage)
    : coverage_(coverage), program_(name, {shaders::wedge_hull_vert, fragment}) {
  glCreateVertexArrays(1, &vertex_array_);
}

WedgeShader::~WedgeShader() { glDeleteVertexArrays(1, &vertex_array_); }

void WedgeShader::begin(const GpuScene& scene, std::uint32_t light_index,
                        const glm::mat4& view_projection, const FrameTargets& frame) const {
  glBindTextureUnit(gpu::texture_unit::positions, frame.position_texture());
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
  set_wedge_term_uniforms(program_, scene, light_index, coverage_);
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
