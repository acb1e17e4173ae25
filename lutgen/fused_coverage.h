// Occluder fusion by depth-complexity sampling (`common-fused`), exactly as the
// viewer's `wedge-fused` runs it on the GPU. After Laine, Aila, Assarsson, Lehtinen and
// Akenine-Moeller, "Soft Shadow Volumes for Ray Tracing" (SIGGRAPH 2005), and Forest,
// Barthe and Paulin, "Accurate Shadows by Depth Complexity Sampling" (EG 2008):
//  - the depth complexity DC(O) of the light's centre is the hard shadow volumes' count;
//  - as a light point s moves away from O, DC changes by one where the segment O -> s
//    crosses an edge that is a silhouette as seen from the receiver p; such an edge is a
//    silhouette of some light point (a "potential silhouette"), and it changes DC for the
//    samples in the sector between O's rays through its endpoints, beyond its line:
//    DC(s) = DC(O) - sum_e sigma_e [s beyond e], sigma_e = +1 when O is on the caster's side;
//  - the visible fraction is the share of K samples (light_samples.h) with DC <= 0.
// This fuses occluders exactly up to the sample set, and needs no single silhouette.
//
// Two refinements, beyond those papers:
//  - The edges that change DC are the silhouette edges seen from p, so their exact E gives
//    the exact mean of DC over the light: mean DC = DC(O) - sum_e sigma_e E_e. Since
//    [DC = 0] = (1 - DC) + max(DC - 1, 0) for DC >= 0, the visible fraction is that exact
//    linear part plus the mean excess max(DC - 1, 0), and only the excess is sampled (a
//    control variate). Where no two layers overlap on the light the excess is 0 and the
//    answer is analytic, with no single-silhouette error; samples add noise only where
//    layers overlap. FusedRule::share is the plain share of samples, for comparison.
//  - Adaptivity, proven: where the edges crossing the light all belong to one caster of
//    one layer (a planar loop, or a convex solid), DC(s) = c + w(s), with w in {0, 1} that
//    caster's layer and c the others' count, constant over the light (their edges cross
//    none of it). Then the visible fraction is 1 - mean w for c = 0 and 0 for c >= 1, which
//    is 1 - clamp(mean DC, 0, 1) exactly: no samples are needed, and none are taken.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "lutgen/fused_casters.h"
#include "lutgen/light_shape.h"
#include "lutgen/scene.h"

namespace wedge {

/// What the method found at one receiver point.
struct FusedEstimate {
  double visible = 1;    ///< the visible fraction
  bool sampled = false;  ///< samples were taken (false: the proven analytic path)
  int centre_count = 0;  ///< DC(O): the hard shadow volumes' count at the point
};

/// How the samples give the visible fraction.
enum class FusedRule {
  /// the share of samples with DC <= 0, less the least-squares slope of that on DC times
  /// the samples' error in mean DC (a regression estimator, with DC's exact mean as its
  /// control). Where no layers overlap the slope is -1 and the answer exact, as the
  /// control variate's; over deep stacks the slope falls towards 0, so DC's large spread
  /// adds no noise (the control variate's error grows with it).
  regression,
  control_variate,  ///< the exact mean of 1 - DC plus the sampled mean of max(DC - 1, 0)
  share,            ///< the share of samples with DC <= 0
};

/// The visible fraction that `rule` gives from the samples' depths DC(s_k) and the exact
/// mean depth, unclamped (FusedEstimator and the viewer's sample pass compute the same).
double sampled_visible(FusedRule rule, const std::vector<int>& depths, double mean_depth);

/// `common-fused` for a scene's light, with `samples` samples (fixed: no rotation) and the
/// exact term E of the light's shape: the disk of the common plane for a sphere light,
/// the rectangle or the textured rectangle in its own plane for a planar one (docs/scenes.md
/// section 9), whose unlit side is dark.
class FusedEstimator {
 public:
  /// Prepares `scene`'s casters and the light's potential silhouettes. `scene` must outlive
  /// the estimator. Throws InputError as fused_casters does.
  FusedEstimator(const Scene& scene, int samples, FusedRule rule = FusedRule::regression);
  /// `common-fused`.
  std::string name() const { return "common-fused"; }
  /// The visible fraction at `receiver`.
  FusedEstimate estimate(glm::dvec3 receiver) const;
  /// The sample count K.
  int samples() const { return int(samples_.size()); }

 private:
  struct LightEdge {
    size_t caster = 0;
    const FusedEdge* edge = nullptr;
  };
  std::vector<std::vector<FusedEdge>> cuts_;  ///< per caster, light_plane_cuts
  const Scene& scene_;
  FusedRule rule_;
  std::unique_ptr<LightShape> shape_;  ///< the light's measure in its frame
  std::vector<FusedCaster> casters_;
  std::vector<LightEdge> edges_;  ///< the potential silhouettes
  std::vector<glm::dvec2> samples_;
};

}  // namespace wedge
