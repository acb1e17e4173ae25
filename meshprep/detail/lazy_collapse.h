// Greedy edge collapse with lazy costs, over a CGAL Surface_mesh, for the shadow proxy's
// simplification (shadow_lod.cpp). Garland and Heckbert's loop (SIGGRAPH 1997) collapses
// the cheapest edge and costs again the edges about it; CGAL's edge_collapse does so for
// every edge about the kept vertex's neighbours, about 36 a collapse, most of which change
// again before they reach the top of the queue. Here a collapse only marks those edges
// stale: a stale edge is costed when it reaches the top and goes back at its new cost,
// and an edge at the top with a current cost is costed once more, exactly, and collapsed
// unless that grew (then it goes back). The
// topological and geometric tests are CGAL's own, for a closed mesh (its
// is_collapse_topologically_valid and is_collapse_geometrically_valid), and the cost,
// placement and filter are the same policies CGAL's loop takes, on CGAL's Edge_profile.
#pragma once

#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_profile.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "meshprep/detail/cgal_mesh.h"

namespace wedge::meshprep {

namespace lazy_collapse_detail {

using Vertex = SurfaceMesh::Vertex_index;
using Halfedge = SurfaceMesh::Halfedge_index;
using Edge = SurfaceMesh::Edge_index;
using PointMap = SurfaceMesh::Property_map<Vertex, Point>;
using Profile = CGAL::Surface_mesh_simplification::Edge_profile<SurfaceMesh, PointMap, Kernel>;

// CGAL's are_shared_triangles_valid: the triangles (p0, p1, p2) and (p0, p2, p3), which
// share the edge p0 p2, are within 1e8 of each other's area and do not fold onto each
// other (their normals less than 179 degrees apart).
inline bool shared_triangles_valid(const Point& p0, const Point& p1, const Point& p2,
                                   const Point& p3) {
  const Kernel::Vector_3 n012 = CGAL::cross_product(p1 - p0, p2 - p0);
  const Kernel::Vector_3 n023 = CGAL::cross_product(p2 - p0, p3 - p0);
  const double l012 = n012.squared_length(), l023 = n023.squared_length();
  if (!(std::max(l012, l023) < 1e8 * std::min(l012, l023))) return false;
  const double dot = n012 * n023;
  const double cos_limit = std::cos(M_PI / 180);
  return dot > 0 || dot * dot <= cos_limit * cos_limit * l012 * l023;
}

// The third corner of the face on the edge of `h` (either side) that has neither v0 nor
// v1, or a null vertex (CGAL's find_exterior_link_triangle_3rd_vertex).
inline Vertex exterior_third(const SurfaceMesh& mesh, Halfedge h, Vertex v0, Vertex v1) {
  for (Halfedge side : {h, mesh.opposite(h)}) {
    const Vertex a = mesh.target(mesh.next(side)), b = mesh.source(mesh.prev(side));
    if (a == b && a != v0 && a != v1) return a;
  }
  return Vertex();
}

// CGAL's topological test for a closed mesh: the link condition (the vertices adjacent
// to both ends are the two across the edge's faces), no tetrahedron, and not the two faces
// of a pair folded onto each other.
inline bool topologically_valid(const SurfaceMesh& mesh, const Profile& profile) {
  const Halfedge h = profile.v0_v1(), back = profile.v1_v0();
  if (!CGAL::Euler::does_satisfy_link_condition(mesh.edge(h), mesh)) return false;
  if (CGAL::is_tetrahedron(h, mesh)) return false;
  return !(mesh.next(h) == mesh.opposite(mesh.prev(back)) &&
           mesh.prev(h) == mesh.opposite(mesh.next(back)));
}

// CGAL's geometric test: after the collapse to `w`, no two of the new faces that share a
// link edge, and no new face with the face outside the star across its link edge, fold
// onto each other.
inline bool geometrically_valid(const SurfaceMesh& mesh, const Profile& profile, const Point& w) {
  const std::vector<Vertex>& link = profile.link();
  const auto connection = [&](Vertex a, Vertex b) {
    const auto [h, found] = CGAL::halfedge(a, b, mesh);
    return found ? h : Halfedge();
  };
  for (size_t i = 0; i < link.size(); ++i) {
    const Vertex k1 = link[(i + link.size() - 1) % link.size()], k2 = link[i],
                 k3 = link[(i + 1) % link.size()];
    const Halfedge e12 = connection(k1, k2);
    const Halfedge e23 = k3 != k1 ? connection(k2, k3) : Halfedge();
    if (e12 != Halfedge() && e23 != Halfedge() &&
        !shared_triangles_valid(w, mesh.point(k1), mesh.point(k2), mesh.point(k3)))
      return false;
    for (const auto& [e, a, b] : {std::tuple{e12, k1, k2}, std::tuple{e23, k2, k3}}) {
      if (e == Halfedge()) continue;
      const Vertex far = exterior_third(mesh, e, profile.v0(), profile.v1());
      if (far != Vertex() &&
          !shared_triangles_valid(mesh.point(a), mesh.point(far), mesh.point(b), w))
        return false;
    }
  }
  return true;
}

}  // namespace lazy_collapse_detail

/// Collapses edges of the closed `mesh`, cheapest first, until none is left that
/// `policy` costs (a policy with CGAL's GetCost and GetPlacement interface and
/// Update_tag true: initialize, update_after_collapse, placement and cost of an
/// Edge_profile; none refuses) and `filter` lets through (CGAL's Filter interface); calls
/// `collapsed(kept)` after each. Costs are lazy (the file comment). Returns the number
/// of edges collapsed.
template <typename Policy, typename Filter, typename Collapsed>
size_t collapse_lazily(SurfaceMesh& mesh, const Policy& policy, const Filter& filter,
                       Collapsed&& collapsed) {
  using namespace lazy_collapse_detail;
  const PointMap points = mesh.points();
  const Kernel kernel;
  const auto profile_of = [&](Edge e) {
    return Profile(mesh.halfedge(e), mesh, kernel, get(CGAL::vertex_index, mesh), points,
                   get(CGAL::halfedge_index, mesh), false);
  };
  policy.initialize(mesh, points, kernel);
  // A queue entry: a cost and the edge. A costed entry holds the edge's cost as of its
  // version then, and is superseded by a newer version; an uncosted one (at most one an
  // edge, `pending`) asks for the edge to be costed, its cost the edge's last one: a guess.
  struct Entry {
    double cost;
    std::uint32_t edge, version;
    bool costed;
    bool operator>(const Entry& other) const { return cost > other.cost; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  const size_t edges = mesh.num_edges();
  std::vector<std::uint32_t> version(edges, 0);
  std::vector<std::uint8_t> pending(edges, 0);
  // The last cost of each edge. A refused edge is costed again at once when it is stale:
  // left for later, refused edges collapsed too late for their neighbours to follow (a
  // 200k-triangle torus's proxy grew by 12%).
  constexpr double kRefusedGuess = 0;
  std::vector<double> last(edges, kRefusedGuess);
  const auto cost_of = [&](Edge e) {
    const Profile profile = profile_of(e);
    return policy(profile, policy(profile));
  };
  for (Edge e : mesh.edges()) {
    if (const auto cost = cost_of(e)) {
      last[e.idx()] = *cost;
      queue.push({*cost, static_cast<std::uint32_t>(e.idx()), 0, true});
    }
  }
  size_t collapses = 0;
  while (!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    const Edge e(top.edge);
    if (mesh.is_removed(e)) continue;
    if (!top.costed) {
      pending[top.edge] = 0;
      if (const auto cost = cost_of(e)) {
        last[top.edge] = *cost;
        queue.push({*cost, top.edge, version[top.edge], true});
      } else {
        last[top.edge] = kRefusedGuess;
      }
      continue;
    }
    if (top.version != version[top.edge]) continue;
    const Profile profile = profile_of(e);
    if (!topologically_valid(mesh, profile)) continue;
    auto placement = policy(profile);
    // Costed once more: the cost is exact when this collapse is made, and an edge that
    // grew dearer goes back at its new cost.
    const auto cost = policy(profile, placement);
    if (!cost) {
      last[top.edge] = kRefusedGuess;
      continue;
    }
    if (*cost > top.cost) {
      last[top.edge] = *cost;
      queue.push({*cost, top.edge, version[top.edge], true});
      continue;
    }
    if (!geometrically_valid(mesh, profile, *placement)) placement = boost::none;
    if (placement) placement = filter(profile, placement);
    if (!placement) continue;
    const Vertex kept = CGAL::Euler::collapse_edge(e, mesh);
    mesh.point(kept) = *placement;
    policy.update_after_collapse(profile, kept);
    collapsed(kept);
    ++collapses;
    // Every edge about the kept vertex's neighbours (its own among them) is stale, as in
    // CGAL's loop. An edge further out can read a moved face too (through its link's
    // vertices), which the check before each collapse catches.
    for (Vertex a : CGAL::vertices_around_target(mesh.halfedge(kept), mesh))
      for (Halfedge h : CGAL::halfedges_around_target(a, mesh)) {
        const auto index = static_cast<std::uint32_t>(mesh.edge(h).idx());
        ++version[index];
        if (pending[index]) continue;
        pending[index] = 1;
        queue.push({last[index], index, version[index], false});
      }
  }
  return collapses;
}

}  // namespace wedge::meshprep
