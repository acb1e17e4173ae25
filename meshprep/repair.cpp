#include "meshprep/repair.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "meshprep/detail/cgal_mesh.h"
#include "meshprep/detail/linear_repair.h"
#include "meshprep/detail/planar_hole.h"
#include "meshprep/detail/sliver_zip.h"
#include "meshprep/detail/solid_orientation.h"
#include "meshprep/detail/surface_check.h"

namespace wedge::meshprep {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

using Face = SurfaceMesh::Face_index;

// Longest hole (in border edges) for which CGAL's cubic hole search may run, and the
// search's budget over all holes of a mesh: the sum of their lengths cubed may reach this
// many per input triangle, and always one longest hole's worth. At about 26 ns per unit
// that is 27 us per triangle at most; a sphere with 30% of its faces dropped at random
// asks about 1200. Past it, holes get a fan: a soup of thousands of 100-edge holes would
// otherwise search for minutes.
constexpr size_t kMaxCubicHoleLength = 200;
constexpr double kCubicBudgetPerTriangle = 1024;
using Halfedge = SurfaceMesh::Halfedge_index;
constexpr std::uint32_t kUnused = 0xffffffffu;

// A polygon's points, for telling which polygons orient_polygon_soup reversed.
std::vector<Point> polygon_points(const PolygonSoup& soup, size_t polygon) {
  std::vector<Point> points;
  for (size_t index : soup.polygons[polygon]) points.push_back(soup.points[index]);
  return points;
}

void repair_soup(PolygonSoup& soup, RepairReport& report) {
  const size_t points_before = soup.points.size(), polygons_before = soup.polygons.size();
  // Duplicate polygons collapse to one copy whichever their orientation: a double-sided
  // card becomes one sheet that the hole filling later closes.
  PMP::repair_polygon_soup(
      soup.points, soup.polygons,
      CGAL::parameters::erase_all_duplicates(false).require_same_orientation(false));
  report.points_merged = points_before - std::min(points_before, soup.points.size());
  report.polygons_removed = polygons_before - soup.polygons.size();

  PolygonSoup before = soup;
  PMP::orient_polygon_soup(soup.points, soup.polygons);
  report.points_split = soup.points.size() - before.points.size();
  for (size_t p = 0; p < soup.polygons.size(); ++p)
    if (polygon_points(soup, p) != polygon_points(before, p)) ++report.polygons_reoriented;
}

double area_of(const std::vector<Face>& faces, const SurfaceMesh& mesh) {
  double area = 0;
  for (Face f : faces) area += PMP::face_area(f, mesh);
  return area;
}

// The bounded last resort for a hole that is neither near planar nor short (a scan's long,
// winding border): a fan from a new vertex at the border's centroid. It always closes
// the hole with a 2-manifold patch, in time linear in the hole's length; the patch may
// be far from fair, which a shadow caster's silhouette tolerates better than a hole.
std::vector<Face> fan_hole(SurfaceMesh& mesh, Halfedge border) {
  std::vector<Halfedge> ring;
  double centroid[3] = {0, 0, 0};
  for (Halfedge h : CGAL::halfedges_around_face(border, mesh)) {
    ring.push_back(h);
    const Point& p = mesh.point(mesh.source(h));
    centroid[0] += p.x(), centroid[1] += p.y(), centroid[2] += p.z();
  }
  const double n = static_cast<double>(ring.size());
  const auto centre = mesh.add_vertex(Point(centroid[0] / n, centroid[1] / n, centroid[2] / n));
  std::vector<Face> added;
  for (Halfedge h : ring) {
    const Face f = mesh.add_face(mesh.source(h), mesh.target(h), centre);
    if (f == SurfaceMesh::null_face()) {
      // A border that passes a vertex twice cannot take a fan: undo the partial one.
      for (Face partial : added) CGAL::Euler::remove_face(mesh.halfedge(partial), mesh);
      if (mesh.is_isolated(centre)) mesh.remove_vertex(centre);
      return {};
    }
    added.push_back(f);
  }
  return added;
}

// The border's planar triangulation added as faces (planar_hole.h); on a face that the
// mesh cannot take (an edge already there), the partial patch is undone.
std::vector<Face> fill_planar_hole(SurfaceMesh& mesh, Halfedge border) {
  std::vector<SurfaceMesh::Vertex_index> ring;
  std::vector<std::array<double, 3>> points;
  for (Halfedge h : CGAL::halfedges_around_face(border, mesh)) {
    ring.push_back(mesh.source(h));
    const Point& p = mesh.point(ring.back());
    points.push_back({p.x(), p.y(), p.z()});
  }
  std::vector<Face> added;
  for (const auto& t : triangulate_planar_hole(points)) {
    const Face f = mesh.add_face(ring[t[0]], ring[t[1]], ring[t[2]]);
    if (f == SurfaceMesh::null_face()) {
      for (Face partial : added) CGAL::Euler::remove_face(mesh.halfedge(partial), mesh);
      return {};
    }
    added.push_back(f);
  }
  return added;
}

// What is left of the cubic hole search's budget over a mesh's holes.
class CubicBudget {
 public:
  explicit CubicBudget(size_t input_triangles)
      : left_(std::max(kLongest * kLongest * kLongest,
                       kCubicBudgetPerTriangle * static_cast<double>(input_triangles))) {}
  /// Whether a hole of `length` border edges may be searched; if so, its share is spent.
  bool take(size_t length) {
    const double cube = std::pow(static_cast<double>(length), 3);
    if (static_cast<double>(length) > kLongest || cube > left_) return false;
    left_ -= cube;
    return true;
  }

 private:
  static constexpr double kLongest = kMaxCubicHoleLength;
  double left_;
};

void fill_holes(SurfaceMesh& mesh, size_t input_triangles, RepairReport& report) {
  std::vector<Halfedge> borders;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(borders));
  CubicBudget cubic(input_triangles);
  for (Halfedge border : borders) {
    // Near-planar holes, the usual ones in exports, get a constrained Delaunay
    // triangulation on their own plane. Others go to CGAL's search over all
    // triangulations, which is O(n^3) in the hole's length, so only short holes; the rest
    // get a centroid fan. Every step is a function of the mesh alone: CGAL's 3D Delaunay
    // step is off, since its result depends on heap addresses (planar_hole.h).
    std::vector<Face> added = fill_planar_hole(mesh, border);
    if (added.empty() && cubic.take(CGAL::halfedges_around_face(border, mesh).size())) {
      PMP::triangulate_hole(mesh, border, std::back_inserter(added),
                            CGAL::parameters::use_delaunay_triangulation(false));
    }
    if (added.empty()) {
      added = fan_hole(mesh, border);
      if (added.empty()) {
        ++report.holes_unfilled;
        continue;
      }
      ++report.holes_fanned;
    } else {
      ++report.holes_filled;
    }
    report.hole_triangles_added += added.size();
    report.hole_area_added += area_of(added, mesh);
  }
}

}  // namespace

size_t RepairReport::total() const {
  return points_merged + polygons_removed + polygons_reoriented + points_split +
         border_edges_stitched + non_manifold_vertices_split + degenerate_faces_removed +
         holes_filled + holes_fanned + faces_flipped_outward;
}

std::string RepairReport::describe() const {
  const RepairReport& r = *this;
  std::string text;
  auto item = [&](size_t count, const char* what) {
    if (count == 0) return;
    text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + what;
  };
  item(r.points_merged, "duplicate points merged");
  item(r.polygons_removed, "degenerate or duplicate polygons removed");
  item(r.polygons_reoriented, "polygons reoriented");
  item(r.points_split, "points split at non-manifold edges");
  item(r.border_edges_stitched, "border edges stitched");
  item(r.non_manifold_vertices_split, "non-manifold vertices split");
  item(r.degenerate_faces_removed, "degenerate faces removed");
  item(r.holes_filled, "holes filled");
  item(r.holes_fanned, "long holes closed by a centroid fan");
  item(r.holes_unfilled, "holes left unfilled");
  item(r.faces_flipped_outward, "faces turned outward");
  return text;
}

PolygonSoup to_soup(const TriangleMesh& mesh) {
  PolygonSoup soup;
  soup.points.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) soup.points.emplace_back(p[0], p[1], p[2]);
  soup.polygons.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) soup.polygons.push_back({t[0], t[1], t[2]});
  return soup;
}

SurfaceMesh halfedge_mesh(const TriangleMesh& input) {
  const PolygonSoup soup = to_soup(input);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  return mesh;
}

TriangleMesh to_triangle_mesh(const SurfaceMesh& mesh) {
  TriangleMesh result;
  result.positions.reserve(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    result.positions.push_back({p.x(), p.y(), p.z()});
  }
  result.triangles.reserve(mesh.number_of_faces());
  for (Face f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto vertex : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) t[static_cast<size_t>(k++)] = static_cast<std::uint32_t>(vertex.idx());
    result.triangles.push_back(t);
  }
  return result;
}

size_t zero_area_face_count(const TriangleMesh& mesh) {
  return static_cast<size_t>(std::count_if(mesh.triangles.begin(), mesh.triangles.end(),
                                           [&](const auto& t) { return zero_area(mesh, t); }));
}

size_t remove_zero_area_faces(TriangleMesh& mesh) {
  const size_t flat = zero_area_face_count(mesh);
  if (flat == 0) return 0;
  // CGAL's flips and collapses first, kept where they leave the mesh closed even when
  // some faces remain; chains of caps along one line, which no flip removes, are zipped.
  SurfaceMesh halfedges = halfedge_mesh(mesh);
  PMP::remove_degenerate_faces(halfedges);
  halfedges.collect_garbage();
  TriangleMesh repaired = to_triangle_mesh(halfedges);
  const SurfaceDefects defects = check_surface(repaired);
  if (!defects.polygon_mesh() || defects.boundary_edges > 0) repaired = mesh;
  if (zero_area_face_count(repaired) > 0 && zip_collinear_slivers(repaired) == 0) return 0;
  mesh = std::move(repaired);
  return flat;
}

TriangleMesh oriented_sheet(const TriangleMesh& input) {
  PolygonSoup soup = to_soup(input);
  RepairReport steps;
  repair_soup(soup, steps);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  PMP::stitch_borders(mesh);
  PMP::remove_degenerate_faces(mesh);
  // Whatever stays degenerate is a line, which casts nothing: it goes, and the fans it
  // leaves meeting at a vertex are split apart.
  std::vector<Face> degenerate;
  for (Face f : mesh.faces())
    if (PMP::is_degenerate_triangle_face(f, mesh)) degenerate.push_back(f);
  for (Face f : degenerate) CGAL::Euler::remove_face(mesh.halfedge(f), mesh);
  PMP::duplicate_non_manifold_vertices(mesh);
  mesh.collect_garbage();
  PMP::triangulate_faces(mesh);
  mesh.collect_garbage();
  TriangleMesh sheet = to_triangle_mesh(mesh);
  // Removing faces leaves their isolated vertices behind; the slab has no use for them.
  std::vector<std::uint32_t> index(sheet.positions.size(), kUnused);
  TriangleMesh compact;
  for (auto& t : sheet.triangles)
    for (std::uint32_t& v : t) {
      if (index[v] == kUnused) {
        index[v] = static_cast<std::uint32_t>(compact.positions.size());
        compact.positions.push_back(sheet.positions[v]);
      }
      v = index[v];
    }
  compact.triangles = std::move(sheet.triangles);
  return compact;
}

RepairResult repair_mesh(const TriangleMesh& input) {
  RepairResult result;
  RepairReport& report = result.report;
  // A mesh that is already a closed 2-manifold without degenerate faces gives CGAL's
  // steps nothing to do; only its orientation may need turning.
  if (check_surface(input).sound()) {
    result.mesh = input;
    report.faces_flipped_outward = orient_outward(result.mesh);
    return result;
  }
  // CGAL's search over a non-planar hole's triangulations, as fill_holes runs it, on the
  // border's points alone; each triple in increasing border order runs with the border.
  CubicBudget cubic(input.triangles.size());
  const auto search = [&](const std::vector<std::array<double, 3>>& ring,
                          const std::vector<std::array<double, 3>>& third) {
    std::vector<std::array<std::uint32_t, 3>> patch;
    if (!cubic.take(ring.size())) return patch;
    std::vector<Point> points, far;
    for (const auto& p : ring) points.emplace_back(p[0], p[1], p[2]);
    for (const auto& p : third) far.emplace_back(p[0], p[1], p[2]);
    std::vector<CGAL::Triple<int, int, int>> triples;
    PMP::triangulate_hole_polyline(points, far, std::back_inserter(triples),
                                   CGAL::parameters::use_delaunay_triangulation(false));
    for (const auto& t : triples) {
      std::array<std::uint32_t, 3> face{static_cast<std::uint32_t>(t.first),
                                        static_cast<std::uint32_t>(t.second),
                                        static_cast<std::uint32_t>(t.third)};
      std::sort(face.begin(), face.end());
      patch.push_back(face);
    }
    return patch;
  };
  if (std::optional<RepairResult> linear = repair_linear(input, search)) return std::move(*linear);
  PolygonSoup soup = to_soup(input);
  repair_soup(soup, report);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  report.border_edges_stitched = PMP::stitch_borders(mesh);
  report.non_manifold_vertices_split = PMP::duplicate_non_manifold_vertices(mesh);
  const size_t faces_before = mesh.number_of_faces();
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  report.degenerate_faces_removed = faces_before - mesh.number_of_faces();
  fill_holes(mesh, input.triangles.size(), report);
  // Hole filling adds only triangles; a polygonal soup face would still need splitting.
  PMP::triangulate_faces(mesh);
  mesh.collect_garbage();
  result.mesh = to_triangle_mesh(mesh);
  // Orientation by enclosed volume and nesting (solid_orientation.h), not CGAL's
  // orient_to_bound_a_volume, whose precondition (no self-intersections) CAD parts break.
  if (check_surface(result.mesh).boundary_edges == 0)
    report.faces_flipped_outward = orient_outward(result.mesh);
  return result;
}

}  // namespace wedge::meshprep
