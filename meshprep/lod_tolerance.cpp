#include "meshprep/lod_tolerance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/finite_number.h"
#include "core/suggest.h"

namespace wedge::meshprep {

std::string ShadowLod::describe() const {
  switch (mode) {
    case Mode::off:
      return "off";
    case Mode::automatic:
      return "auto";
    case Mode::fixed:
      break;
  }
  return std::to_string(metres);
}

ShadowLod parse_shadow_lod(const std::string& text) {
  if (text == "off") return {};
  if (text == "auto") return {ShadowLod::Mode::automatic};
  const std::optional<double> metres = finite_number(text);
  if (!metres || !(*metres > 0))
    throw UsageError("--shadow-lod " + text + did_you_mean(text, {"auto", "off"}) +
                     ": expected auto, off or a positive tolerance in metres");
  return {ShadowLod::Mode::fixed, *metres};
}

double distance_to_box(const std::array<double, 3>& point, const Aabb& box) {
  double sum = 0;
  for (int a = 0; a < 3; ++a) {
    const double outside = std::max({box.min[a] - point[a], 0.0, point[a] - box.max[a]});
    sum += outside * outside;
  }
  return std::sqrt(sum);
}

namespace {

// Which rule at() applies, in the cache key: 2 bounds the caster's shadow on itself, 3
// spends epsilon by the penumbra's width, 4 measures the caster's gaps from receivers in
// its penumbra and from face centroids too, and sinks its proxy 1e-5 of the diagonal.
constexpr double kRuleRevision = 4;

double box_to_box_distance(const Aabb& a, const Aabb& b) {
  double sum = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double gap = std::max({b.min[axis] - a.max[axis], 0.0, a.min[axis] - b.max[axis]});
    sum += gap * gap;
  }
  return std::sqrt(sum);
}

}  // namespace

std::vector<Aabb> boxes_that_can_be_nearest(const Aabb& own, const std::vector<Aabb>& boxes) {
  if (own.empty()) return boxes;
  double reach = std::numeric_limits<double>::infinity();  // G
  for (const Aabb& box : boxes) {
    double farthest = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const std::array<double, 3> point{corner & 1 ? own.max[0] : own.min[0],
                                        corner & 2 ? own.max[1] : own.min[1],
                                        corner & 4 ? own.max[2] : own.min[2]};
      farthest = std::max(farthest, distance_to_box(point, box));
    }
    reach = std::min(reach, farthest);
  }
  double diagonal = 0;
  for (int axis = 0; axis < 3; ++axis)
    diagonal += (own.max[axis] - own.min[axis]) * (own.max[axis] - own.min[axis]);
  reach += 0.01 * std::sqrt(diagonal);
  std::vector<Aabb> near;
  for (const Aabb& box : boxes)
    if (box_to_box_distance(own, box) <= reach) near.push_back(box);
  return near;
}

LodTolerance LodTolerance::uniform(double metres, std::vector<LodLight> lights) {
  LodTolerance field;
  field.uniform_ = metres;
  field.lights_ = std::move(lights);
  return field;
}

LodTolerance LodTolerance::from_lights(std::vector<LodLight> lights, std::vector<Aabb> receivers,
                                       double epsilon) {
  LodTolerance field;
  field.lights_ = std::move(lights);
  field.receivers_ = std::move(receivers);
  field.epsilon_ = epsilon;
  return field;
}

std::string LodTolerance::fingerprint() const {
  std::string bytes;
  const auto put = [&](double value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  put(uniform_);
  put(epsilon_);
  put(kRuleRevision);
  for (const LodLight& light : lights_) {
    for (double c : light.centre) put(c);
    put(light.radius);
  }
  put(-1);  // lights end
  for (const Aabb& box : receivers_)
    for (int a = 0; a < 3; ++a) put(box.min[a]), put(box.max[a]);
  return bytes;
}

double LodTolerance::pixel_error(double gap, double d_o) const {
  if (!(gap < d_o)) return epsilon_;
  return epsilon_ *
         std::max(1.0, std::min(std::sqrt(d_o / gap), kLodNarrowPenumbraError / epsilon_));
}

double LodTolerance::at(const std::array<double, 3>& point,
                        std::span<const double> self_gaps) const {
  if (uniform_ >= 0) return uniform_;
  if (lights_.empty()) return 0;
  double box_gap = std::numeric_limits<double>::infinity();
  for (const Aabb& box : receivers_) box_gap = std::min(box_gap, distance_to_box(point, box));
  double tolerance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < lights_.size(); ++i) {
    const LodLight& light = lights_[i];
    const double gap = i < self_gaps.size() ? std::min(box_gap, self_gaps[i]) : box_gap;
    double d_o = 0;
    for (int a = 0; a < 3; ++a) d_o += (point[a] - light.centre[a]) * (point[a] - light.centre[a]);
    d_o = std::sqrt(d_o);
    // g / (g + d_o), written so that an unbounded gap gives 1, and a light on a receiver
    // at the point (g = d_o = 0) forgives nothing.
    const double share = std::isinf(gap) ? 1.0 : gap > 0 ? gap / (gap + d_o) : 0.0;
    tolerance = std::min(tolerance, pixel_error(gap, d_o) * 2 * light.radius * share);
  }
  return tolerance;
}

}  // namespace wedge::meshprep
