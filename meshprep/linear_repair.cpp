#include "meshprep/detail/linear_repair.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "formats/area_normal.h"
#include "formats/half_edges.h"
#include "meshprep/detail/planar_hole.h"
#include "meshprep/detail/solid_orientation.h"
#include "meshprep/detail/surface_check.h"

namespace wedge::meshprep {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// Half-edge h = 3 f + k of a mesh runs from corner k of face f to corner k + 1
// (half_edges.h), opposite its apex.
struct HalfEdges {
  const std::vector<std::array<std::uint32_t, 3>>& triangles;
  std::uint32_t from(std::uint32_t h) const { return half_edge_from(triangles, h); }
  std::uint32_t to(std::uint32_t h) const { return half_edge_to(triangles, h); }
  std::uint32_t apex(std::uint32_t h) const { return triangles[h / 3][(h % 3 + 2) % 3]; }
};

// Each half-edge's partner on the same undirected edge (kNone on a border), and whether
// the two run it the same way. Nothing when an edge has three or more faces, or two faces
// on all three corners (a duplicate face).
struct EdgePartners {
  std::vector<std::uint32_t> across;
  std::vector<std::uint8_t> same_way;
};

std::optional<EdgePartners> edge_partners(const TriangleMesh& mesh) {
  const HalfEdges half{mesh.triangles};
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size() * 3);
  // The half-edges of one edge share a bucket (half_edges.h).
  const HalfEdgeBuckets buckets = bucket_half_edges(mesh.triangles, mesh.positions.size());
  const std::vector<std::uint32_t>& start = buckets.start;
  const std::vector<std::uint32_t>& bucket = buckets.half_edges;
  const auto high = [&](std::uint32_t h) { return std::max(half.from(h), half.to(h)); };
  EdgePartners partners{std::vector<std::uint32_t>(count, kNone),
                        std::vector<std::uint8_t>(count, 0)};
  std::vector<bool> matched(count, false);
  for (size_t v = 0; v + 1 < start.size(); ++v)
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const std::uint32_t h = bucket[i];
      if (matched[h]) continue;
      std::uint32_t partner = kNone;
      for (std::uint32_t j = i + 1; j < start[v + 1]; ++j) {
        const std::uint32_t g = bucket[j];
        if (high(g) != high(h)) continue;
        if (partner != kNone) return std::nullopt;  // a third face on the edge
        partner = g;
      }
      if (partner == kNone) continue;
      if (half.apex(h) == half.apex(partner)) return std::nullopt;  // a duplicate face
      matched[partner] = true;
      partners.across[h] = partner, partners.across[partner] = h;
      partners.same_way[h] = partners.same_way[partner] = half.from(h) == half.from(partner);
    }
  return partners;
}

// Turns the faces of each component that disagree with its majority; returns how many
// turned, or nothing for a component that no choice orients (a Moebius strip).
std::optional<size_t> orient_components(TriangleMesh& mesh, const EdgePartners& partners) {
  const size_t faces = mesh.triangles.size();
  std::vector<std::int8_t> turn(faces, -1);
  std::vector<std::uint32_t> order;
  order.reserve(faces);
  size_t turned = 0;
  for (std::uint32_t seed = 0; seed < faces; ++seed) {
    if (turn[seed] >= 0) continue;
    const size_t first = order.size();
    turn[seed] = 0;
    order.push_back(seed);
    size_t ones = 0;
    for (size_t head = first; head < order.size(); ++head) {
      const std::uint32_t f = order[head];
      ones += static_cast<size_t>(turn[f]);
      for (std::uint32_t h = 3 * f; h < 3 * f + 3; ++h) {
        const std::uint32_t g = partners.across[h];
        if (g == kNone) continue;
        // Partners that run their edge the same way need opposite turns.
        const auto want = static_cast<std::int8_t>(turn[f] ^ partners.same_way[h]);
        if (turn[g / 3] < 0) {
          turn[g / 3] = want;
          order.push_back(g / 3);
        } else if (turn[g / 3] != want) {
          return std::nullopt;
        }
      }
    }
    const bool turn_marked = 2 * ones <= order.size() - first;
    for (size_t i = first; i < order.size(); ++i) {
      auto& t = mesh.triangles[order[i]];
      if ((turn[order[i]] == 1) == turn_marked) {
        std::swap(t[1], t[2]);
        ++turned;
      }
    }
  }
  return turned;
}

// Fills every hole of the consistently oriented, manifold `mesh`: by its planar
// triangulation, else by `search`, else by a fan about its centroid. False where a
// border passes a vertex twice.
bool fill_holes(TriangleMesh& mesh, const HoleSearch& search, RepairReport& report) {
  const HalfEdges half{mesh.triangles};
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size() * 3);
  const std::optional<EdgePartners> partners = edge_partners(mesh);
  if (!partners) return false;
  // A face's half-edge a -> b without a partner borders a hole that runs b -> a; a
  // manifold vertex starts at most one such border edge.
  std::vector<std::uint32_t> border_next(mesh.positions.size(), kNone);
  std::vector<std::uint32_t> border_apex(mesh.positions.size(), kNone);
  std::vector<std::uint32_t> starts;
  for (std::uint32_t h = 0; h < count; ++h) {
    if (partners->across[h] != kNone) continue;
    if (border_next[half.to(h)] != kNone) return false;
    border_next[half.to(h)] = half.from(h);
    border_apex[half.to(h)] = half.apex(h);
    starts.push_back(half.to(h));
  }
  std::vector<bool> walked(mesh.positions.size(), false);
  for (std::uint32_t start : starts) {
    if (walked[start]) continue;
    std::vector<std::uint32_t> ring;
    std::vector<std::array<double, 3>> points, third;
    for (std::uint32_t v = start; !walked[v]; v = border_next[v]) {
      walked[v] = true;
      ring.push_back(v);
      points.push_back(mesh.positions[v]);
      third.push_back(mesh.positions[border_apex[v]]);
    }
    if (border_next[ring.back()] != start) return false;
    auto patch = triangulate_planar_hole(points);
    if (patch.empty()) patch = search(points, third);
    if (patch.empty()) {
      std::array<double, 3> centre{0, 0, 0};
      for (const auto& p : points)
        for (size_t a = 0; a < 3; ++a) centre[a] += p[a] / static_cast<double>(points.size());
      const auto index = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.push_back(centre);
      ring.push_back(index);
      for (std::uint32_t i = 0; i + 1 < ring.size(); ++i)
        patch.push_back({i, (i + 1) % static_cast<std::uint32_t>(ring.size() - 1),
                         static_cast<std::uint32_t>(ring.size() - 1)});
      ++report.holes_fanned;
    } else {
      ++report.holes_filled;
    }
    for (const auto& t : patch) {
      mesh.triangles.push_back({ring[t[0]], ring[t[1]], ring[t[2]]});
      const auto n = area_normal(mesh, mesh.triangles.back());
      report.hole_area_added += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
    report.hole_triangles_added += patch.size();
  }
  return true;
}

}  // namespace

std::optional<RepairResult> repair_linear(const TriangleMesh& input, const HoleSearch& search) {
  // Copies of one point (an exporter's seams) made one, as CGAL's soup repair does, so
  // that the faces on either side of a seam meet across an edge.
  RepairResult result{make_welded_mesh(input.positions, input.triangles, "repair"), {}};
  const TriangleMesh& welded = result.mesh;
  result.report.points_merged = input.positions.size() - welded.positions.size();
  for (const auto& t : welded.triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || zero_area(welded, t)) return std::nullopt;
  const std::optional<EdgePartners> partners = edge_partners(welded);
  if (!partners) return std::nullopt;
  const std::optional<size_t> turned = orient_components(result.mesh, *partners);
  if (!turned) return std::nullopt;
  result.report.polygons_reoriented = *turned;
  // A vertex of two fans the filling refuses where it is on a border, and the last check
  // where it is not.
  if (!fill_holes(result.mesh, search, result.report)) return std::nullopt;
  if (!check_surface(result.mesh).sound()) return std::nullopt;
  result.report.faces_flipped_outward = orient_outward(result.mesh);
  return result;
}

}  // namespace wedge::meshprep
