#include "formats/mesh_import.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

#include "core/errors.h"
#include "core/file_io.h"
#include "formats/detail/mesh_header_check.h"
#include "formats/detail/obj_reader.h"
#include "formats/detail/openmesh_soup.h"

namespace wedge {

namespace {

constexpr std::uint32_t kUnused = ~std::uint32_t{0};

// Hash of a position's bit pattern (FNV-1a over the three doubles).
std::uint64_t position_hash(const std::array<double, 3>& p) {
  std::uint64_t hash = 1469598103934665603ull;
  for (double c : p) {
    std::uint64_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    hash = (hash ^ bits) * 1099511628211ull;
  }
  return hash ^ (hash >> 29);
}

// The welded positions with an open-addressing table of their indices (linear probing,
// at most half full): one allocation for the whole mesh instead of one node per vertex.
class WeldTable {
 public:
  WeldTable(std::vector<std::array<double, 3>>& welded, size_t capacity) : welded_(welded) {
    size_t size = 16;
    while (size < 2 * capacity) size *= 2;
    slots_.assign(size, kUnused);
  }

  // The index of `p` among the welded positions, added when new.
  std::uint32_t index_of(const std::array<double, 3>& p) {
    const size_t mask = slots_.size() - 1;
    for (size_t slot = position_hash(p) & mask;; slot = (slot + 1) & mask) {
      std::uint32_t& entry = slots_[slot];
      if (entry == kUnused) {
        entry = static_cast<std::uint32_t>(welded_.size());
        welded_.push_back(p);
        return entry;
      }
      if (std::memcmp(welded_[entry].data(), p.data(), sizeof p) == 0) return entry;
    }
  }

 private:
  std::vector<std::array<double, 3>>& welded_;
  std::vector<std::uint32_t> slots_;
};

}  // namespace

size_t TriangleMesh::boundary_edges() const {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return static_cast<size_t>(
      std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second == 1; }));
}

void LenientDrops::add(size_t dropped_faces, size_t dropped_vertices, const std::string& why) {
  if (first.empty()) first = why;
  faces += dropped_faces;
  vertices += dropped_vertices;
}

std::string LenientDrops::warning(const std::string& where) const {
  if (faces == 0 && vertices == 0) return {};
  return where + ": --lenient dropped " + std::to_string(faces) + " faces and " +
         std::to_string(vertices) + " vertices (first: " + first + ")";
}

TriangleMesh make_welded_mesh(const std::vector<std::array<double, 3>>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::string& where, LenientDrops* lenient) {
  TriangleMesh result;
  result.positions.reserve(positions.size());
  WeldTable welded(result.positions, positions.size());
  std::vector<std::uint32_t> remap(positions.size(), kUnused);
  result.triangles.reserve(triangles.size());
  const auto refuse = [&](const std::string& why) {
    if (!lenient) throw InputError(where + ": " + why);
    lenient->add(1, 0, why);
  };
  for (size_t t = 0; t < triangles.size(); ++t) {
    // A face is kept whole or dropped whole: check all three corners first.
    bool sound = true;
    for (int k = 0; k < 3 && sound; ++k) {
      const std::uint32_t index = triangles[t][k];
      if (index >= positions.size()) {
        refuse("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(index) +
               " of " + std::to_string(positions.size()));
        sound = false;
      } else if (!std::all_of(positions[index].begin(), positions[index].end(),
                              [](double c) { return std::isfinite(c); })) {
        refuse("vertex " + std::to_string(index) + ": expected finite coordinates");
        sound = false;
      }
    }
    if (!sound) continue;
    std::array<std::uint32_t, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t index = triangles[t][k];
      if (remap[index] == kUnused) {
        std::array<double, 3> position = positions[index];
        for (double& c : position) c += 0.0;  // -0 welds with +0
        remap[index] = welded.index_of(position);
      }
      triangle[k] = remap[index];
    }
    result.triangles.push_back(triangle);
  }
  return result;
}

namespace {

void check_mesh_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  require_regular_file(file);
  const std::string extension = lowercase_extension(file);
  if (extension != ".obj" && extension != ".ply" && extension != ".off" && extension != ".stl") {
    throw InputError(name + ": expected a mesh in .obj, .ply, .off or .stl, found extension '" +
                     extension + "'");
  }
}

TriangleMesh welded_or_refused(const std::vector<std::array<double, 3>>& positions,
                               const std::vector<std::array<std::uint32_t, 3>>& triangles,
                               const std::string& name, LenientDrops* lenient) {
  TriangleMesh result = make_welded_mesh(positions, triangles, name, lenient);
  if (result.triangles.empty()) throw InputError(name + ": the mesh holds no faces");
  return result;
}

}  // namespace

TriangleMesh load_triangle_mesh(const std::filesystem::path& file, LenientDrops* lenient) {
  check_mesh_file(file);
  if (lowercase_extension(file) != ".obj") return load_triangle_mesh_with_openmesh(file, lenient);
  const ObjGeometry obj = read_obj(file, lenient);
  return welded_or_refused(obj.positions, obj.triangles, file.string(), lenient);
}

TriangleMesh load_triangle_mesh_with_openmesh(const std::filesystem::path& file,
                                              LenientDrops* lenient) {
  check_mesh_file(file);
  const DeclaredCounts declared = check_mesh_header(file);
  const std::string name = file.string();
  // OpenMesh's readers print to their own streams ("Unsupported keyword : obj_info" for
  // lines real exporters write); every fault the tools report is said in their own
  // messages (the header checks, the counts below, the refusal when read fails).
  static const bool silenced = [] {
    omerr().disable();
    omlog().disable();
    omout().disable();
    return true;
  }();
  (void)silenced;
  SoupImporter soup;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::IOManager().read(name, soup, options))
    throw InputError(
        name + ": OpenMesh could not read the mesh (corrupt, truncated or an unsupported variant)");
  // OpenMesh's OFF and PLY readers drop what they cannot read (a face index past the
  // vertices, a file cut short) without a word; the header says what should be there.
  const std::string extension = lowercase_extension(file);
  if (extension == ".off" || extension == ".ply") {
    if (declared.vertices && *declared.vertices != soup.points.size()) {
      const std::string why = "the header declares " + std::to_string(*declared.vertices) +
                              " vertices, but " + std::to_string(soup.points.size()) +
                              " could be read";
      if (!lenient || *declared.vertices < soup.points.size()) throw InputError(name + ": " + why);
      lenient->add(0, *declared.vertices - soup.points.size(), why);
    }
    if (declared.faces && *declared.faces != soup.polygons.size()) {
      const std::string why = "the header declares " + std::to_string(*declared.faces) +
                              " faces, but " + std::to_string(soup.polygons.size()) +
                              " could be read (cut short, or a face refers to a vertex that is "
                              "not there)";
      if (!lenient || *declared.faces < soup.polygons.size()) throw InputError(name + ": " + why);
      lenient->add(*declared.faces - soup.polygons.size(), 0, why);
    }
  }
  if (declared.corrupt_faces > 0) {
    if (!lenient) throw InputError(name + ": " + declared.first_corrupt);
    lenient->add(declared.corrupt_faces, 0, declared.first_corrupt);
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (const auto& corners : soup.polygons) {
    // Fan triangulation, as OpenMesh's own triangulate() does for polygonal faces.
    for (size_t k = 1; k + 1 < corners.size(); ++k)
      triangles.push_back({corners[0], corners[k], corners[k + 1]});
  }
  return welded_or_refused(soup.points, triangles, name, lenient);
}

}  // namespace wedge
