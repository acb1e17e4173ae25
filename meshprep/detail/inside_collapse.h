// The shadow proxy's collapse policy (docs/shadow-lod.md section 2): where a collapse
// may put its vertex (inside every plane about the edge, Sander et al.'s progressive hulls
// turned inward), what it costs (the merged render vertices' distances over their
// tolerances), and which collapses are refused (crossings, added silhouette edges). CGAL
// types and templates; included by the simplification alone (shadow_lod.cpp).
#pragma once

#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/geometry.h"
#include "formats/mesh_import.h"
#include "meshprep/detail/cgal_mesh.h"
#include "meshprep/detail/face_grid.h"
#include "meshprep/detail/float_rounding.h"

namespace wedge::meshprep::inside_collapse {

namespace SMS = CGAL::Surface_mesh_simplification;
using Vertex = SurfaceMesh::Vertex_index;
using Face = SurfaceMesh::Face_index;
using Quadrics = SMS::GarlandHeckbert_plane_policies<SurfaceMesh, Kernel>;

inline Point stored_point(const Point& p) {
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

}  // namespace wedge::meshprep::inside_collapse
