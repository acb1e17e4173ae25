#include "viewer/passes/wedge_shading.h"

#include <glm/gtc/type_ptr.hpp>

#include "shader_interface.h"

namespace wedge::viewer {

WedgeShader::WedgeShader(const std::string& name, const shaders::StageSource& fragment,
                         const CoverageMode& coverage, const shaders::StageSource& vertex)
    : coverage_(coverage), programs_(name, {vertex, fragment}) {
  glCreateVertexArrays(1, &vertex_array_);
}

WedgeShader::~WedgeShader() { glDeleteVertexArrays(1, &vertex_array_); }

void WedgeShader::begin(const GpuScene& scene, std::uint32_t light_index,
                        const glm::mat4& view_projection, const FrameTargets& frame) {
  glBindTextureUnit(gpu::texture_unit::positions, frame.position_texture());
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);  // at or behind the surface (reversed depth)
  glDepthMask(GL_FALSE);
  glEnable(GL_DEPTH_CLAMP);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glBindVertexArray(vertex_array_);
  current_ = &programs_.use(scene, light_index, coverage_);
  glUniformMatrix4fv(current_->uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
}

void WedgeShader::draw(size_t first, size_t count, MethodCounters& counters) const {
  if (count == 0) return;
  glUniform1i(current_->uniform("first_wedge"), GLint(first));
  glDrawArraysInstanced(GL_TRIANGLES, 0, 36, GLsizei(count));
  ++counters.draw_calls;
}

void WedgeShader::end() const {
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_CLAMP);
}

}  // namespace wedge::viewer
