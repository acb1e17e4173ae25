#include "lutgen/fused_coverage.h"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <glm/geometric.hpp>
#include <optional>

#include "core/errors.h"
#include "core/geometry.h"
#include "lutgen/light_samples.h"
#include "lutgen/light_shape.h"
#include "lutgen/loop_coverage.h"

namespace wedge {

namespace {

// Sign of orient(O', s, q) for the perturbed centre O' = (eps, eps^2) of loop_coverage.h:
// cross(s, q) + eps (s.y - q.y) + eps^2 (q.x - s.x), first non-zero coefficient, so a vertex
// projected exactly onto O (a tie the scenes contain on purpose) is classified as the
// inside test classifies it.
int perturbed_orient(glm::dvec2 s, glm::dvec2 q) {
  if (const int side = sign_of(cross(s, q))) return side;
  if (const int side = sign_of(s.y - q.y)) return side;
  return sign_of(q.x - s.x);
}

// Whether segment O' -> s crosses the projected edge A -> B, for O' on side `centre_side`
// of the edge's line (perturbed_side): s strictly beyond the line, and A and B on opposite
// sides of the line through O' and s.
bool crosses_towards(glm::dvec2 a, glm::dvec2 b, int centre_side, glm::dvec2 s) {
  const int sample_side = sign_of(cross(b - a, s - a));
  if (sample_side == 0 || sample_side == centre_side) return false;
  return perturbed_orient(s, a) != perturbed_orient(s, b);
}

}  // namespace

namespace {

// How one receiver point sees the light, in the light's 2D frame with O at the origin:
// the common plane's unit disk for a sphere light, the square in the light's own plane
// for a planar one (the slab between p and that plane, docs/scenes.md section 9).
class LightView {
 public:
  LightView(const Scene& scene, glm::dvec3 p) : scene_(scene), p_(p) {
    if (scene.planar_light) {
      sees_light_ = scene.planar_light->lights(p);
      height_ = glm::dot(p - scene.planar_light->center, scene.planar_light->emission());
    } else {
      frame_ = common_plane_frame(p, scene.light);
      sees_light_ = frame_.has_value();
    }
  }
  /// False inside a sphere light or on a planar light's unlit side.
  bool sees_light() const { return sees_light_; }
  /// Clips [a, b] to where it can occlude the light from p and projects it; false when
  /// nothing is left.
  bool project(glm::dvec3& a, glm::dvec3& b, glm::dvec2& pa, glm::dvec2& pb) const {
    if (frame_) {
      // The near distance lutgen's loop clip keeps (clip_in_front).
      const double near = 1e-9 * frame_->distance;
      if (!clip_segment(
              a, b, [&](glm::dvec3 q) { return glm::dot(q - frame_->fragment, frame_->w) - near; }))
        return false;
      const Polygon2 projected = project_to_common_plane(*frame_, {a, b});
      pa = projected[0];
      pb = projected[1];
      return true;
    }
    // project_to_light_plane's slab, for a segment.
    const PlanarLight& light = *scene_.planar_light;
    const glm::dvec3 towards = -light.emission();
    const double near = 1e-9 * height_;
    if (!clip_segment(a, b, [&](glm::dvec3 q) { return glm::dot(q - p_, towards) - near; }) ||
        !clip_segment(a, b, [&](glm::dvec3 q) { return height_ - glm::dot(q - p_, towards); }))
      return false;
    const auto onto_plane = [&](glm::dvec3 q) {
      const glm::dvec3 hit = p_ + (q - p_) * (height_ / glm::dot(q - p_, towards));
      return glm::dvec2(glm::dot(hit - light.center, light.u) / light.half_size.x,
                        glm::dot(hit - light.center, light.v) / light.half_size.y);
    };
    pa = onto_plane(a);
    pb = onto_plane(b);
    return true;
  }
  /// A face or loop clipped and projected as the wedge methods do.
  Polygon2 project(const Loop3& face) const {
    if (!frame_) return project_to_light_plane(*scene_.planar_light, p_, face);
    const Loop3 clipped = clip_in_front(*frame_, face);
    return clipped.size() >= 3 ? project_to_common_plane(*frame_, clipped) : Polygon2{};
  }

 private:
  const Scene& scene_;
  glm::dvec3 p_;
  std::optional<CommonPlaneFrame> frame_;
  double height_ = 0;
  bool sees_light_ = false;
};

}  // namespace

double sampled_visible(FusedRule rule, const std::vector<int>& depths, double mean_depth) {
  const double count = double(depths.size());
  double lit = 0, depth_sum = 0, excess = 0;
  for (const int depth : depths) {
    lit += depth <= 0;
    depth_sum += depth;
    excess += std::max(depth - 1, 0);
  }
  switch (rule) {
    case FusedRule::share:
      return lit / count;
    case FusedRule::control_variate:
      // [DC = 0] = (1 - DC) + max(DC - 1, 0) for DC >= 0: the exact mean of the linear
      // part plus the samples' mean excess.
      return 1.0 - mean_depth + excess / count;
    case FusedRule::regression:
      break;
  }
  // The regression estimator (Rubinstein and Kroese, "Simulation and the Monte Carlo
  // Method", section 5.3): Y = [DC <= 0], control X = DC of known mean mu, Y's mean minus
  // beta (X's sample mean - mu), beta the samples' own least-squares slope of Y on X. The
  // moments are sums of integers, exact in doubles, as the viewer's sample pass sums them.
  double squares = 0, lit_depths = 0;
  for (const int depth : depths) {
    squares += double(depth) * depth;
    lit_depths += depth <= 0 ? depth : 0;
  }
  const double mean_lit = lit / count, mean_sampled = depth_sum / count;
  const double variance = squares - depth_sum * mean_sampled;
  const double covariance = lit_depths - depth_sum * mean_lit;
  // Samples that all see one depth give no slope: the one-layer relation Y = 1 - X where
  // they are lit or in one layer (the control variate's -1), none deeper.
  const double slope = variance > 0 ? covariance / variance : mean_sampled <= 1 ? -1.0 : 0.0;
  return mean_lit - slope * (mean_sampled - mean_depth);
}

FusedEstimator::FusedEstimator(const Scene& scene, int samples, FusedRule rule)
    : scene_(scene),
      rule_(rule),
      shape_(scene.planar_light ? scene.planar_light->shape() : std::make_unique<DiskLight>()),
      casters_(fused_casters(scene)),
      samples_(scene.planar_light ? planar_light_samples(*scene.planar_light, samples)
                                  : disk_samples(samples)) {
  for (const FusedCaster& caster : casters_) {
    cuts_.push_back(scene.planar_light ? light_plane_cuts(caster, *scene.planar_light)
                                       : std::vector<FusedEdge>{});
  }
  for (size_t c = 0; c < casters_.size(); ++c) {
    for (const FusedEdge& edge : casters_[c].edges) {
      const bool potential = scene.planar_light ? potential_silhouette(edge, *scene.planar_light)
                                                : potential_silhouette(edge, scene.light);
      if (potential) edges_.push_back({c, &edge});
    }
    for (const FusedEdge& cut : cuts_[c]) edges_.push_back({c, &cut});
  }
}

FusedEstimate FusedEstimator::estimate(glm::dvec3 receiver) const {
  FusedEstimate result;
  const LightView view(scene_, receiver);
  if (!view.sees_light()) {  // inside a sphere light (lit), or behind a planar one (dark)
    result.visible = scene_.planar_light ? 0.0 : 1.0;
    return result;
  }
  // DC(O): the layers between p and the light's centre, which the hard shadow volumes
  // count (a closed mesh's faces turned towards p, a planar loop either way).
  for (const FusedCaster& caster : casters_) {
    for (const Loop3& face : caster.faces) {
      if (caster.mesh &&
          glm::dot(glm::cross(face[1] - face[0], face[2] - face[0]), receiver - face[0]) <= 0)
        continue;
      const Polygon2 projected = view.project(face);
      if (projected.size() >= 3 && classify_loop(projected).inside) ++result.centre_count;
    }
  }
  // The silhouette edges that cross the light, as the samples see them.
  struct Crossing {
    glm::dvec2 a, b;
    int centre_side, sigma;
  };
  std::vector<Crossing> crossings;
  double edge_sum = 0;  // sum of sigma_e E_e
  constexpr size_t kNone = ~size_t(0);
  size_t only_caster = kNone;
  bool several_casters = false;
  for (const LightEdge& light_edge : edges_) {
    const FusedEdge& edge = *light_edge.edge;
    const int faces = front_faces(edge, receiver);
    if (faces != 1 && faces != 2) continue;  // not a silhouette from p: DC does not change
    glm::dvec3 a = edge.a, b = edge.b;
    glm::dvec2 pa, pb;
    if (!view.project(a, b, pa, pb) || pa == pb) continue;
    const double term = perturbed_edge_term(*shape_, pa, pb);
    if (!(term > 0)) continue;  // the edge crosses none of the light
    // sigma = +1 when O is on the caster's side of the plane through p and the edge: the
    // front face's witness's side in 3D (it may lie behind p, where it does not project;
    // it is never in that plane, the face being strictly in front), O's side in the
    // projection under the perturbation, the two related by det(a-p, b-p, q-p) =
    // orient(A, B, Q) for q in front of p in the right-handed frame.
    const int centre_side = perturbed_side(pa, pb);
    const glm::dvec3 normal = glm::cross(a - receiver, b - receiver);
    const int caster_side = sign_of(glm::dot(normal, edge.witness[faces == 2 ? 1 : 0] - receiver));
    if (caster_side == 0) continue;  // an open edge seen edge-on: its loop has no area
    const int sigma = caster_side == centre_side ? 1 : -1;
    edge_sum += sigma * term;
    if (only_caster == kNone) only_caster = light_edge.caster;
    several_casters = several_casters || only_caster != light_edge.caster;
    crossings.push_back({pa, pb, centre_side, sigma});
  }
  // The samples matter only where layers can overlap on the light: not where the one
  // caster that crosses it has one layer (the proof in the header).
  result.sampled = several_casters || (only_caster != kNone && !casters_[only_caster].one_layer);
  const double mean_depth = result.centre_count - edge_sum;  // exact mean of DC
  if (!result.sampled) {
    result.visible = 1.0 - std::clamp(mean_depth, 0.0, 1.0);
    return result;
  }
  std::vector<int> depths;
  depths.reserve(samples_.size());
  for (const glm::dvec2 sample : samples_) {
    int depth = result.centre_count;  // DC(s) = DC(O) - sum over the edges beyond s of sigma
    for (const Crossing& c : crossings)
      if (crosses_towards(c.a, c.b, c.centre_side, sample)) depth -= c.sigma;
    depths.push_back(depth);
  }
  result.visible = std::clamp(sampled_visible(rule_, depths, mean_depth), 0.0, 1.0);
  return result;
}

}  // namespace wedge
