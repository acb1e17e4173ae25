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

#include "lutgen/light_shape.h"
#include "lutgen/scene.h"

namespace wedge {

/// One edge of a caster.
struct FusedEdge {
  glm::dvec3 a, b;
  /// A point of each face on the edge, off its line: the face that runs a -> b, then the
  /// one that runs b -> a. For an open edge (a planar loop's boundary, a border of a mesh
  /// written open) witness[0] is a point on the inner side in its plane, and witness[1] is
  /// unused for a loop and witness[0] again for a mesh.
  std::array<glm::dvec3, 2> witness{};
  bool open = false;
};

/// A caster: one planar loop (two-sided, its boundary open edges), or one connected
/// component of the closed meshes.
struct FusedCaster {
  std::vector<FusedEdge> edges;
  std::vector<Loop3> faces;  ///< the mesh's triangles, or the loop itself
  bool mesh = false;         ///< closed mesh (faces one-sided, outward) or planar loop
  /// At most one layer deep from every point outside it: a planar loop (a simple polygon
  /// projects to a simple one), or a convex solid.
  bool one_layer = false;
};

/// Marks the missing face of a border edge (MeshEdge::face_ba).
inline constexpr std::uint32_t kNoMeshFace = 0xffffffffu;

/// One edge of an indexed mesh: vertices a and b, the face that runs a -> b and the one
/// that runs b -> a (indices into the mesh's triangles; kNoMeshFace for the second when
/// the edge is a border of a mesh written open).
struct MeshEdge {
  std::uint32_t a = 0, b = 0;
  std::uint32_t face_ab = 0, face_ba = 0;
};

/// The edges of `triangles` paired by vertex index (never by position: vertices that
/// repair split apart at a pinch stay apart, as in the asset's own adjacency). Throws
/// InputError for an edge that runs the same way in two faces or has one face.
std::vector<MeshEdge> mesh_edges_by_index(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// The casters of a closed mesh with the topology `edges` gives it (the asset's adjacency,
/// or mesh_edges_by_index): each connected component over those edges. Pinched vertices
/// and edges (one position used by several components or sheets, kept apart by their
/// indices) are allowed. A border edge (an asset mesh written open) is an open FusedEdge,
/// as a planar loop's is, and its caster is never one layer. Throws InputError for an
/// edge that names a face not on it.
std::vector<FusedCaster> fused_mesh_casters(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles, const std::vector<MeshEdge>& edges);

/// The scene's casters: each loop, then fused_mesh_casters of its indexed meshes.
std::vector<FusedCaster> fused_casters(const Scene& scene);

/// Which faces of `edge` the point x sees from their front (dot(n, x - a) > 0; a face
/// whose plane holds x counts as turned away, thesis 6.5's coplanar rule): bit 0 for the
/// face a -> b, bit 1 for b -> a. An open edge's one face is seen from both sides: 1.
int front_faces(const FusedEdge& edge, glm::dvec3 x);

/// Whether `edge` is a silhouette from some point of `light`: an open edge always; a mesh
/// edge unless the sphere lies wholly in front of both faces' planes or wholly behind both.
/// Conservative: an edge that is a silhouette from no light point may pass (it adds nothing).
bool potential_silhouette(const FusedEdge& edge, const SphereLight& light);

/// The same for a planar light: unless its four corners lie in front of both faces'
/// planes, or behind both.
bool potential_silhouette(const FusedEdge& edge, const PlanarLight& light);

/// Where a planar light's plane cuts a closed caster: one edge per face that crosses it,
/// between the part of the face on the lit side (face a -> b, witness[0] a vertex there)
/// and the cap that closes the caster in the plane (face b -> a, facing the unlit side, so
/// no receiver sees it from the front). Beyond the plane a caster occludes nothing, and
/// rays to light points inside its cut end inside it: these edges close the silhouettes
/// there, which clipping to the plane leaves open. Empty for a planar loop.
std::vector<FusedEdge> light_plane_cuts(const FusedCaster& caster, const PlanarLight& light);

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
