#include "meshprep/shadow_lod.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/geometry.h"
#include "meshprep/detail/cgal_mesh.h"
#include "meshprep/detail/facing.h"
#include "meshprep/detail/float_rounding.h"
#include "meshprep/detail/lazy_collapse.h"
#include "meshprep/detail/stage_times.h"
#include "meshprep/proxy_sink.h"
#include "meshprep/self_shadow.h"

namespace wedge::meshprep {

namespace SMS = CGAL::Surface_mesh_simplification;

namespace {

using Vertex = SurfaceMesh::Vertex_index;
using Face = SurfaceMesh::Face_index;
using FaceTree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>>>;
using Quadrics = SMS::GarlandHeckbert_plane_policies<SurfaceMesh, Kernel>;

Point stored_point(const Point& p) {
  return {float_rounded(p.x()), float_rounded(p.y()), float_rounded(p.z())};
}

// Progressive hulls (Sander et al. 2000, section 3) turned inward: a collapse of the
// edge (v0, v1) to `w` keeps the new solid inside the old one when `w` lies on the inner
// side of, or on, the plane of every face of the two vertices' stars. Exact predicate;
// an endpoint `w` (`corner`) is skipped against its own faces, whose planes hold it (the
// exact fallback would only confirm the zero).
template <typename Profile>
bool inside_every_star_plane(const Profile& profile, const Point& w, Vertex corner) {
  const auto& points = profile.vertex_point_map();
  for (const auto& t : profile.triangles()) {
    if (t.v0 == corner || t.v1 == corner || t.v2 == corner) continue;
    if (CGAL::orientation(get(points, t.v0), get(points, t.v1), get(points, t.v2), w) ==
        CGAL::POSITIVE)
      return false;
  }
  return true;
}

// Cost and placement in one, as CGAL's own Garland-Heckbert policies are. Placement: the
// quadric's optimum rounded to float when it keeps the proxy inside, else whichever
// endpoint does (on a locally convex surface an endpoint always does). Cost: the largest
// distance from the render vertices merged into the edge to the faces the collapse makes,
// each over its own tolerance, squared, so that 1 is the budget everywhere (the quadric
// error sums every merged plane and so outgrows any one distance; it only places). A
// collapse over the budget has no cost: it is refused.
// The few faces about an edge (a dozen or two), looked up by a scan.
class SmallFaceSet {
 public:
  void clear() { faces_.clear(); }
  void insert(Face f) {
    if (!contains(f)) faces_.push_back(f);
  }
  bool contains(Face f) const { return std::find(faces_.begin(), faces_.end(), f) != faces_.end(); }

 private:
  std::vector<Face> faces_;
};

class InsideQuadricPolicy {
  using Corners = std::array<glm::dvec3, 3>;
  static glm::dvec3 as_dvec3(const Point& p) { return {p.x(), p.y(), p.z()}; }

 public:
  using Update_tag = CGAL::Tag_true;

  /// `full` gives the render vertices and `allowed` their tolerances, in vertex order.
  InsideQuadricPolicy(Quadrics& quadrics, const TriangleMesh& full,
                      const std::vector<double>& allowed)
      : quadrics_(quadrics), full_(full), allowed_(allowed), merged_(full.positions.size()) {
    for (size_t v = 0; v < merged_.size(); ++v) merged_[v].push_back(static_cast<std::uint32_t>(v));
  }

  template <typename VertexPointMap>
  void initialize(const SurfaceMesh& mesh, const VertexPointMap points,
                  const Kernel& kernel) const {
    quadrics_.get_cost().initialize(mesh, points, kernel);
    // Each render vertex is a corner of its own faces: at distance 0 from any of them.
    nearest_.assign(merged_.size(), Nearest{0, Face()});
    for (Vertex v : mesh.vertices()) nearest_[v.idx()].face = mesh.face(mesh.halfedge(v));
  }

  template <typename Profile>
  void update_after_collapse(const Profile& profile, Vertex kept) const {
    quadrics_.get_cost().update_after_collapse(profile, kept);
    const Vertex gone = kept == profile.v0() ? profile.v1() : profile.v0();
    std::vector<std::uint32_t>& into = merged_[kept.idx()];
    std::vector<std::uint32_t>& from = merged_[gone.idx()];
    into.insert(into.end(), from.begin(), from.end());
    from = {};
    // Every face about `kept` moved or is new; a face without it is as it was. So the
    // render vertices of `kept` are measured afresh, and those of its neighbours afresh
    // where their nearest face went or moved, else against the faces they gained alone.
    const SurfaceMesh& mesh = profile.surface_mesh();
    for (std::uint32_t q : into) nearest_[q] = nearest_about(mesh, q, kept, Vertex());
    for (Vertex a : CGAL::vertices_around_target(mesh.halfedge(kept), mesh))
      for (std::uint32_t q : merged_[a.idx()]) {
        const Face f = nearest_[q].face;
        if (mesh.is_removed(f) || has_corner(mesh, f, kept)) {
          nearest_[q] = nearest_about(mesh, q, a, Vertex());
        } else {
          const Nearest gained = nearest_about(mesh, q, a, kept);
          if (gained.squared < nearest_[q].squared) nearest_[q] = gained;
        }
      }
  }

  template <typename Profile>
  boost::optional<Point> operator()(const Profile& profile) const {
    // A vertex of tolerance 0 (a contact, or locked by a round) is frozen: it neither
    // moves nor takes another vertex in, so its faces stay the render mesh's. A vertex
    // that merged keeps the index of one of its render vertices, never a frozen one.
    if (allowed_[profile.v0().idx()] <= 0 || allowed_[profile.v1().idx()] <= 0) return boost::none;
    const boost::optional<Point> optimum = quadrics_.get_placement()(profile);
    if (optimum) {
      const Point w = stored_point(*optimum);
      if (inside_every_star_plane(profile, w, Vertex())) return w;
    }
    if (inside_every_star_plane(profile, profile.p0(), profile.v0())) return profile.p0();
    if (inside_every_star_plane(profile, profile.p1(), profile.v1())) return profile.p1();
    return boost::none;
  }

  template <typename Profile>
  boost::optional<double> operator()(const Profile& profile,
                                     const boost::optional<Point>& placement) const {
    if (!placement) return boost::none;
    // The faces after the collapse: every star face but the two on the edge, with its
    // placed vertex (the second, in Edge_profile's order) moved to the placement.
    const auto& points = profile.vertex_point_map();
    const auto& star = profile.triangles();
    const size_t edge_faces =
        (profile.left_face_exists() ? 1 : 0) + (profile.right_face_exists() ? 1 : 0);
    const glm::dvec3 w = as_dvec3(*placement);
    made_.clear();
    for (size_t i = edge_faces; i < star.size(); ++i)
      made_.push_back({as_dvec3(get(points, star[i].v0)), w, as_dvec3(get(points, star[i].v2))});
    double worst = 0;
    // The render vertices merged into `v`, each against the nearest of `near`; false as
    // soon as one lies beyond its tolerance, which refuses the collapse. Refusing it
    // here, rather than costing it over the budget, ends the simplification at the same
    // point (the cheapest collapse left would be over budget), and spares measuring the
    // rest of the lists.
    // A render vertex whose nearest face is outside the star keeps that face, so only the
    // first `gained` faces of `near` (the new ones about it) can bring it nearer.
    const auto measure = [&](Vertex v, const std::vector<Corners>& near, size_t gained) {
      for (std::uint32_t q : merged_[v.idx()]) {
        const glm::dvec3 point = to_dvec3(full_.positions[q]);
        const double allowed = allowed_[q] * allowed_[q];
        // Nearer than `enough`, it cannot raise the worst ratio: the scan stops there.
        const double enough = worst * allowed;
        const bool kept_face = gained < near.size() && !star_faces_.contains(nearest_[q].face);
        if (kept_face && nearest_[q].squared <= enough) continue;
        double nearest = kept_face ? nearest_[q].squared : std::numeric_limits<double>::infinity();
        const size_t scanned = kept_face ? gained : near.size();
        for (size_t i = 0; i < scanned && nearest > enough; ++i)
          nearest = std::min(
              nearest, squared_distance_to_triangle(point, near[i][0], near[i][1], near[i][2]));
        if (nearest <= enough) continue;
        if (nearest > allowed) return false;
        worst = nearest / allowed;
      }
      return true;
    };
    const SurfaceMesh& mesh = profile.surface_mesh();
    star_faces_.clear();
    for (Vertex end : {profile.v0(), profile.v1()})
      for (Face f : CGAL::faces_around_target(mesh.halfedge(end), mesh))
        if (f != SurfaceMesh::null_face()) star_faces_.insert(f);
    if (!measure(profile.v0(), made_, made_.size()) || !measure(profile.v1(), made_, made_.size()))
      return boost::none;
    // The link's vertices keep their place but lose faces: theirs after the collapse are
    // the new faces they are on and their faces outside the star.
    for (size_t i = edge_faces; i < star.size(); ++i) {
      const Vertex a = star[i].v0;
      near_.clear();
      for (size_t j = edge_faces; j < star.size(); ++j)
        if (star[j].v0 == a || star[j].v2 == a) near_.push_back(made_[j - edge_faces]);
      const size_t gained = near_.size();
      for (Face f : CGAL::faces_around_target(mesh.halfedge(a), mesh)) {
        if (f == SurfaceMesh::null_face()) continue;
        Corners corner;
        int k = 0;
        bool in_star = false;
        for (Vertex c : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
          in_star = in_star || c == profile.v0() || c == profile.v1();
          corner[static_cast<size_t>(k++)] = as_dvec3(mesh.point(c));
        }
        if (!in_star) near_.push_back(corner);
      }
      if (!measure(a, near_, gained)) return boost::none;
    }
    return worst;
  }

 private:
  /// A render vertex's squared distance to the faces of the vertex it is merged into, and
  /// the face at that distance.
  struct Nearest {
    double squared;
    Face face;
  };

  static bool has_corner(const SurfaceMesh& mesh, Face f, Vertex v) {
    for (Vertex c : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (c == v) return true;
    return false;
  }

  /// The nearest to render vertex `q` of the faces about `v` (only those with corner
  /// `with` unless that is null).
  Nearest nearest_about(const SurfaceMesh& mesh, std::uint32_t q, Vertex v, Vertex with) const {
    const glm::dvec3 point = to_dvec3(full_.positions[q]);
    Nearest best{std::numeric_limits<double>::infinity(), Face()};
    for (Face f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
      if (f == SurfaceMesh::null_face() || (with != Vertex() && !has_corner(mesh, f, with)))
        continue;
      Corners corner;
      size_t k = 0;
      for (Vertex c : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        corner[k++] = as_dvec3(mesh.point(c));
      const double d = squared_distance_to_triangle(point, corner[0], corner[1], corner[2]);
      if (d < best.squared) best = {d, f};
    }
    return best;
  }

  Quadrics& quadrics_;
  const TriangleMesh& full_;
  const std::vector<double>& allowed_;
  /// The render vertices each vertex stands for, by vertex index (empty once merged).
  mutable std::vector<std::vector<std::uint32_t>> merged_;
  /// Each render vertex's nearest face, kept exact after every collapse.
  mutable std::vector<Nearest> nearest_;
  /// Scratch lists of a cost: the faces a collapse makes, those about one link vertex,
  /// and the faces about the edge.
  mutable std::vector<Corners> made_, near_;
  mutable SmallFaceSet star_faces_;
};

// The proxy's faces in a uniform grid of cubes, so that a collapse can test its new faces
// against the faces near them: CGAL's collapse tests only the faces around the edge, and
// an inward collapse in a part thinner than the tolerance would cross its far side.
// Entries go stale as faces move or go; every query reads the mesh as it is.
class FaceGrid {
 public:
  FaceGrid(const SurfaceMesh& mesh, double cell) : mesh_(mesh), cell_(cell) {
    for (Face f : mesh.faces()) insert(f);
  }

  /// Files the faces around `v` under the cells their boxes meet (after a collapse).
  void insert_around(Vertex v) {
    for (Face f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_))
      if (f != SurfaceMesh::null_face()) insert(f);
  }

  /// True when the triangle (a, w, c), a new face after collapsing an edge into w, would
  /// cross a face of the mesh that survives the collapse (one without v0 or v1).
  bool crosses(Vertex a, const Point& w, Vertex c, Vertex v0, Vertex v1) {
    const Point& pa = mesh_.point(a);
    const Point& pc = mesh_.point(c);
    const Kernel::Triangle_3 triangle(pa, w, pc);
    const CGAL::Bbox_3 box = triangle.bbox();
    ++stamp_;
    bool found = false;
    visit_cells(box, [&](std::vector<Face>& faces) {
      // The cell drops, as it is read, the faces that went and the second filing of a
      // face filed again after a collapse about it: otherwise cells fill up with them.
      ++cell_stamp_;
      size_t kept = 0;
      for (const Face f : faces) {
        if (mesh_.is_removed(f) || filed_[f.idx()] == cell_stamp_) continue;
        filed_[f.idx()] = cell_stamp_;
        faces[kept++] = f;
        if (found || seen_[f.idx()] == stamp_) continue;
        seen_[f.idx()] = stamp_;
        // The box first: most faces filed near the new one are not near it, and the box
        // spares their walk around the half-edges.
        if (!CGAL::do_overlap(box, boxes_[f.idx()])) continue;
        std::array<Vertex, 3> corner{};
        int k = 0, shared = 0;
        bool in_star = false;
        for (Vertex v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) {
          in_star = in_star || v == v0 || v == v1;
          shared += v == a || v == c;
          corner[static_cast<size_t>(k++)] = v;
        }
        if (in_star || shared == 2) continue;  // replaced, or the neighbour across (a, c)
        const Kernel::Triangle_3 other(mesh_.point(corner[0]), mesh_.point(corner[1]),
                                       mesh_.point(corner[2]));
        if (shared == 0) {
          found = CGAL::do_intersect(triangle, other);
        } else {
          // Sharing one corner s, they cross where an edge of one opposite s meets the other.
          const Vertex s = corner[0] == a || corner[0] == c   ? corner[0]
                           : corner[1] == a || corner[1] == c ? corner[1]
                                                              : corner[2];
          const Point& own = s == a ? pc : pa;
          std::array<Point, 2> far{};
          int m = 0;
          for (Vertex v : corner)
            if (v != s) far[static_cast<size_t>(m++)] = mesh_.point(v);
          found = CGAL::do_intersect(Kernel::Segment_3(own, w), other) ||
                  CGAL::do_intersect(Kernel::Segment_3(far[0], far[1]), triangle);
        }
      }
      faces.resize(kept);
    });
    return found;
  }

 private:
  void insert(Face f) {
    CGAL::Bbox_3 box;
    for (Vertex v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_))
      box += mesh_.point(v).bbox();
    visit_cells(box, [&](std::vector<Face>& faces) { faces.push_back(f); });
    if (seen_.size() <= f.idx()) {
      seen_.resize(f.idx() + 1, 0);
      filed_.resize(f.idx() + 1, 0);
      boxes_.resize(f.idx() + 1);
    }
    boxes_[f.idx()] = box;
  }

  template <typename Visit>
  void visit_cells(const CGAL::Bbox_3& box, Visit&& visit) {
    const auto lo = [&](double x) { return static_cast<std::int64_t>(std::floor(x / cell_)); };
    for (std::int64_t i = lo(box.xmin()); i <= lo(box.xmax()); ++i)
      for (std::int64_t j = lo(box.ymin()); j <= lo(box.ymax()); ++j)
        for (std::int64_t k = lo(box.zmin()); k <= lo(box.zmax()); ++k)
          visit(cells_[static_cast<std::uint64_t>(i) * 73856093u ^
                       static_cast<std::uint64_t>(j) * 19349663u ^
                       static_cast<std::uint64_t>(k) * 83492791u]);
  }

  const SurfaceMesh& mesh_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Face>> cells_;
  std::vector<std::uint32_t> seen_;
  std::vector<std::uint32_t> filed_;  ///< per face: the cell visit that last kept it
  /// Each face's box as it is now: a face changes only in a collapse about one of its
  /// corners, after which insert_around files it again.
  std::vector<CGAL::Bbox_3> boxes_;
  std::uint32_t stamp_ = 0, cell_stamp_ = 0;
};

// Refuses collapses whose new faces would cross the rest of the proxy (FaceGrid), after
// CGAL's own refusal of faces that turn by more than 90 degrees.
//
// And refuses collapses that would turn a face from a light: the silhouette from a light
// runs where facing changes, and an inner hull left free tilts faces across the
// terminator into islands of small loops (a torus lit from above went from 2 loops to
// 272), each edge of which is a wedge.
struct NoCrossing {
  FaceGrid* grid;
  const std::vector<Point>* lights;
  template <typename Profile>
  boost::optional<Point> operator()(const Profile& profile,
                                    boost::optional<Point> placement) const {
    placement = SMS::Bounded_normal_change_filter<>()(profile, placement);
    if (!placement) return placement;
    const auto& star = profile.triangles();
    const size_t edge_faces =
        (profile.left_face_exists() ? 1 : 0) + (profile.right_face_exists() ? 1 : 0);
    const auto& points = profile.vertex_point_map();
    // Each new face (a, w, c) replaces the star face (a, v, c) on the same link edge, and
    // keeps its facing from every light.
    for (const Point& light : *lights)
      for (size_t i = edge_faces; i < star.size(); ++i) {
        const Point& a = get(points, star[i].v0);
        const Point& c = get(points, star[i].v2);
        if ((CGAL::orientation(a, get(points, star[i].v1), c, light) == CGAL::POSITIVE) !=
            (CGAL::orientation(a, *placement, c, light) == CGAL::POSITIVE))
          return boost::none;
      }
    for (size_t i = edge_faces; i < star.size(); ++i)
      if (grid->crosses(star[i].v0, *placement, star[i].v2, profile.v0(), profile.v1()))
        return boost::none;
    return placement;
  }
};

// The grid's cube side: four mean edge lengths, or the largest tolerance when larger, so
// that a face grown by collapses still meets few cells.
double cell_size(const TriangleMesh& full, const std::vector<double>& metres) {
  double length = 0;
  for (const auto& t : full.triangles) {
    const auto& a = full.positions[t[0]];
    const auto& b = full.positions[t[1]];
    length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                        (a[2] - b[2]) * (a[2] - b[2]));
  }
  length /= static_cast<double>(std::max<size_t>(1, full.triangles.size()));
  const double tolerance = *std::max_element(metres.begin(), metres.end());
  return std::max({4 * length, tolerance, 1e-9});
}

// `per_face` points of triangle `t` of `surface`: a triangular lattice of barycentric
// points strictly inside it, row i of n holding n - i points at (i + 1/3, j + 1/3) / n in
// the face's (b, c) coordinates, taken row by row.
std::vector<std::array<double, 3>> face_samples(const TriangleMesh& surface,
                                                const std::array<std::uint32_t, 3>& t,
                                                int per_face = 6) {
  int n = 1;
  while (n * (n + 1) / 2 < per_face) ++n;
  const auto& a = surface.positions[t[0]];
  const auto& b = surface.positions[t[1]];
  const auto& c = surface.positions[t[2]];
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < n && static_cast<int>(points.size()) < per_face; ++i)
    for (int j = 0; i + j < n && static_cast<int>(points.size()) < per_face; ++j) {
      const double u = (i + 1.0 / 3) / n, v = (j + 1.0 / 3) / n;
      std::array<double, 3> p{};
      for (size_t k = 0; k < 3; ++k) p[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
      points.push_back(p);
    }
  return points;
}

// One simplification of `full` under per-vertex tolerances `metres` (in vertex order),
// keeping its facing from `lights`, with a face grid of cubes of side `cell`.
SurfaceMesh simplified(const TriangleMesh& full, const std::vector<double>& metres,
                       const std::vector<Point>& lights, double cell, size_t& collapses) {
  SurfaceMesh mesh = halfedge_mesh(full);
  Quadrics quadrics(mesh);
  const InsideQuadricPolicy policy(quadrics, full, metres);
  FaceGrid grid(mesh, cell);
  // Collapses go cheapest first until none is left: the cost refuses every collapse over
  // the budget. Each collapse files its new faces in the grid.
  collapses = collapse_lazily(mesh, policy, NoCrossing{&grid, &lights},
                              [&](Vertex kept) { grid.insert_around(kept); });
  mesh.collect_garbage();
  return mesh;
}

// The boxes of the face pairs of `mesh` that intersect, each pair's two boxes.
std::vector<std::array<CGAL::Bbox_3, 2>> crossing_boxes(const SurfaceMesh& mesh) {
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh.faces(), mesh, std::back_inserter(pairs));
  std::vector<std::array<CGAL::Bbox_3, 2>> boxes;
  for (const auto& [a, b] : pairs) {
    std::array<CGAL::Bbox_3, 2> pair;
    for (int k = 0; k < 2; ++k)
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(k == 0 ? a : b), mesh))
        pair[k] += mesh.point(v).bbox();
    boxes.push_back(pair);
  }
  return boxes;
}

bool overlaps_any(const CGAL::Bbox_3& box, const std::vector<CGAL::Bbox_3>& boxes) {
  return std::any_of(boxes.begin(), boxes.end(),
                     [&](const CGAL::Bbox_3& other) { return CGAL::do_overlap(box, other); });
}

// Points inside a closed mesh by more than a slack: Side_of_triangle_mesh's ray parity,
// then the AABB tree's distance to the surface.
class SolidInterior {
 public:
  SolidInterior(const TriangleMesh& solid, double slack)
      : mesh_(halfedge_mesh(solid)),
        side_(mesh_),
        surface_(faces(mesh_).first, faces(mesh_).second, mesh_),
        slack_(slack) {
    surface_.accelerate_distance_queries();
  }
  bool operator()(const std::array<double, 3>& q) const {
    const Point point(q[0], q[1], q[2]);
    return side_(point) == CGAL::ON_BOUNDED_SIDE &&
           surface_.squared_distance(point) > slack_ * slack_;
  }
  /// The vertices (in the solid's order) of the face nearest to `q`.
  std::array<std::uint32_t, 3> nearest_face(const std::array<double, 3>& q) const {
    const Face f = surface_.closest_point_and_primitive(Point(q[0], q[1], q[2])).second;
    std::array<std::uint32_t, 3> corners{};
    size_t k = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_))
      corners[k++] = static_cast<std::uint32_t>(v.idx());
    return corners;
  }

 private:
  SurfaceMesh mesh_;
  CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> side_;
  FaceTree surface_;
  double slack_;
};

// Whether a render sample is covered by a proxy: inside it, and not inside the render
// mesh itself (where a scan crosses itself, its surface lies inside its own solid, and
// the proxy may hold it there). The render mesh's interior is built on first need.
class ProxyCover {
 public:
  ProxyCover(const TriangleMesh& render, double slack) : render_(render), slack_(slack) {}
  double slack() const { return slack_; }
  bool operator()(const SolidInterior& in_proxy, const std::array<double, 3>& q) {
    if (!in_proxy(q)) return false;
    if (!in_render_) in_render_.emplace(render_, slack_);
    return !(*in_render_)(q);
  }

 private:
  const TriangleMesh& render_;
  double slack_;
  std::optional<SolidInterior> in_render_;
};

// `marked` grown by the 1-rings of `mesh`: every vertex of a face with a marked vertex.
std::vector<bool> with_one_rings(const TriangleMesh& mesh, const std::vector<bool>& marked) {
  std::vector<bool> ring = marked;
  for (const auto& t : mesh.triangles)
    if (marked[t[0]] || marked[t[1]] || marked[t[2]])
      for (std::uint32_t v : t) ring[v] = true;
  return ring;
}

using Samples = std::vector<std::array<double, 3>>;

// Where a proxy is not sound: render vertices farther from it than they allow, boxes
// about its crossing faces that the full mesh's own crossings do not explain, and render
// samples inside it.
class DefectFinder {
 public:
  /// `lock_radius`: the render vertices kept about a covered sample; `slack`: how deep a
  /// sample may lie inside the proxy and count as on it.
  DefectFinder(const TriangleMesh& full, std::vector<double> allowed, double lock_radius,
               double slack)
      : full_(full),
        allowed_(std::move(allowed)),
        samples_(surface_samples(full, 6)),
        lock_radius_(lock_radius),
        cover_(full, slack) {}

  /// What to change before the next round: none of either when the proxy is sound.
  struct Defects {
    std::vector<size_t> far;  ///< render vertices farther from the proxy than allowed
    /// Render vertices with their 1-rings about new crossings, and about render samples
    /// inside the proxy (an inward collapse in a saddle can still poke out: the
    /// inner-hull test is exact only for a star that the new vertex sees whole).
    std::vector<size_t> crossing;
    bool empty() const { return far.empty() && crossing.empty(); }
  };

  /// The far vertices and the new crossings of `proxy` (`covered` adds the rest).
  Defects far_and_crossing(const SurfaceMesh& proxy) {
    std::vector<CGAL::Bbox_3> fresh;
    for (const auto& pair : crossing_boxes(proxy)) {
      if (overlaps_any(pair[0], inherited()) && overlaps_any(pair[1], inherited())) continue;
      fresh.push_back(pair[0]);
      fresh.push_back(pair[1]);
    }
    FaceTree tree(faces(proxy).first, faces(proxy).second, proxy);
    tree.accelerate_distance_queries();
    Defects defects;
    std::vector<bool> crossing(full_.positions.size(), false);
    for (size_t v = 0; v < full_.positions.size(); ++v) {
      const Point p(full_.positions[v][0], full_.positions[v][1], full_.positions[v][2]);
      if (tree.squared_distance(p) > allowed_[v] * allowed_[v]) defects.far.push_back(v);
      crossing[v] = overlaps_any(p.bbox(), fresh);
    }
    const std::vector<bool> ring = with_one_rings(full_, crossing);
    for (size_t v = 0; v < ring.size(); ++v)
      if (ring[v]) defects.crossing.push_back(v);
    return defects;
  }

  /// The render samples (vertices and six points per face) that `in_proxy` covers.
  Samples covered(const SolidInterior& in_proxy) { return covered(in_proxy, samples_); }

  /// Of `samples`, those that `in_proxy` covers.
  Samples covered(const SolidInterior& in_proxy, const Samples& samples) {
    Samples inside;
    for (const auto& q : samples)
      if (cover_(in_proxy, q)) inside.push_back(q);
    return inside;
  }

  /// The render vertices to keep about covered samples: the proxy faces over one may come
  /// from vertices merged from anywhere about it, so every render vertex within the lock
  /// radius of it.
  std::vector<size_t> about(const Samples& samples) const {
    std::vector<size_t> near;
    for (size_t v = 0; v < full_.positions.size(); ++v) {
      const auto& p = full_.positions[v];
      for (const auto& q : samples) {
        const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                          (p[2] - q[2]) * (p[2] - q[2]);
        if (d2 <= lock_radius_ * lock_radius_) {
          near.push_back(v);
          break;
        }
      }
    }
    return near;
  }

  double slack() const { return cover_.slack(); }

  /// Boxes about the full mesh's own crossing faces (a scan may cross itself), which the
  /// proxy keeps as they are; computed on first use.
  const std::vector<CGAL::Bbox_3>& inherited() {
    if (!inherited_) {
      inherited_.emplace();
      for (const auto& pair : crossing_boxes(halfedge_mesh(full_)))
        for (const CGAL::Bbox_3& box : pair) inherited_->push_back(box);
    }
    return *inherited_;
  }

 private:
  const TriangleMesh& full_;
  const std::vector<double> allowed_;
  const Samples samples_;     ///< of the render surface
  const double lock_radius_;  ///< about a render sample inside the proxy
  ProxyCover cover_;
  std::optional<std::vector<CGAL::Bbox_3>> inherited_;
};

// A proxy sunk clear of the render surface, or the render samples the proxy covers
// before it sinks (which only a lock and a new simplification can free).
struct SinkOutcome {
  std::optional<TriangleMesh> sunk;
  Samples covered_unsunk;
};

// `proxy` sunk `depth` inward (proxy_sink.h), each face keeping its facing towards every
// light: near the terminator a face is almost edge-on to the light, and sinking its
// corners by different normals can turn it, which would cut an island of small loops
// (wedges) out of the silhouette. The corners of a face that turned are held and the
// proxy sunk again; a face with all its corners held is where it was, so this ends.
// `facing`: the proxy's front_facing_faces for each of `lights`, in order.
TriangleMesh sunk_keeping_facing(const TriangleMesh& proxy, double depth, std::vector<bool> held,
                                 const std::vector<LodLight>& lights,
                                 const std::vector<std::vector<std::uint8_t>>& facing) {
  for (;;) {
    TriangleMesh candidate = sunk(proxy, depth, held);
    bool turned = false;
    for (size_t l = 0; l < lights.size(); ++l) {
      const std::vector<std::uint8_t> now = front_facing_faces(candidate, lights[l].centre);
      for (size_t f = 0; f < now.size(); ++f) {
        if (now[f] == facing[l][f]) continue;
        for (std::uint32_t v : proxy.triangles[f]) held[v] = true;
        turned = true;
      }
    }
    if (!turned) return candidate;
  }
}

// `proxy` (sound but for covered samples, which this finds) sunk `depth` inward. A vertex
// whose sinking covers a render sample is held in place and the proxy sunk again: at a
// twisted saddle the mean normal can point into the solid, and the vertex, sunk along
// it, pulls its faces over the render surface (seen on the dragon). After kSinkTries the
// proxy is left unsunk.
SinkOutcome sink_clear(const TriangleMesh& proxy, double depth, DefectFinder& find_defects,
                       const std::vector<LodLight>& lights) {
  constexpr int kSinkTries = 4;
  std::vector<std::vector<std::uint8_t>> facing;
  for (const LodLight& light : lights) facing.push_back(front_facing_faces(proxy, light.centre));
  std::vector<bool> held(proxy.positions.size(), false);
  std::optional<SolidInterior> unsunk;
  for (int attempt = 0;; ++attempt) {
    const bool last = attempt == kSinkTries;
    TriangleMesh candidate = last ? proxy : sunk_keeping_facing(proxy, depth, held, lights, facing);
    const SolidInterior in_candidate(candidate, find_defects.slack());
    Samples covered = find_defects.covered(in_candidate);
    if (covered.empty()) return {std::move(candidate), {}};
    if (last) return {std::nullopt, std::move(covered)};
    if (!unsunk) unsunk.emplace(proxy, find_defects.slack());
    Samples covered_unsunk = find_defects.covered(*unsunk, covered);
    if (!covered_unsunk.empty()) return {std::nullopt, std::move(covered_unsunk)};
    // Each covered sample holds the corners of the face nearest to it; where all three
    // are held already, their 1-rings too.
    std::vector<bool> corners(held.size(), false);
    bool grew = false;
    for (const auto& q : covered)
      for (std::uint32_t v : in_candidate.nearest_face(q)) {
        corners[v] = true;
        grew = grew || !held[v];
      }
    if (!grew) corners = with_one_rings(proxy, corners);
    for (size_t v = 0; v < held.size(); ++v) held[v] = held[v] || corners[v];
  }
}

}  // namespace

ShadowProxy simplify_inside(const TriangleMesh& full, const LodTolerance& tolerance) {
  ShadowProxy proxy;
  // The caster's shadow on itself bounds its tolerance as the other meshes' boxes do.
  const size_t light_count = tolerance.lights().size();
  std::vector<double> self_gaps;
  if (tolerance.bounds_self_shadow()) {
    const StageTimer timer(proxy.rays_seconds);
    self_gaps = self_shadow_gaps(full, tolerance.lights());
  }
  std::vector<double> metres;
  metres.reserve(full.positions.size());
  for (size_t v = 0; v < full.positions.size(); ++v) {
    const double boxed = tolerance.at(full.positions[v]);
    metres.push_back(self_gaps.empty()
                         ? boxed
                         : tolerance.at(full.positions[v], std::span(self_gaps).subspan(
                                                               v * light_count, light_count)));
    proxy.self_shadowed += metres.back() < boxed ? 1 : 0;
  }
  proxy.mesh = full;
  if (metres.empty()) return proxy;
  proxy.min_tolerance = *std::min_element(metres.begin(), metres.end());
  proxy.max_tolerance = *std::max_element(metres.begin(), metres.end());
  // What the construction cannot promise is measured after each simplification: the
  // render vertices' distances (the cost sees the star's, not the faces they end nearest
  // to), crossings the grid did not see, and render samples inside the proxy. A round
  // that finds any locks the render vertices there with their 1-rings (tolerance 0: they
  // stay on the proxy as they are) and simplifies again from the full mesh.
  const double diagonal = box_diagonal(full);
  const double cell = cell_size(full, metres);
  DefectFinder find_defects(full, metres, cell, kProxySlack * diagonal);
  std::vector<Point> lights;
  for (const LodLight& light : tolerance.lights())
    lights.emplace_back(light.centre[0], light.centre[1], light.centre[2]);
  constexpr int kRounds = 8;
  for (int round = 0; round < kRounds && proxy.max_tolerance > 0; ++round) {
    size_t collapses = 0;
    SurfaceMesh mesh;
    {
      const StageTimer timer(proxy.collapse_seconds);
      mesh = simplified(full, metres, lights, cell, collapses);
    }
    std::optional<TriangleMesh> accepted;
    DefectFinder::Defects defects;
    {
      const StageTimer timer(proxy.check_seconds);
      defects = find_defects.far_and_crossing(mesh);
      if (defects.empty()) {
        SinkOutcome sink = sink_clear(to_triangle_mesh(mesh), kProxyDepthMargin * diagonal,
                                      find_defects, tolerance.lights());
        if (sink.sunk)
          accepted = std::move(sink.sunk);
        else
          defects.crossing = find_defects.about(sink.covered_unsunk);
      } else {
        // The round is lost anyway: lock about the covered samples as well, in one go.
        const Samples covered =
            find_defects.covered(SolidInterior(to_triangle_mesh(mesh), find_defects.slack()));
        const std::vector<size_t> about = find_defects.about(covered);
        defects.crossing.insert(defects.crossing.end(), about.begin(), about.end());
      }
    }
    if (accepted) {
      proxy.mesh = std::move(*accepted);
      proxy.collapses = collapses;
      proxy.rounds = round + 1;
      return proxy;
    }
    // A far render vertex and its 1-ring: the faces that moved away from it were made by
    // collapses of its neighbours, which a lock of the vertex alone leaves free.
    std::vector<bool> far(full.positions.size(), false);
    for (size_t v : defects.far) far[v] = true;
    far = with_one_rings(full, far);
    for (size_t v = 0; v < far.size(); ++v)
      if (far[v]) metres[v] = 0;
    for (size_t v : defects.crossing) metres[v] = 0;
    if (round == 0)
      for (size_t v = 0; v < full.positions.size(); ++v) {
        const auto& p = full.positions[v];
        if (overlaps_any(Point(p[0], p[1], p[2]).bbox(), find_defects.inherited())) metres[v] = 0;
      }
  }
  // No sound proxy in kRounds: the caster is its own shadow mesh.
  return proxy;
}

double box_diagonal(const TriangleMesh& mesh) {
  Aabb box;
  for (const auto& p : mesh.positions) box.add(p);
  double sum = 0;
  for (int a = 0; a < 3; ++a) sum += (box.max[a] - box.min[a]) * (box.max[a] - box.min[a]);
  return std::sqrt(sum);
}

std::vector<std::array<double, 3>> surface_samples(const TriangleMesh& surface, int per_face) {
  std::vector<std::array<double, 3>> points = surface.positions;
  for (const auto& t : surface.triangles)
    for (const auto& p : face_samples(surface, t, per_face)) points.push_back(p);
  return points;
}

size_t points_inside(const TriangleMesh& solid, const std::vector<std::array<double, 3>>& points,
                     double slack) {
  const SolidInterior inside(solid, slack);
  return static_cast<size_t>(
      std::count_if(points.begin(), points.end(), [&](const auto& q) { return inside(q); }));
}

size_t render_samples_inside(const TriangleMesh& render, const TriangleMesh& proxy) {
  ProxyCover cover(render, kProxySlack * box_diagonal(render));
  const SolidInterior in_proxy(proxy, cover.slack());
  size_t inside = 0;
  for (const auto& q : surface_samples(render, 6)) inside += cover(in_proxy, q) ? 1 : 0;
  return inside;
}

}  // namespace wedge::meshprep
