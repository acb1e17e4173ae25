#include "meshprep/detail/sheet_slab.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/disjoint_sets.h"
#include "formats/area_normal.h"
#include "meshprep/detail/directed_edges.h"

namespace wedge::meshprep {

double sheet_slab_thickness(const TriangleMesh& sheet) {
  std::array<double, 3> low{}, high{};
  double largest = 0;
  for (size_t i = 0; i < sheet.positions.size(); ++i)
    for (size_t a = 0; a < 3; ++a) {
      const double c = sheet.positions[i][a];
      low[a] = i == 0 ? c : std::min(low[a], c);
      high[a] = i == 0 ? c : std::max(high[a], c);
      largest = std::max(largest, std::abs(c));
    }
  const double diagonal = std::hypot(high[0] - low[0], high[1] - low[1], high[2] - low[2]);
  return std::max(diagonal / 2000, std::ldexp(largest, -12));
}

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// Per face of `sheet`, whether its connected component has a border (is a sheet to
// thicken) rather than being closed (a solid part, kept as it is).
std::vector<bool> faces_of_open_parts(const TriangleMesh& sheet, const DirectedEdges& directed) {
  const auto faces = static_cast<std::uint32_t>(sheet.triangles.size());
  DisjointSets parts(faces);
  std::vector<bool> bordered(faces, false);
  for (std::uint32_t f = 0; f < faces; ++f)
    for (size_t k = 0; k < 3; ++k) {
      const std::uint32_t u = sheet.triangles[f][k], v = sheet.triangles[f][(k + 1) % 3];
      if (const auto twin = directed.face_running(v, u))
        parts.join(f, *twin);
      else
        bordered[f] = true;
    }
  std::vector<bool> open_root(faces, false);
  for (std::uint32_t f = 0; f < faces; ++f)
    if (bordered[f]) open_root[parts.find(f)] = true;
  std::vector<bool> open(faces);
  for (std::uint32_t f = 0; f < faces; ++f) open[f] = open_root[parts.find(f)];
  return open;
}

}  // namespace

TriangleMesh sheet_slab(const TriangleMesh& sheet, double thickness) {
  const DirectedEdges directed(sheet);
  const std::vector<bool> open = faces_of_open_parts(sheet, directed);
  const std::vector<std::array<double, 3>> normals = area_vertex_normals(sheet);
  TriangleMesh slab;
  // Front vertices keep the sheet's indices; a sheet vertex gets a back copy when an open
  // part uses it (a closed part, already a solid, stays one layer where it is).
  std::vector<std::uint32_t> back(sheet.positions.size(), kNone);
  for (size_t f = 0; f < sheet.triangles.size(); ++f)
    if (open[f])
      for (std::uint32_t v : sheet.triangles[f]) back[v] = 0;
  slab.positions = sheet.positions;
  for (size_t v = 0; v < sheet.positions.size(); ++v) {
    if (back[v] == kNone) continue;
    const auto& m = normals[v];
    const double length = std::hypot(m[0], m[1], m[2]);
    // A vertex whose faces' normals cancel (a sheet folded flat onto itself) has no side
    // to move to; it stays, and its faces' own areas keep the slab's faces apart.
    const double step = length > 0 ? thickness / (2 * length) : 0;
    std::array<double, 3> behind{};
    for (size_t a = 0; a < 3; ++a) {
      slab.positions[v][a] = sheet.positions[v][a] + step * m[a];
      behind[a] = sheet.positions[v][a] - step * m[a];
    }
    back[v] = static_cast<std::uint32_t>(slab.positions.size());
    slab.positions.push_back(behind);
  }
  for (const auto& t : sheet.triangles) slab.triangles.push_back(t);
  for (size_t f = 0; f < sheet.triangles.size(); ++f) {
    if (!open[f]) continue;
    const auto& t = sheet.triangles[f];
    slab.triangles.push_back({back[t[2]], back[t[1]], back[t[0]]});
  }
  // A border edge runs u -> v in its one face; the rim runs v -> u on the front and
  // u -> v on the back (whose faces run it v -> u).
  for (const auto& t : sheet.triangles)
    for (size_t k = 0; k < 3; ++k) {
      const std::uint32_t u = t[k], v = t[(k + 1) % 3];
      if (directed.face_running(v, u)) continue;
      slab.triangles.push_back({v, u, back[u]});
      slab.triangles.push_back({v, back[u], back[v]});
    }
  return slab;
}

}  // namespace wedge::meshprep
