#include "meshprep/shadow_lod.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "meshprep/detail/cgal_mesh.h"
#include "meshprep/detail/inside_collapse.h"
#include "meshprep/detail/lazy_collapse.h"
#include "meshprep/detail/proxy_defects.h"
#include "meshprep/detail/stage_times.h"
#include "meshprep/proxy_checks.h"
#include "meshprep/proxy_sink.h"
#include "meshprep/self_shadow.h"

namespace wedge::meshprep {

namespace {

using inside_collapse::InsideQuadricPolicy;
using inside_collapse::NoCrossing;
using inside_collapse::Quadrics;
using inside_collapse::Vertex;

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
        const SurfaceSamples covered =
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

}  // namespace wedge::meshprep
