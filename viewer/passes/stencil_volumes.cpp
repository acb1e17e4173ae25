#include "viewer/passes/stencil_volumes.h"

#include <glm/gtc/type_ptr.hpp>

#include "shader_interface.h"
#include "viewer/camera.h"

namespace wedge::viewer {

StencilVolumes::StencilVolumes()
    : volume_("shadow volume", {shaders::shadow_volume_vert, shaders::no_colour_frag}),
      counted_("shadow volume count", {shaders::shadow_volume_vert, shaders::volume_count_frag}),
      lit_facing_("lit pixels", {shaders::full_screen_vert, shaders::lit_facing_frag}) {
  glCreateVertexArrays(1, &empty_vertex_array_);
}

// A face of a volume at the surface's depth counts as behind it (z-fail's depth test
// fails for it). A cap that is the lit surface's own face is at its depth exactly; a
// shadow proxy's face that meets the render surface (a vertex the sink held, a contact
// kept at full detail) is another triangle through the same points, and rounds to a
// depth a step nearer or farther at random: a lit pixel counted once in shadow. So the
// proxies' volumes are drawn a few steps of float depth (glPolygonOffset's units, the
// primitive's own depth resolution; no slope term, which would move the volumes' sides,
// seen edge-on, by far more) farther, which settles those ties the way exact coincidence
// does. Only theirs: the other casters' volumes keep their exact ties, such as a wall's
// sides in the plane of a light's centre (the courtyard's lamp), whose rule the offset
// would change.
void StencilVolumes::draw_volumes(const GpuScene& scene, const std::vector<std::uint32_t>& casters,
                                  MethodCounters& counters) {
  std::vector<std::uint32_t> exact, proxied;
  for (std::uint32_t caster : casters)
    (scene.asset->meshes[caster].lod ? proxied : exact).push_back(caster);
  if (!exact.empty()) {
    counters.shadow_volume_triangles += scene.draw_shadow_meshes(exact);
    ++counters.draw_calls;
  }
  if (!proxied.empty()) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, -kTieUnits);  // reversed depth: lower is farther
    counters.shadow_volume_triangles += scene.draw_shadow_meshes(proxied);
    ++counters.draw_calls;
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
}

StencilVolumes::~StencilVolumes() { glDeleteVertexArrays(1, &empty_vertex_array_); }

void StencilVolumes::begin_zfail_counting() {
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // in front of the surface (reversed depth)
  glDepthMask(GL_FALSE);
  glEnable(GL_DEPTH_CLAMP);
  glDisable(GL_CULL_FACE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
  glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
}

void StencilVolumes::use_volumes(const Program& program, const GpuScene& scene,
                                 const AssetLight& light, const glm::mat4& view_projection,
                                 const glm::dvec3& offset) {
  program.use();
  glUniformMatrix4fv(program.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glUniform3f(program.uniform("light"), float(light.position[0] + offset.x),
              float(light.position[1] + offset.y), float(light.position[2] + offset.z));
  glUniform1f(program.uniform("range"), float(scene.extrusion_length(light)));
}

void StencilVolumes::count_into_stencil(const GpuScene& scene, const AssetLight& light,
                                        const std::vector<std::uint32_t>& casters,
                                        const glm::mat4& view_projection,
                                        MethodCounters& counters) {
  glDisable(GL_BLEND);
  begin_zfail_counting();
  use_volumes(volume_, scene, light, view_projection);
  draw_volumes(scene, casters, counters);
  glDisable(GL_DEPTH_CLAMP);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void StencilVolumes::full_screen(const Program& program, MethodCounters& counters) const {
  glDisable(GL_DEPTH_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  program.use();
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ++counters.draw_calls;
}

void StencilVolumes::write_where_unshadowed(const AssetLight& light,
                                            const glm::mat4& view_projection, FrameTargets& frame,
                                            MethodCounters& counters) {
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glBindTextureUnit(gpu::texture_unit::positions, frame.position_texture());
  glBindTextureUnit(gpu::texture_unit::normals, frame.normal_texture());
  lit_facing_.use();
  glUniform3f(lit_facing_.uniform("light_center"), float(light.position[0]),
              float(light.position[1]), float(light.position[2]));
  glUniform3fv(lit_facing_.uniform("eye"), 1, glm::value_ptr(eye_of(view_projection)));
  full_screen(lit_facing_, counters);
  glDisable(GL_STENCIL_TEST);
}

void StencilVolumes::sum_hard_shadows(const GpuScene& scene, const AssetLight& light,
                                      const std::vector<std::uint32_t>& casters,
                                      const glm::mat4& view_projection, FrameTargets& frame,
                                      MethodCounters& counters) {
  begin_coverage(frame);
  add_volume_counts(scene, light, casters, view_projection, counters);
}

void StencilVolumes::add_volume_counts(const GpuScene& scene, const AssetLight& light,
                                       const std::vector<std::uint32_t>& casters,
                                       const glm::mat4& view_projection, MethodCounters& counters,
                                       const Program* program, const glm::dvec3& reference_offset) {
  if (casters.empty()) return;
  // z-fail in the float buffer: the faces at or behind the surface are the ones a
  // GREATER depth test fails, so LEQUAL passes exactly the stencil's dpfail set.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_DEPTH_CLAMP);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  use_volumes(program != nullptr ? *program : counted_, scene, light, view_projection,
              reference_offset);
  draw_volumes(scene, casters, counters);
  glDisable(GL_DEPTH_CLAMP);
}

void StencilVolumes::begin_coverage(FrameTargets& frame) {
  frame.begin_intensity(1.0f);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);  // destination - source
  glBlendFunc(GL_ONE, GL_ONE);
}

void StencilVolumes::end_coverage() {
  glDisable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDepthMask(GL_TRUE);
}

}  // namespace wedge::viewer
