// Where a shadow proxy is not sound (docs/shadow-lod.md section 2, "Measured, then
// repeated"): render vertices farther from it than their tolerance, crossing faces that
// the render mesh's own crossings do not explain, and render samples inside it. The
// simplification locks the render vertices about each defect and runs again; the sink
// holds the vertices whose sinking covers a sample. CGAL types (meshprep/proxy_checks.cpp).
#pragma once

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "formats/mesh_import.h"
#include "meshprep/detail/cgal_mesh.h"

namespace wedge::meshprep {

/// Points on a render surface (surface_samples), or some of them.
using SurfaceSamples = std::vector<std::array<double, 3>>;

/// An AABB tree over a halfedge mesh's faces.
using SurfaceFaceTree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>>>;

/// Points inside a closed mesh by more than a slack: Side_of_triangle_mesh's ray parity,
/// then the AABB tree's distance to the surface.
class SolidInterior {
 public:
  /// The interior of `solid` (closed), less `slack` metres of it under its surface.
  SolidInterior(const TriangleMesh& solid, double slack);
  /// Whether `q` lies inside by more than the slack.
  bool operator()(const std::array<double, 3>& q) const;
  /// The vertices (in the solid's order) of the face nearest to `q`.
  std::array<std::uint32_t, 3> nearest_face(const std::array<double, 3>& q) const;

 private:
  SurfaceMesh mesh_;
  CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> side_;
  SurfaceFaceTree surface_;
  double slack_;
};

/// Whether a render sample is covered by a proxy: inside it, and not inside the render
/// mesh itself (where a scan crosses itself, its surface lies inside its own solid, and
/// the proxy may hold it there). The render mesh's interior is built on first need.
class ProxyCover {
 public:
  /// Covers of samples of `render` (kept by reference), with `slack` as SolidInterior's.
  ProxyCover(const TriangleMesh& render, double slack) : render_(render), slack_(slack) {}
  /// The slack it was made with.
  double slack() const { return slack_; }
  /// Whether `in_proxy` covers the render sample `q`.
  bool operator()(const SolidInterior& in_proxy, const std::array<double, 3>& q);

 private:
  const TriangleMesh& render_;
  double slack_;
  std::optional<SolidInterior> in_render_;
};

/// `marked` grown by the 1-rings of `mesh`: every vertex of a face with a marked vertex.
std::vector<bool> with_one_rings(const TriangleMesh& mesh, const std::vector<bool>& marked);

/// Whether `box` overlaps any of `boxes`.
bool overlaps_any(const CGAL::Bbox_3& box, const std::vector<CGAL::Bbox_3>& boxes);

/// Where a proxy is not sound: render vertices farther from it than they allow, boxes
/// about its crossing faces that the full mesh's own crossings do not explain, and render
/// samples inside it.
class DefectFinder {
 public:
  /// `full` (kept by reference) with each vertex's tolerance `allowed`; `lock_radius`:
  /// the render vertices kept about a covered sample; `slack`: how deep a sample may lie
  /// inside the proxy and count as on it.
  DefectFinder(const TriangleMesh& full, std::vector<double> allowed, double lock_radius,
               double slack);

  /// What to change before the next round: none of either when the proxy is sound.
  struct Defects {
    std::vector<size_t> far;  ///< render vertices farther from the proxy than allowed
    /// Render vertices with their 1-rings about new crossings, and about render samples
    /// inside the proxy (an inward collapse in a saddle can still poke out: the
    /// inner-hull test is exact only for a star that the new vertex sees whole).
    std::vector<size_t> crossing;
    /// Whether the proxy has neither.
    bool empty() const { return far.empty() && crossing.empty(); }
  };

  /// The far vertices and the new crossings of `proxy` (`covered` adds the rest).
  Defects far_and_crossing(const SurfaceMesh& proxy);

  /// The render samples (vertices and six points per face) that `in_proxy` covers.
  SurfaceSamples covered(const SolidInterior& in_proxy) { return covered(in_proxy, samples_); }

  /// Of `samples`, those that `in_proxy` covers.
  SurfaceSamples covered(const SolidInterior& in_proxy, const SurfaceSamples& samples);

  /// The render vertices to keep about covered samples: the proxy faces over one may come
  /// from vertices merged from anywhere about it, so every render vertex within the lock
  /// radius of it.
  std::vector<size_t> about(const SurfaceSamples& samples) const;

  /// The slack a sample may lie inside the proxy by.
  double slack() const { return cover_.slack(); }

  /// Boxes about the full mesh's own crossing faces (a scan may cross itself), which the
  /// proxy keeps as they are; computed on first use.
  const std::vector<CGAL::Bbox_3>& inherited();

 private:
  const TriangleMesh& full_;
  const std::vector<double> allowed_;
  const SurfaceSamples samples_;  ///< of the render surface
  const double lock_radius_;      ///< about a render sample inside the proxy
  ProxyCover cover_;
  std::optional<std::vector<CGAL::Bbox_3>> inherited_;
};

}  // namespace wedge::meshprep
