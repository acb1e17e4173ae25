// A uniform grid of a halfedge mesh's faces, by their boxes: the shadow proxy's
// collapses test their new faces against the faces near them (docs/shadow-lod.md
// section 2, "No crossings"). CGAL types; included by the simplification alone.
#pragma once

#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "meshprep/detail/cgal_mesh.h"

namespace wedge::meshprep {

// The proxy's faces in a uniform grid of cubes, so that a collapse can test its new faces
// against the faces near them: CGAL's collapse tests only the faces around the edge, and
// an inward collapse in a part thinner than the tolerance would cross its far side.
// Entries go stale as faces move or go; every query reads the mesh as it is.
class FaceGrid {
  using Vertex = SurfaceMesh::Vertex_index;
  using Face = SurfaceMesh::Face_index;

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

}  // namespace wedge::meshprep
