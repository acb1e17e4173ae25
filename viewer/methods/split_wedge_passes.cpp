#include "viewer/methods/split_wedge_passes.h"

#include <glm/gtc/type_ptr.hpp>

#include "shader_interface.h"
#include "viewer/methods/stencil_volumes.h"
#include "viewer/methods/wedge_shading.h"

namespace wedge::viewer {

SplitWedgePasses::SplitWedgePasses(const std::optional<CoverageMode>& common_plane)
    : common_plane_(common_plane),
      marker_("wedge half", {shaders::wedge_half_vert, shaders::no_colour_frag}),
      shader_("wedge half shading",
              {shaders::wedge_half_vert,
               common_plane ? shaders::wedge_half_common_frag : shaders::wedge_half_thesis_frag}) {
  glCreateVertexArrays(1, &vertex_array_);
}

SplitWedgePasses::~SplitWedgePasses() { glDeleteVertexArrays(1, &vertex_array_); }

void SplitWedgePasses::draw(const std::vector<Wedge>& wedges, const std::vector<size_t>& which,
                            const AssetLight& light, const glm::mat4& view_projection,
                            GLuint positions, MethodCounters& counters) {
  if (which.empty()) return;
  // Every half's triangles in one buffer, as the thesis sent a frame's wedges at once.
  std::vector<std::array<float, 3>> triangles;
  std::vector<std::array<GLint, 4>> ranges;  // outer first, count, inner first, count
  for (size_t w : which) {
    const SplitWedge halves = split_wedge(wedges[w], light.position);
    const auto outer = GLint(triangles.size());
    triangles.insert(triangles.end(), halves.outer.begin(), halves.outer.end());
    const auto inner = GLint(triangles.size());
    triangles.insert(triangles.end(), halves.inner.begin(), halves.inner.end());
    ranges.push_back({outer, inner - outer, inner, GLint(triangles.size()) - inner});
  }
  const Buffer buffer(triangles);
  glVertexArrayVertexBuffer(vertex_array_, 0, buffer.id(), 0, sizeof(float) * 3);
  glVertexArrayAttribFormat(vertex_array_, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vertex_array_, 0, 0);
  glEnableVertexArrayAttrib(vertex_array_, 0);
  glBindVertexArray(vertex_array_);
  glBindTextureUnit(gpu::texture_unit::positions, positions);
  marker_.use();
  glUniformMatrix4fv(marker_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  shader_.use();
  glUniformMatrix4fv(shader_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  if (common_plane_) {
    set_wedge_term_uniforms(shader_, light, *common_plane_);
  } else {
    glUniform3f(shader_.uniform("light_center"), float(light.position[0]), float(light.position[1]),
                float(light.position[2]));
    glUniform1f(shader_.uniform("light_radius"), float(light.radius));
  }
  for (size_t k = 0; k < which.size(); ++k) {
    const Wedge& wedge = wedges[which[k]];
    if (common_plane_) {
      glUniform1i(shader_.uniform("wedge_index"), GLint(which[k]));
    } else {
      glUniform3f(shader_.uniform("edge_a"), wedge.a[0], wedge.a[1], wedge.a[2]);
      glUniform3f(shader_.uniform("edge_b"), wedge.b[0], wedge.b[1], wedge.b[2]);
    }
    draw_half(ranges[k][0], ranges[k][1], +1.0f, counters);
    draw_half(ranges[k][2], ranges[k][3], -1.0f, counters);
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
  shader_.use();
  glUniform1f(shader_.uniform("sign_of_half"), sign);
  glDrawArrays(GL_TRIANGLES, first, count);
  ++counters.draw_calls;
}

}  // namespace wedge::viewer
