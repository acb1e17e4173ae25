#include "meshprep/detail/sliver_zip.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/disjoint_sets.h"
#include "meshprep/detail/directed_edges.h"
#include "meshprep/detail/surface_check.h"

namespace wedge::meshprep {

namespace {

using Face = std::array<std::uint32_t, 3>;

// A border half-edge of a cluster: it runs from -> to in a cluster face, and `outside`
// (not in the cluster) runs to -> from.
struct BorderEdge {
  std::uint32_t from, to, outside;
};

// The fans that replace the outside faces of one cluster, or none when it cannot be zipped.
using Fans = std::vector<std::pair<std::uint32_t, std::vector<Face>>>;

// Zips one cluster whose border is `border`, its points ordered along the line by
// `along` (the coordinate of largest extent).
std::optional<Fans> zip_cluster(const TriangleMesh& mesh, const std::vector<BorderEdge>& border,
                                int axis) {
  const auto along = [&](std::uint32_t v) { return mesh.positions[v][size_t(axis)]; };
  // The two runs: border edges that go up the line and those that come back down, each
  // as the chain of its vertices from the lower end to the upper one.
  std::vector<BorderEdge> up, down;
  for (const BorderEdge& e : border) (along(e.from) < along(e.to) ? up : down).push_back(e);
  const auto chain = [&](std::vector<BorderEdge>& run, bool rising) -> std::vector<std::uint32_t> {
    const auto low = [&](const BorderEdge& e) { return rising ? e.from : e.to; };
    const auto high = [&](const BorderEdge& e) { return rising ? e.to : e.from; };
    std::sort(run.begin(), run.end(), [&](const BorderEdge& a, const BorderEdge& b) {
      return along(low(a)) < along(low(b));
    });
    std::vector<std::uint32_t> points;
    for (const BorderEdge& e : run) {
      if (!points.empty() && points.back() != low(e)) return {};  // a gap or an overlap
      if (points.empty()) points.push_back(low(e));
      points.push_back(high(e));
    }
    return points;
  };
  const std::vector<std::uint32_t> rising = chain(up, true), falling = chain(down, false);
  if (rising.size() < 2 || falling.size() < 2 || rising.front() != falling.front() ||
      rising.back() != falling.back())
    return std::nullopt;
  // Every point of both runs, in order along the line; two vertices at one point cannot
  // be stitched without welding them.
  std::vector<std::uint32_t> points;
  std::merge(rising.begin(), rising.end(), falling.begin(), falling.end(),
             std::back_inserter(points),
             [&](std::uint32_t a, std::uint32_t b) { return along(a) < along(b); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  for (size_t i = 1; i < points.size(); ++i)
    if (along(points[i]) == along(points[i - 1])) return std::nullopt;
  Fans fans;
  for (const BorderEdge& e : border) {
    // The outside face runs e.to -> e.from; it is split at the points strictly between.
    const Face& outside = mesh.triangles[e.outside];
    int k = 0;
    while (k < 3 && !(outside[size_t(k)] == e.to && outside[size_t((k + 1) % 3)] == e.from)) ++k;
    if (k == 3) return std::nullopt;
    const std::uint32_t apex = outside[size_t((k + 2) % 3)];
    const double start = along(e.to), end = along(e.from);
    std::vector<std::uint32_t> run{e.to};
    for (std::uint32_t p : points)
      if ((along(p) - start) * (along(p) - end) < 0) run.push_back(p);
    if (start > end)
      std::sort(run.begin() + 1, run.end(),
                [&](std::uint32_t a, std::uint32_t b) { return along(a) > along(b); });
    run.push_back(e.from);
    std::vector<Face> fan;
    for (size_t i = 0; i + 1 < run.size(); ++i) fan.push_back({run[i], run[i + 1], apex});
    fans.emplace_back(e.outside, std::move(fan));
  }
  return fans;
}

// One pass over the mesh: zips each cluster whose outside faces no earlier cluster of the
// pass has split. Returns the zero-area faces removed, or none when a cluster cannot be
// zipped.
std::optional<size_t> zip_pass(TriangleMesh& mesh) {
  const auto face_count = static_cast<std::uint32_t>(mesh.triangles.size());
  const DirectedEdges directed(mesh);
  const auto twin = [&](std::uint32_t from, std::uint32_t to) {
    return directed.face_running(to, from);
  };
  std::vector<bool> flat(face_count);
  DisjointSets clusters_of(face_count);
  for (std::uint32_t f = 0; f < face_count; ++f) flat[f] = zero_area(mesh, mesh.triangles[f]);
  for (std::uint32_t f = 0; f < face_count; ++f) {
    if (!flat[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const auto g = twin(mesh.triangles[f][size_t(k)], mesh.triangles[f][size_t((k + 1) % 3)]);
      if (!g) return std::nullopt;  // open: not this function's mesh
      if (flat[*g]) clusters_of.join(f, *g);
    }
  }
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> clusters;
  for (std::uint32_t f = 0; f < face_count; ++f)
    if (flat[f]) clusters[clusters_of.find(f)].push_back(f);
  std::vector<bool> removed(face_count), split(face_count);
  std::vector<std::vector<Face>> replacement(face_count);
  size_t zipped = 0;
  std::vector<std::uint32_t> roots;
  for (const auto& [root, faces] : clusters) roots.push_back(root);
  std::sort(roots.begin(), roots.end());  // the same result for any hash order
  for (const std::uint32_t root : roots) {
    const std::vector<std::uint32_t>& faces = clusters[root];
    std::vector<BorderEdge> border;
    std::array<double, 3> low{}, high{};
    bool first = true, touched = false;
    for (const std::uint32_t f : faces) {
      const Face& t = mesh.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const auto& p = mesh.positions[t[size_t(k)]];
        if (p == mesh.positions[t[size_t((k + 1) % 3)]]) return std::nullopt;  // a needle
        for (size_t a = 0; a < 3; ++a) {
          low[a] = first ? p[a] : std::min(low[a], p[a]);
          high[a] = first ? p[a] : std::max(high[a], p[a]);
        }
        first = false;
        const std::uint32_t g = *twin(t[size_t(k)], t[size_t((k + 1) % 3)]);
        if (clusters_of.find(g) == root && flat[g]) continue;
        touched = touched || split[g];
        border.push_back({t[size_t(k)], t[size_t((k + 1) % 3)], g});
      }
    }
    if (touched) continue;  // the next pass, once this pass's splits are in the mesh
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (high[size_t(a)] - low[size_t(a)] > high[size_t(axis)] - low[size_t(axis)]) axis = a;
    const std::optional<Fans> fans = zip_cluster(mesh, border, axis);
    if (!fans) return std::nullopt;
    for (const auto& [outside, fan] : *fans) {
      if (split[outside]) return std::nullopt;  // one face on two runs: not a line's border
      split[outside] = true;
      replacement[outside] = fan;
    }
    for (const std::uint32_t f : faces) removed[f] = true;
    zipped += faces.size();
  }
  std::vector<Face> triangles;
  triangles.reserve(mesh.triangles.size());
  for (std::uint32_t f = 0; f < face_count; ++f) {
    if (removed[f]) continue;
    if (split[f])
      triangles.insert(triangles.end(), replacement[f].begin(), replacement[f].end());
    else
      triangles.push_back(mesh.triangles[f]);
  }
  mesh.triangles = std::move(triangles);
  return zipped;
}

}  // namespace

size_t zip_collinear_slivers(TriangleMesh& mesh) {
  TriangleMesh work = mesh;
  size_t removed = 0;
  // Each pass zips at least one cluster while any is left (the first of them in order
  // touches no split face); a cluster's outside faces can meet another cluster only at
  // a face's other edges, so a few passes suffice in practice and the bound is a guard.
  for (int pass = 0; pass < 16; ++pass) {
    const std::optional<size_t> zipped = zip_pass(work);
    if (!zipped) return 0;
    removed += *zipped;
    if (*zipped == 0) break;
  }
  const SurfaceDefects defects = check_surface(work);
  if (!defects.polygon_mesh() || defects.boundary_edges > 0 || defects.zero_area_faces > 0)
    return 0;
  mesh = std::move(work);
  return removed;
}

}  // namespace wedge::meshprep
