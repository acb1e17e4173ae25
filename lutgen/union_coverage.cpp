// One of the few CGAL translation units (docs/architecture.md): the exact polygon union.
#include "lutgen/union_coverage.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <iterator>

namespace wedge {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPolygon = CGAL::Polygon_2<Kernel>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

Polygon2 rounded(const ExactPolygon& polygon) {
  Polygon2 loop;
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    loop.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
  return loop;
}

}  // namespace

std::vector<Polygon2> union_boundaries(const std::vector<Polygon2>& polygons) {
  std::vector<ExactPolygon> exact;
  for (const Polygon2& polygon : polygons) {
    ExactPolygon p;
    for (const glm::dvec2& v : polygon) {
      const Kernel::Point_2 point(v.x, v.y);
      if (p.size() == 0 || *(p.vertices_end() - 1) != point) p.push_back(point);
    }
    while (p.size() > 1 && *p.vertices_begin() == *(p.vertices_end() - 1))
      p.erase(p.vertices_end() - 1);
    // A projected planar simple polygon stays simple; degenerate ones cover nothing.
    if (p.size() < 3 || !p.is_simple() || p.orientation() == CGAL::COLLINEAR) continue;
    if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
    exact.push_back(std::move(p));
  }
  std::vector<Polygon2> loops;
  if (exact.empty()) return loops;
  CGAL::Polygon_set_2<Kernel> set;
  set.join(exact.begin(), exact.end());
  std::vector<ExactPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  for (const ExactPolygonWithHoles& piece : pieces) {
    loops.push_back(rounded(piece.outer_boundary()));
    for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole)
      loops.push_back(rounded(*hole));
  }
  return loops;
}

double union_coverage(const std::vector<Polygon2>& polygons, const EdgeTermFunction& edge_term) {
  double coverage = 0;
  for (const Polygon2& loop : union_boundaries(polygons)) {
    const LoopClassification classification = classify_loop(loop);
    coverage += classification.orientation * loop_coverage(loop, edge_term);
  }
  return coverage;
}

}  // namespace wedge
