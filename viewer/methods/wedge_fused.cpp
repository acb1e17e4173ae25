// `wedge-fused`, beyond the thesis: soft shadow volumes that fuse occluders and see every
// silhouette from the pixel, by depth-complexity sampling (Laine, Aila, Assarsson,
// Lehtinen and Akenine-Moeller 2005; Forest, Barthe and Paulin 2008), exactly as lutgen's
// `common-fused` computes it (docs/scenes.md section 10). Per light:
//  1. the hard shadow volumes' z-fail count DC(O), cast from the reference point O' a
//     hair off the centre, blended in float (exact for integers) into a target of its own
//     and, at once, off the light's buffer;
//  2. every potential silhouette's wedge, drawn once: where the edge is a silhouette from
//     the pixel's point and crosses the light it adds sigma_e E_e to the buffer (the exact
//     mean of 1 - DC over the light, no single-silhouette error), joins the pixel's list
//     of edges, and marks the pixel with its caster, or as complex where a second caster,
//     or one of more than one layer, crosses the light; the first fragment to make a pixel
//     complex lists the pixel;
//  3. a compute pass over the complex pixels alone: the light samples' depths from the
//     pixel's edges, and their mean excess max(DC - 1, 0) added to the buffer.
// Where one caster of one layer alone crosses the light no samples are taken, and the
// answer is exact (the proof is in lutgen/fused_coverage.h). Three draws and a dispatch
// per light with the horizon clip, whatever the scene.
#include <algorithm>
#include <glm/geometric.hpp>
#include <memory>

#include "core/errors.h"
#include "lutgen/asset_planar_light.h"
#include "lutgen/light_samples.h"
#include "shader_interface.h"
#include "viewer/geometry/potential_silhouette_wedges.h"
#include "viewer/methods/factories.h"
#include "viewer/passes/horizon_clip.h"
#include "viewer/passes/prepared_wedges.h"
#include "viewer/passes/stencil_volumes.h"
#include "viewer/passes/wedge_shading.h"
#include "viewer/passes/wedge_term_programs.h"

namespace wedge::viewer {

namespace {

// A per-pixel R32UI image: the list heads, or the marks.
class PixelImage {
 public:
  PixelImage(int width, int height) {
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_R32UI, width, height);
  }
  ~PixelImage() { glDeleteTextures(1, &texture_); }
  PixelImage(const PixelImage&) = delete;
  PixelImage& operator=(const PixelImage&) = delete;
  /// Sets every pixel to 0.
  void clear() const {
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearTexImage(texture_, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, zero);
  }
  void bind(GLuint unit) const {
    glBindImageTexture(unit, texture_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  }

 private:
  GLuint texture_ = 0;
};

// The pool of list nodes (fused_lists.glsl): the count, the capacity, then two words per
// node.
class NodePool {
 public:
  explicit NodePool(std::uint32_t capacity) : capacity_(capacity) {
    std::vector<std::uint32_t> words(2 + 2 * size_t(capacity), 0);
    words[1] = capacity;
    buffer_ = Buffer(words);
  }
  std::uint32_t capacity() const { return capacity_; }
  GLuint id() const { return buffer_.id(); }
  /// Sets the count to 0, for the next light.
  void reset() const {
    const std::uint32_t zero = 0;
    glClearNamedBufferSubData(buffer_.id(), GL_R32UI, 0, sizeof zero, GL_RED_INTEGER,
                              GL_UNSIGNED_INT, &zero);
  }
  /// The nodes the last light asked for, written or not (waits for its passes).
  std::uint32_t asked() const {
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::uint32_t count = 0;
    glGetNamedBufferSubData(buffer_.id(), 0, sizeof count, &count);
    return count;
  }

 private:
  std::uint32_t capacity_;
  Buffer buffer_;
};

// The per-frame-size state: DC(O) in a float target over the frame's depth (additive
// blending counts exactly in float), drawn to beside the frame's own light buffer; the
// list heads and marks, cleared per light; the node pool; and the complex pixels' list,
// which holds each pixel at most once.
struct FusedTargets {
  FusedTargets(const FrameTargets& frame, double nodes_per_pixel, std::uint32_t most_nodes)
      : max_nodes(most_nodes),
        width(frame.width()),
        height(frame.height()),
        heads(frame.width(), frame.height()),
        marks(frame.width(), frame.height()),
        nodes(std::make_unique<NodePool>(
            std::uint32_t(std::clamp(nodes_per_pixel * double(width) * double(height),
                                     std::min(1024.0, double(max_nodes)), double(max_nodes))))),
        complex_pixels(std::vector<std::uint32_t>(1 + size_t(width) * size_t(height), 0)) {
    glCreateTextures(GL_TEXTURE_2D, 1, &centre_count);
    glTextureStorage2D(centre_count, 1, GL_R32F, width, height);
    glCreateFramebuffers(1, &framebuffer);
    glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, centre_count, 0);
    const GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(framebuffer, 2, both);
  }
  // The frame's light buffer and depth beside DC(O), attached again for every light: a
  // method outlives the frames it draws into (the window makes one per frame), and a new
  // frame's objects may even reuse a deleted one's names.
  void attach(const FrameTargets& frame) const {
    glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT1, frame.intensity_texture(), 0);
    glNamedFramebufferRenderbuffer(framebuffer, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                   frame.depth_stencil());
  }
  ~FusedTargets() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &centre_count);
  }
  FusedTargets(const FusedTargets&) = delete;
  FusedTargets& operator=(const FusedTargets&) = delete;
  std::uint32_t max_nodes;  ///< FusedSampling::max_list_nodes
  int width, height;
  GLuint centre_count = 0, framebuffer = 0;
  PixelImage heads, marks;
  std::unique_ptr<NodePool> nodes;
  Buffer complex_pixels;
};

class WedgeFused : public ShadowMethod {
 public:
  WedgeFused(const CoverageMode& coverage, bool horizon, FusedSampling sampling)
      : coverage_(coverage),
        sampling_(sampling),
        horizon_(horizon ? std::make_unique<HorizonClip>() : nullptr),
        wedge_pass_("wedge-fused wedges", shaders::wedge_fused_frag, coverage,
                    shaders::wedge_fused_hull_vert),
        centre_count_("wedge-fused centre count",
                      {shaders::shadow_volume_vert, shaders::fused_volume_count_frag}),
        sample_pass_("wedge-fused samples", {shaders::fused_samples_comp}) {
    const int k = sampling.samples;
    if (k < 8 || k > gpu::fused::max_samples || (k & (k - 1)) != 0)
      throw UsageError("--fused-samples " + std::to_string(k) + ": expected 8, 16, 32, 64 or 128");
  }

  void prepare(const GpuScene& scene) override {
    wedge_pass_.prepare(scene);
    sample_pass_.build_for(scene, coverage_);
    lights_.clear();
    for (std::uint32_t light = 0; light < scene.asset->lights.size(); ++light) {
      const AssetLight& asset_light = scene.asset->lights[light];
      FusedWedges wedges =
          fused_wedges_for_light(*scene.asset, light, scene.wedge_reach(asset_light));
      // lutgen's samples, the same code common-fused runs: the unit disk of a sphere
      // light, or the rectangle through its texture's inverse distribution.
      const std::vector<glm::dvec2> samples =
          asset_light.shape == AssetLightShape::rect
              ? planar_light_samples(planar_light_of(asset_light), sampling_.samples)
              : disk_samples(sampling_.samples);
      std::vector<float> flat;
      for (const glm::dvec2& s : samples) flat.insert(flat.end(), {float(s.x), float(s.y)});
      lights_.push_back({Buffer(wedges.wedges), Buffer(wedges.info), wedges.first_of_mesh,
                         Buffer(flat), asset_light.shape == AssetLightShape::rect});
    }
  }

  // Renders the light. The counts of list nodes and complex pixels are read back after the
  // wedge pass (a wait for it): the sample pass's size, and whether the pool held every
  // node; where it did not, the light is drawn again with a pool that holds them, so no
  // frame is ever shown with a list cut short.
  void render_light(const GpuScene& scene, std::uint32_t light_index,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    FusedTargets& targets = targets_for(frame);
    MethodCounters attempt = counters;
    std::uint32_t asked =
        draw_wedges(scene, light_index, casters, view_projection, frame, targets, attempt);
    while (asked > targets.nodes->capacity()) {
      if (asked > targets.max_nodes)
        throw GraphicsError("wedge-fused: light " + std::to_string(light_index) + " needs " +
                            std::to_string(asked) + " list nodes, more than the " +
                            std::to_string(targets.max_nodes) +
                            " it may hold (8 bytes each): render a smaller --size");
      targets.nodes = std::make_unique<NodePool>(std::min(targets.max_nodes, asked + asked / 2));
      attempt = counters;
      asked = draw_wedges(scene, light_index, casters, view_projection, frame, targets, attempt);
    }
    counters = attempt;
    take_samples(scene, light_index, frame, targets, counters);
    // The sphere's horizon; a rectangle's is the planar clip's (render.cpp).
    const AssetLight& light = scene.asset->lights[light_index];
    if (horizon_ && light.shape != AssetLightShape::rect)
      horizon_->apply(scene, light, view_projection, frame, counters);
    StencilVolumes::end_coverage();
  }

 private:
  struct PreparedLight {
    Buffer wedges, info;
    std::vector<size_t> first_of_mesh;
    Buffer samples;       ///< x, y per light sample, in the light's frame
    bool planar = false;  ///< a rectangle: samples are not turned per pixel
  };

  // Steps 1 and 2 of the header: the volumes' count and the wedges, with the lists and
  // marks cleared first. Returns the list nodes the wedges asked for.
  std::uint32_t draw_wedges(const GpuScene& scene, std::uint32_t light_index,
                            const std::vector<std::uint32_t>& casters,
                            const glm::mat4& view_projection, FrameTargets& frame,
                            FusedTargets& targets, MethodCounters& counters) {
    const AssetLight& light = scene.asset->lights[light_index];
    const PreparedLight& prepared = lights_[light_index];
    targets.heads.clear();
    targets.marks.clear();
    targets.nodes->reset();
    const std::uint32_t zero_count = 0;
    glClearNamedBufferSubData(targets.complex_pixels.id(), GL_R32UI, 0, sizeof zero_count,
                              GL_RED_INTEGER, GL_UNSIGNED_INT, &zero_count);
    targets.heads.bind(gpu::image_unit::fused_heads);
    targets.marks.bind(gpu::image_unit::fused_marks);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::fused_nodes,
                     targets.nodes->id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::fused_complex,
                     targets.complex_pixels.id());
    // 1. DC(O) into its own float target and off the light's buffer, which starts at 1
    // (the stencil at 0).
    StencilVolumes::begin_coverage(frame);
    targets.attach(frame);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.framebuffer);
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(targets.framebuffer, GL_COLOR, 0, zero);
    glBlendEquationi(0, GL_FUNC_ADD);
    glBlendEquationi(1, GL_FUNC_REVERSE_SUBTRACT);
    const glm::dvec3 offset = reference_offset(light);
    volumes_.add_volume_counts(scene, light, casters, view_projection, counters, &centre_count_,
                               offset);
    frame.target_intensity();
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::wedges, prepared.wedges.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::fused_edges,
                     prepared.info.id());
    glBindTextureUnit(gpu::texture_unit::normals, frame.normal_texture());
    // 2. The exact terms of the silhouettes from each pixel, the lists and the marks.
    const std::vector<WedgeRange> ranges = kept_ranges(prepared, casters);
    if (!ranges.empty()) {
      wedge_pass_.begin(scene, light_index, view_projection, frame);
      set_reference_offset(wedge_pass_.program(), offset);
      for (const WedgeRange& range : ranges) {
        counters.wedges += range.count;
        wedge_pass_.draw(range.first, range.count, counters);
      }
      wedge_pass_.end();
    }
    return targets.nodes->asked();
  }

  // Step 3: the samples at the complex pixels, their count read back (the wedge pass has
  // finished: draw_wedges waited for it).
  void take_samples(const GpuScene& scene, std::uint32_t light_index, const FrameTargets& frame,
                    const FusedTargets& targets, MethodCounters& counters) {
    std::uint32_t complex = 0;
    glGetNamedBufferSubData(targets.complex_pixels.id(), 0, sizeof complex, &complex);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const Program& sample_pass = sample_pass_.use(scene, light_index, coverage_);
    set_reference_offset(sample_pass, reference_offset(scene.asset->lights[light_index]));
    set_sample_uniforms(sample_pass, lights_[light_index]);
    glBindTextureUnit(gpu::texture_unit::positions, frame.position_texture());
    glBindTextureUnit(gpu::texture_unit::centre_count, targets.centre_count);
    glBindImageTexture(gpu::image_unit::fused_intensity, frame.intensity_texture(), 0, GL_FALSE, 0,
                       GL_READ_WRITE, GL_R32F);
    glDispatchCompute((complex + 63) / 64, 1, 1);
    ++counters.draw_calls;
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }

  // O' - O: the reference point, 1e-4 of the light's size from its centre in a direction
  // no scene face is built along, so that no face plane holds it exactly and the volumes'
  // count, the sides and the terms all see one point on one side of every plane (a face
  // whose plane holds the centre would otherwise be counted lit or unlit by a tie rule,
  // wrong for some receivers either way: a box top grazed by the light, a wall's inner
  // face). Moving O by 1e-4 of the light changes any visible fraction by at most about
  // that much.
  static glm::dvec3 reference_offset(const AssetLight& light) {
    const double size = light.shape == AssetLightShape::rect
                            ? std::min(light.half_size[0], light.half_size[1])
                            : light.radius;
    return 1e-4 * size *
           glm::normalize(glm::dvec3(0.5773502691896258, 0.6546536707079771, 0.4879500364742666));
  }

  static void set_reference_offset(const Program& program, const glm::dvec3& offset) {
    glUniform3f(program.uniform("reference_offset"), float(offset.x), float(offset.y),
                float(offset.z));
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

  // The sample pass's light samples (light_samples.glsl). A square is not symmetric under
  // turns, nor a texture: a planar light's samples stay as they are.
  void set_sample_uniforms(const Program& program, const PreparedLight& light) const {
    glUniform1i(program.uniform("fused_samples"), sampling_.samples);
    glUniform1i(program.uniform("fused_pattern"),
                sampling_.rotated && !light.planar ? gpu::fused::rotated : gpu::fused::fixed);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::fused_samples,
                     light.samples.id());
  }

  FusedTargets& targets_for(const FrameTargets& frame) {
    if (!targets_ || targets_->width != frame.width() || targets_->height != frame.height())
      targets_ = std::make_unique<FusedTargets>(frame, sampling_.list_nodes_per_pixel,
                                                sampling_.max_list_nodes);
    return *targets_;
  }

  CoverageMode coverage_;
  FusedSampling sampling_;
  StencilVolumes volumes_;
  std::unique_ptr<HorizonClip> horizon_;
  WedgeShader wedge_pass_;
  Program centre_count_;
  WedgeTermPrograms sample_pass_;
  std::vector<PreparedLight> lights_;
  std::unique_ptr<FusedTargets> targets_;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_wedge_fused(const MethodSettings& settings) {
  return std::make_unique<WedgeFused>(settings.coverage, settings.horizon, settings.fused);
}

}  // namespace wedge::viewer
