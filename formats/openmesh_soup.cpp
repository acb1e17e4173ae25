#include "formats/detail/openmesh_soup.h"

namespace wedge {

OpenMesh::VertexHandle SoupImporter::add_point(double x, double y, double z) {
  points.push_back({x, y, z});
  return VertexHandle(static_cast<int>(points.size() - 1));
}

OpenMesh::FaceHandle SoupImporter::add_face(const VHandles& corners) {
  std::vector<std::uint32_t> polygon;
  for (const VertexHandle& v : corners) {
    // A reader's out-of-range index becomes an invalid handle; such a face is dropped
    // rather than pointing past the points.
    if (!v.is_valid() || static_cast<size_t>(v.idx()) >= points.size()) return FaceHandle();
    polygon.push_back(static_cast<std::uint32_t>(v.idx()));
  }
  polygons.push_back(std::move(polygon));
  return FaceHandle(static_cast<int>(polygons.size() - 1));
}

void SoupImporter::set_point(VertexHandle v, const OpenMesh::Vec3f& p) {
  if (v.is_valid() && static_cast<size_t>(v.idx()) < points.size())
    points[static_cast<size_t>(v.idx())] = {p[0], p[1], p[2]};
}

}  // namespace wedge
