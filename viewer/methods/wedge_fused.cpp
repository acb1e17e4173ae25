// `wedge-fused`, beyond the thesis: soft shadow volumes that fuse occluders and see every
// silhouette from the pixel, by depth-complexity sampling (Laine, Aila, Assarsson,
// Lehtinen and Akenine-Moeller 2005; Forest, Barthe and Paulin 2008), exactly as lutgen's
// `common-fused` computes it (docs/scenes.md section 10). Per light:
//  1. the hard shadow volumes' z-fail count DC(O), blended in float into a target of its
//     own (exact for integers), cast from the reference point O' a hair off the centre;
//  2. every potential silhouette's wedge: where the edge is a silhouette from the pixel's
//     point it adds sigma_e E_e to the float buffer (the exact mean of 1 - DC over the
//     light, no single-silhouette error) and marks the pixel with its caster, or complex
//     where a second caster, or one of more than one layer, crosses the light;
//  3. a full-screen pass that marks the complex pixels in the stencil, then the same
//     wedges again, which the early stencil test keeps to complex pixels: each changes the
//     depth of the light samples beyond it, packed as four signed 8-bit counters per uint
//     (integer atomics, order-independent);
//  4. a full-screen resolve that takes DC(O) off the buffer and, at complex pixels, adds
//     the samples' mean excess max(DC - 1, 0), then clears what it read.
// Where one caster of one layer alone crosses the light no samples are taken, and the
// answer is exact (the proof is in lutgen/fused_coverage.h). Six draws per light with the
// horizon clip, whatever the scene.
#include <algorithm>
#include <glm/geometric.hpp>
#include <memory>

#include "core/errors.h"
#include "lutgen/light_samples.h"
#include "shader_interface.h"
#include "viewer/asset_planar_light.h"
#include "viewer/fused_wedges.h"
#include "viewer/methods/factories.h"
#include "viewer/methods/horizon_clip.h"
#include "viewer/methods/prepared_wedges.h"
#include "viewer/methods/stencil_volumes.h"
#include "viewer/methods/wedge_shading.h"

namespace wedge::viewer {

namespace {

// The per-pixel marks (R32UI) as an image, cleared to 0 when made (the resolve leaves it
// at 0 after each light).
class MarkImage {
 public:
  MarkImage(int width, int height) {
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_R32UI, width, height);
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearTexImage(texture_, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, zero);
  }
  ~MarkImage() { glDeleteTextures(1, &texture_); }
  MarkImage(const MarkImage&) = delete;
  MarkImage& operator=(const MarkImage&) = delete;
  void bind(GLuint unit) const {
    glBindImageTexture(unit, texture_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  }

 private:
  GLuint texture_ = 0;
};

// The per-frame-size state: DC(O) in a float target over the frame's depth (additive
// blending counts exactly in float), and the marks and packed sample counters, zero
// between lights (the resolve clears what it reads).
struct FusedTargets {
  FusedTargets(const FrameTargets& frame, int words)
      : width(frame.width()),
        height(frame.height()),
        marks(frame.width(), frame.height()),
        counters(std::vector<std::uint32_t>(size_t(width) * size_t(height) * size_t(words), 0)) {
    glCreateTextures(GL_TEXTURE_2D, 1, &centre_count);
    glTextureStorage2D(centre_count, 1, GL_R32F, width, height);
    glCreateFramebuffers(1, &framebuffer);
    glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, centre_count, 0);
    glNamedFramebufferRenderbuffer(framebuffer, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                   frame.depth_stencil());
  }
  ~FusedTargets() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &centre_count);
  }
  FusedTargets(const FusedTargets&) = delete;
  FusedTargets& operator=(const FusedTargets&) = delete;
  int width, height;
  GLuint centre_count = 0, framebuffer = 0;
  MarkImage marks;
  Buffer counters;
};

class WedgeFused : public ShadowMethod {
 public:
  WedgeFused(const CoverageMode& coverage, bool horizon, FusedSampling sampling)
      : sampling_(sampling),
        horizon_(horizon ? std::make_unique<HorizonClip>() : nullptr),
        marking_("wedge-fused wedges", shaders::wedge_fused_frag, coverage),
        sampling_pass_("wedge-fused samples", shaders::wedge_fused_samples_frag, coverage),
        centre_count_("wedge-fused centre count",
                      {shaders::shadow_volume_vert, shaders::volume_count_frag}),
        mark_stencil_("wedge-fused complex pixels",
                      {shaders::full_screen_vert, shaders::fused_mark_stencil_frag}),
        resolve_("wedge-fused resolve", {shaders::full_screen_vert, shaders::fused_resolve_frag}) {
    glCreateVertexArrays(1, &empty_vertex_array_);
    const int k = sampling.samples;
    if (k < 8 || k > gpu::fused::max_samples || (k & (k - 1)) != 0)
      throw UsageError("--fused-samples " + std::to_string(k) + ": expected 8, 16, 32, 64 or 128");
  }

  ~WedgeFused() override { glDeleteVertexArrays(1, &empty_vertex_array_); }
  WedgeFused(const WedgeFused&) = delete;
  WedgeFused& operator=(const WedgeFused&) = delete;

  void prepare(const GpuScene& scene) override {
    lights_.clear();
    for (std::uint32_t light = 0; light < scene.asset->lights.size(); ++light) {
      const AssetLight& asset_light = scene.asset->lights[light];
      FusedWedges wedges =
          fused_wedges_for_light(*scene.asset, light, scene.wedge_reach(asset_light));
      // lutgen's samples, the same code common-fused runs: the unit disk of a sphere
      // light, or the rectangle through its texture's inverse distribution.
      const std::vector<glm::dvec2> samples =
          asset_light.shape == "rect"
              ? planar_light_samples(planar_light_of(asset_light), sampling_.samples)
              : disk_samples(sampling_.samples);
      std::vector<float> flat;
      for (const glm::dvec2& s : samples) flat.insert(flat.end(), {float(s.x), float(s.y)});
      lights_.push_back({Buffer(wedges.wedges), Buffer(wedges.info), wedges.first_of_mesh,
                         std::move(flat), asset_light.shape == "rect"});
    }
  }

  void render_light(const GpuScene& scene, std::uint32_t light_index,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    const AssetLight& light = scene.asset->lights[light_index];
    const PreparedLight& prepared = lights_[light_index];
    FusedTargets& targets = targets_for(frame);
    targets.marks.bind(gpu::image_unit::fused_marks);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::fused_counters,
                     targets.counters.id());
    // 1. DC(O) into its own float target over the frame's depth; the intensity buffer
    // starts at 1, the stencil at 0.
    StencilVolumes::begin_coverage(frame);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.framebuffer);
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(targets.framebuffer, GL_COLOR, 0, zero);
    glBlendEquation(GL_FUNC_ADD);
    const glm::dvec3 offset = reference_offset(light);
    volumes_.add_volume_counts(scene, light, casters, view_projection, counters, &centre_count_,
                               offset);
    frame.target_intensity();
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    const std::vector<WedgeRange> ranges = kept_ranges(prepared, casters);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::wedges, prepared.wedges.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::fused_edges,
                     prepared.info.id());
    // 2. The exact terms of the silhouettes from each pixel, and the marks.
    draw_wedges(marking_, scene, light_index, view_projection, frame, ranges, prepared, counters);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    // 3. The samples' depths, at complex pixels only: marked in the stencil first, so the
    // sample pass's early stencil test drops every other fragment unshaded.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    mark_stencil_.use();
    glBindVertexArray(empty_vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++counters.draw_calls;
    draw_wedges(sampling_pass_, scene, light_index, view_projection, frame, ranges, prepared,
                counters, /*complex_pixels_only=*/true);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    // 4. Resolve.
    resolve_.use();
    set_counter_uniforms(resolve_, frame);
    glBindTextureUnit(gpu::texture_unit::centre_count, targets.centre_count);
    volumes_.full_screen(resolve_, counters);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    // The sphere's horizon; a rectangle's is the planar clip's (render.cpp).
    if (horizon_ && light.shape != "rect")
      horizon_->apply(scene, light, view_projection, frame, counters);
    StencilVolumes::end_coverage();
  }

 private:
  struct PreparedLight {
    Buffer wedges, info;
    std::vector<size_t> first_of_mesh;
    std::vector<float> samples;  ///< x, y per light sample, in the light's frame
    bool planar = false;         ///< a rectangle: samples are not turned per pixel
  };

  // O' - O: the reference point, 1e-4 of the light's size from its centre in a direction
  // no scene face is built along, so that no face plane holds it exactly and the volumes'
  // count, the sides and the terms all see one point on one side of every plane (a face
  // whose plane holds the centre would otherwise be counted lit or unlit by a tie rule,
  // wrong for some receivers either way: a box top grazed by the light, a wall's inner
  // face). Moving O by 1e-4 of the light changes any visible fraction by at most about
  // that much.
  static glm::dvec3 reference_offset(const AssetLight& light) {
    const double size =
        light.shape == "rect" ? std::min(light.half_size[0], light.half_size[1]) : light.radius;
    return 1e-4 * size *
           glm::normalize(glm::dvec3(0.5773502691896258, 0.6546536707079771, 0.4879500364742666));
  }

  // The wedges of the kept casters as the fewest runs: one when every caster is kept.
  static std::vector<WedgeRange> kept_ranges(const PreparedLight& light,
                                             const std::vector<std::uint32_t>& casters) {
    std::vector<WedgeRange> ranges;
    for (std::uint32_t mesh : casters) {
      const size_t first = light.first_of_mesh[mesh], count = light.first_of_mesh[mesh + 1] - first;
      if (count == 0) continue;
      if (!ranges.empty() && ranges.back().first + ranges.back().count == first)
        ranges.back().count += count;
      else
        ranges.push_back({first, count});
    }
    return ranges;
  }

  void set_counter_uniforms(const Program& program, const FrameTargets& frame) const {
    glUniform1i(program.uniform("fused_samples"), sampling_.samples);
    glUniform1i(program.uniform("fused_words"), sampling_.samples / 4);
    glUniform1i(program.uniform("frame_width"), frame.width());
  }

  void draw_wedges(const WedgeShader& shader, const GpuScene& scene, std::uint32_t light_index,
                   const glm::mat4& view_projection, const FrameTargets& frame,
                   const std::vector<WedgeRange>& ranges, const PreparedLight& light,
                   MethodCounters& counters, bool complex_pixels_only = false) const {
    if (ranges.empty()) return;
    shader.begin(scene, light_index, view_projection, frame);
    if (complex_pixels_only) {  // the stencil marks them (begin turned the test off)
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_EQUAL, 1, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    glBindTextureUnit(gpu::texture_unit::normals, frame.normal_texture());
    set_counter_uniforms(shader.program(), frame);
    // A square is not symmetric under turns, nor a texture: a planar light's samples stay.
    glUniform1i(shader.program().uniform("fused_pattern"),
                sampling_.rotated && !light.planar ? gpu::fused::rotated : gpu::fused::fixed);
    glUniform2fv(shader.program().uniform("fused_light_samples"), GLsizei(sampling_.samples),
                 light.samples.data());
    const glm::dvec3 offset = reference_offset(scene.asset->lights[light_index]);
    glUniform3f(shader.program().uniform("reference_offset"), float(offset.x), float(offset.y),
                float(offset.z));
    for (const WedgeRange& range : ranges) {
      if (!complex_pixels_only) counters.wedges += range.count;  // each wedge once
      shader.draw(range.first, range.count, counters);
    }
    shader.end();
  }

  FusedTargets& targets_for(const FrameTargets& frame) {
    if (!targets_ || targets_->width != frame.width() || targets_->height != frame.height())
      targets_ = std::make_unique<FusedTargets>(frame, sampling_.samples / 4);
    return *targets_;
  }

  FusedSampling sampling_;
  StencilVolumes volumes_;
  std::unique_ptr<HorizonClip> horizon_;
  WedgeShader marking_, sampling_pass_;
  Program centre_count_, mark_stencil_, resolve_;
  std::vector<PreparedLight> lights_;
  std::unique_ptr<FusedTargets> targets_;
  GLuint empty_vertex_array_ = 0;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_wedge_fused(const MethodSettings& settings) {
  return std::make_unique<WedgeFused>(settings.coverage, settings.horizon, settings.fused);
}

}  // namespace wedge::viewer
