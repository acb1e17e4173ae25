// `wedge-loop`: the per-loop algorithm of thesis 4.4. Each convex silhouette loop is
// drawn on its own: its caster's hard shadow counted into a LoopBuffer, all its wedges (not
// split) in one draw that adds the signed E and flags "the light's centre is outside this
// edge", then the coverageTransfer pass (thesis 6.4) turns the LoopBuffer into the loop's
// coverage and adds it to the light-intensity buffer:
//   penumbra (some wedge wrote):  C = [no edge saw the centre outside] - sum sigma_e E_e
//   elsewhere:                    C = the caster's volume count (its umbra)
// (and where the loop is not convex as seen from the pixel, the count plus the sum).
// For a convex loop the first line is exact: O is inside P iff it is inside every edge
// with E > 0 (an edge with O outside it and E > 0 always exists when O is outside and
// some E > 0, or the sum could not vanish), and every such edge's wedge is drawn since the
// hull holds every point where E > 0. So the hard-shadow and penumbra classifications
// come from the same shader (4.4), with no split wedges.
//
// The loop's hard shadow must be its own, but the volume is a caster's whole volume, so
// a caster with several loops, and any non-convex loop, falls back to the per-wedge split
// halves of `wedge-thesis` over the volumes' count, with the same E as the per-loop
// wedges. Each loop's clear and passes are scissored to its screen box, the optimisation
// the thesis suggests.
#include <memory>

#include "meshprep/shadow_bounds.h"
#include "shader_interface.h"
#include "viewer/methods/factories.h"
#include "viewer/passes/horizon_clip.h"
#include "viewer/passes/prepared_wedges.h"
#include "viewer/passes/split_wedge_passes.h"
#include "viewer/passes/stencil_volumes.h"
#include "viewer/passes/wedge_shading.h"
#include "viewer/scene/culling.h"

namespace wedge::viewer {

namespace {

class WedgeLoopMethod : public ShadowMethod {
 public:
  WedgeLoopMethod(const CoverageMode& coverage, bool horizon)
      : horizon_(horizon ? std::make_unique<HorizonClip>() : nullptr),
        halves_(coverage),
        shader_("wedge-loop wedges", shaders::wedge_loop_frag, coverage),
        transfer_("wedge-loop coverage transfer",
                  {shaders::full_screen_vert, shaders::coverage_transfer_frag}) {}

  void prepare(const GpuScene& scene) override {
    wedges_.prepare(scene);
    shader_.prepare(scene);
    // Only the loops the per-loop rule cannot take go through the split halves.
    halves_.prepare(scene, wedges_, [](const WedgeLoop& loop) { return !takes_per_loop(loop); });
  }

  void render_light(const GpuScene& scene, std::uint32_t light_index,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    const AssetLight& light = scene.asset->lights[light_index];
    const LightWedges& wedges = wedges_.of(light_index);
    const std::vector<size_t> kept = wedges_.kept_loops(light_index, casters);
    std::vector<bool> per_loop_mesh(scene.asset->meshes.size(), false);
    for (size_t loop : kept) {
      counters.wedges += wedges.loops[loop].count;
      if (takes_per_loop(wedges.loops[loop])) per_loop_mesh[wedges.loops[loop].mesh] = true;
    }
    std::vector<std::uint32_t> counted_casters;
    for (std::uint32_t mesh : casters)
      if (!per_loop_mesh[mesh]) counted_casters.push_back(mesh);

    // The fallback: the volume count of the other casters, then their split wedges (the
    // stencil is still clear for them).
    volumes_.sum_hard_shadows(scene, light, counted_casters, view_projection, frame, counters);
    wedges_.bind(light_index);
    std::vector<size_t> split_loops;
    for (size_t loop : kept)
      if (!takes_per_loop(wedges.loops[loop])) split_loops.push_back(loop);
    halves_.draw(scene, light_index, wedges_.wedges_of_loops(light_index, split_loops), wedges_,
                 view_projection, frame.position_texture(), counters);

    for (size_t loop : kept)
      if (takes_per_loop(wedges.loops[loop]))
        render_loop(scene, light_index, wedges, wedges.loops[loop], view_projection, frame,
                    counters);
    // The sphere's horizon; a rectangle's is the planar clip's (render.cpp).
    if (horizon_ && light.shape != AssetLightShape::rect)
      horizon_->apply(scene, light, view_projection, frame, counters);
    StencilVolumes::end_coverage();
  }

 private:
  static bool takes_per_loop(const WedgeLoop& loop) {
    return loop.convex && loop.loops_of_mesh == 1;
  }

  // Thesis 4.4 steps 2a to 2e for one loop; three draw calls.
  void render_loop(const GpuScene& scene, std::uint32_t light_index, const LightWedges& wedges,
                   const WedgeLoop& loop, const glm::mat4& view_projection, FrameTargets& frame,
                   MethodCounters& counters) {
    const AssetLight& light = scene.asset->lights[light_index];
    const ScreenRect rect = screen_rect(loop_box(scene, light, wedges, loop), view_projection,
                                        frame.width(), frame.height());
    if (rect.width <= 0 || rect.height <= 0) return;
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x, rect.y, rect.width, rect.height);
    frame.target_loop_buffer();
    const float zero[] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(frame.framebuffer(), GL_COLOR, 0, zero);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    // (b) The caster's hard shadow: its volume count (0 or 1 for a caster of one loop)
    // into the first channel.
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    volumes_.add_volume_counts(scene, light, {loop.mesh}, view_projection, counters);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // (c) The loop's wedges, whole, in one draw, summed into the LoopBuffer.
    shader_.begin(scene, light_index, view_projection, frame);
    shader_.draw(loop.first, loop.count, counters);
    shader_.end();
    // (d, e) The coverage transfer: the loop's C taken off the light-intensity buffer.
    frame.target_intensity();
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glTextureBarrier();
    glBindTextureUnit(gpu::texture_unit::positions, frame.position_texture());
    glBindTextureUnit(gpu::texture_unit::loop_buffer, frame.loop_buffer_texture());
    transfer_.use();
    glUniform1i(transfer_.uniform("first_wedge"), GLint(loop.first));
    glUniform1i(transfer_.uniform("wedge_count"), GLint(loop.count));
    glUniform3f(transfer_.uniform("light_center"), float(light.position[0]),
                float(light.position[1]), float(light.position[2]));
    glUniform1i(transfer_.uniform("per_loop_inside"), light.shape == AssetLightShape::rect ? 0 : 1);
    volumes_.full_screen(transfer_, counters);
    glDisable(GL_SCISSOR_TEST);
  }

  // Where the loop can change a pixel: its caster's shadow volume (thesis 5.2's bound,
  // made conservative) and its wedges, within the receivers' box.
  static Aabb loop_box(const GpuScene& scene, const AssetLight& light, const LightWedges& wedges,
                       const WedgeLoop& loop) {
    Aabb box = meshprep::extruded_shadow_bounds(scene.asset->meshes[loop.mesh].bounds,
                                                light.position, scene.extrusion_length(light));
    for (size_t w = loop.first; w < loop.first + loop.count; ++w)
      for (const auto& corner : wedges.wedges[w].hull)
        box.add(std::array<double, 3>{corner[0], corner[1], corner[2]});
    const Aabb receivers = scene.wedge_reach(light).receivers;
    for (size_t axis = 0; axis < 3; ++axis) {
      box.min[axis] = std::max(box.min[axis], receivers.min[axis]);
      box.max[axis] = std::min(box.max[axis], receivers.max[axis]);
    }
    return box;
  }

  StencilVolumes volumes_;
  std::unique_ptr<HorizonClip> horizon_;
  PreparedWedges wedges_;
  SplitWedgePasses halves_;
  WedgeShader shader_;
  Program transfer_;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_wedge_loop(const MethodSettings& settings) {
  return std::make_unique<WedgeLoopMethod>(settings.coverage, settings.horizon);
}

}  // namespace wedge::viewer
