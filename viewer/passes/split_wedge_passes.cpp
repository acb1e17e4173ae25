#include "viewer/passes/split_wedge_passes.h"

#include <glm/gtc/type_ptr.hpp>

#include "shader_interface.h"
#include "viewer/passes/stencil_volumes.h"
#include "viewer/passes/wedge_shading.h"

namespace wedge::viewer {

SplitWedgePasses::SplitWedgePasses(const std::optional<CoverageMode>& common_plane)
    : common_plane_(common_plane),
      marker_("wedge half", {shaders::wedge_half_vert, shaders::no_colour_frag}),
      shading_("wedge half shading",
               {shaders::wedge_half_vert,
                common_plane ? shaders::wedge_half_common_frag : shaders::wedge_half_thesis_frag}) {
  glCreateVertexArrays(1, &vertex_array_);
}

SplitWedgePasses::~SplitWedgePasses() { glDeleteVertexArrays(1, &vertex_array_); }

void SplitWedgePasses::prepare(const GpuScene& scene, const PreparedWedges& wedges,
                               const std::function<bool(const WedgeLoop&)>& needs_halves) {
  if (common_plane_)
    shading_.build_for(scene, *common_plane_);
  else
    shading_.variant(gpu::light_shape::sphere, gpu::coverage::disk);
  halves_.clear();
  for (std::uint32_t light = 0; light < scene.asset->lights.size(); ++light) {
    const LightWedges& light_wedges = wedges.of(light);
    std::vector<std::array<float, 3>> triangles;
    LightHalves halves;
    halves.ranges.resize(light_wedges.wedges.size(), {0, 0, 0, 0});
    for (const WedgeLoop& loop : light_wedges.loops) {
      if (needs_halves && !needs_halves(loop)) continue;
      for (size_t w = loop.first; w < loop.first + loop.count; ++w) {
        const SplitWedge split =
            split_wedge(light_wedges.wedges[w], scene.asset->lights[light].position);
        const auto outer = GLint(triangles.size());
        triangles.insert(triangles.end(), split.outer.begin(), split.outer.end());
        const auto inner = GLint(triangles.size());
        triangles.insert(triangles.end(), split.inner.begin(), split.inner.end());
        halves.ranges[w] = {outer, inner - outer, inner, GLint(triangles.size()) - inner};
      }
    }
    halves.triangles = Buffer(triangles);
    halves_.push_back(std::move(halves));
  }
}

void SplitWedgePasses::draw(const GpuScene& scene, std::uint32_t light_index,
                            const std::vector<size_t>& which, const PreparedWedges& wedges,
                            const glm::mat4& view_projection, GLuint positions,
                            MethodCounters& counters) {
  if (which.empty()) return;
  const AssetLight& light = scene.asset->lights[light_index];
  const LightHalves& halves = halves_[light_index];
  glVertexArrayVertexBuffer(vertex_array_, 0, halves.triangles.id(), 0, sizeof(float) * 3);
  glVertexArrayAttribFormat(vertex_array_, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vertex_array_, 0, 0);
  glEnableVertexArrayAttrib(vertex_array_, 0);
  glBindVertexArray(vertex_array_);
  glBindTextureUnit(gpu::texture_unit::positions, positions);
  marker_.use();
  glUniformMatrix4fv(marker_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  if (common_plane_) {
    shader_ = &shading_.use(scene, light_index, *common_plane_);
  } else {  // the thesis's own projection, of a sphere light's disk
    shader_ = &shading_.variant(gpu::light_shape::sphere, gpu::coverage::disk);
    shader_->use();
    glUniform3f(shader_->uniform("light_center"), float(light.position[0]),
                float(light.position[1]), float(light.position[2]));
    glUniform1f(shader_->uniform("light_radius"), float(light.radius));
  }
  glUniformMatrix4fv(shader_->uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  for (size_t w : which) {
    const Wedge& wedge = wedges.of(light_index).wedges[w];
    if (common_plane_) {
      glUniform1i(shader_->uniform("wedge_index"), GLint(w));
    } else {
      glUniform3f(shader_->uniform("edge_a"), wedge.a[0], wedge.a[1], wedge.a[2]);
      glUniform3f(shader_->uniform("edge_b"), wedge.b[0], wedge.b[1], wedge.b[2]);
    }
    const std::array<GLint, 4>& range = halves.ranges[w];
    draw_half(range[0], range[1], +1.0f, counters);
    draw_half(range[2], range[3], -1.0f, counters);
  }
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_CLAMP);
}

// Two draws: mark the pixels whose surface point is inside the half (z-fail count 1),
// then add sign * E on them while zeroing the stencil for the next half.
void SplitWedgePasses::draw_half(GLint first, GLsizei count, float sign, MethodCounters& counters) {
  if (count == 0) return;
  StencilVolumes::begin_zfail_counting();
  marker_.use();
  glDrawArrays(GL_TRIANGLES, first, count);
  ++counters.draw_calls;
  // Every ray that meets a convex half leaves it through one back face.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  shader_->use();
  glUniform1f(shader_->uniform("sign_of_half"), sign);
  glDrawArrays(GL_TRIANGLES, first, count);
  ++counters.draw_calls;
}

}  // namespace wedge::viewer
