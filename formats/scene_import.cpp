#include "formats/scene_import.h"

#include <algorithm>
#include <fstream>
#include <set>

#include "core/errors.h"
#include "core/file_io.h"
#include "formats/detail/draco_codec.h"
#include "formats/detail/gltf_import.h"
#include "formats/detail/obj_reader.h"

namespace wedge {

namespace {

namespace fs = std::filesystem;

// A generous upper bound on the bytes one triangle takes in a mesh file (a text OBJ with
// positions, normals and texture coordinates written at full precision stays below it).
// A file larger than max_triangles times this cannot be a mesh within the limit, and is
// refused before a parser allocates for it.
constexpr std::uintmax_t kMaxBytesPerTriangle = 512;

void check_file_size(const fs::path& file, const ImportOptions& options) {
  const std::uintmax_t bytes = fs::file_size(file);
  if (bytes / kMaxBytesPerTriangle > options.max_triangles) {
    throw InputError(file.string() + ": " + std::to_string(bytes >> 20) +
                     " MiB is more than a mesh of --max-triangles " +
                     std::to_string(options.max_triangles) + " can take");
  }
}

void check_triangle_limit(size_t triangles, const std::string& name, const ImportOptions& options) {
  if (triangles > options.max_triangles) {
    throw InputError(name + ": " + std::to_string(triangles) +
                     " triangles exceed --max-triangles " + std::to_string(options.max_triangles) +
                     " (about " + std::to_string(estimated_memory_bytes(triangles) >> 20) +
                     " MiB needed)");
  }
}

// A lenient read's drops, as one warning naming the file and the first drop.
void warn_of_drops(const LenientDrops& drops, const std::string& where, ImportedScene& scene) {
  if (std::string warning = drops.warning(where); !warning.empty())
    scene.warnings.push_back(std::move(warning));
}

ImportedScene import_draco(const fs::path& file, const ImportOptions& options) {
  const std::string name = file.string();
  check_file_size(file, options);
  const std::vector<std::uint8_t> bytes = read_file_bytes(file);
  const DracoMesh decoded = decode_draco_mesh(bytes.data(), bytes.size(), -1, -1, name);
  check_triangle_limit(decoded.triangles.size(), name, options);
  std::vector<std::array<double, 3>> positions(decoded.positions.size());
  for (size_t i = 0; i < positions.size(); ++i)
    positions[i] = {decoded.positions[i][0], decoded.positions[i][1], decoded.positions[i][2]};
  ImportedScene scene;
  LenientDrops drops;
  scene.meshes.push_back(
      {file.stem().string(),
       make_welded_mesh(positions, decoded.triangles, name, options.lenient ? &drops : nullptr),
       true});
  warn_of_drops(drops, name, scene);
  return scene;
}

// An OBJ export: one caster per `o` or `g` part that holds faces, named after it (the
// faces before any part, or a file of one part, after the file's stem), so that one part
// that cannot be closed leaves the others as they are.
ImportedScene import_obj(const fs::path& file, const ImportOptions& options) {
  const std::string name = file.string();
  check_file_size(file, options);
  LenientDrops drops;
  const ObjGeometry obj = read_obj(file, options.lenient ? &drops : nullptr);
  check_triangle_limit(obj.triangles.size(), name, options);
  std::vector<std::vector<std::array<std::uint32_t, 3>>> parts(obj.part_names.size());
  for (size_t t = 0; t < obj.triangles.size(); ++t)
    parts[obj.part_of[t]].push_back(obj.triangles[t]);
  const size_t filled = static_cast<size_t>(
      std::count_if(parts.begin(), parts.end(), [](const auto& part) { return !part.empty(); }));
  ImportedScene scene;
  std::set<std::string> names;
  for (size_t p = 0; p < parts.size(); ++p) {
    if (parts[p].empty()) continue;
    std::string mesh =
        filled == 1 || obj.part_names[p].empty() ? file.stem().string() : obj.part_names[p];
    for (int copy = 1; !names.insert(mesh).second; ++copy)
      mesh = (filled == 1 || obj.part_names[p].empty() ? file.stem().string() : obj.part_names[p]) +
             "#" + std::to_string(copy);
    TriangleMesh welded = make_welded_mesh(obj.positions, parts[p], name + ": part '" + mesh + "'",
                                           options.lenient ? &drops : nullptr);
    if (!welded.triangles.empty()) scene.meshes.push_back({mesh, std::move(welded), true});
  }
  if (scene.meshes.empty()) throw InputError(name + ": the mesh holds no faces");
  warn_of_drops(drops, name, scene);
  return scene;
}

}  // namespace

size_t estimated_memory_bytes(size_t triangles) {
  // `make bench` measures about 1.3 KB of peak memory per input triangle on a closed
  // 1M-triangle mesh (polygon soup, CGAL's Surface_mesh, adjacency, shadow mesh and the
  // encoded asset); 2 KiB leaves headroom for meshes that need repair.
  return triangles * 2048;
}

ImportedScene import_scene(const fs::path& file, const ImportOptions& options) {
  const std::string name = file.string();
  std::error_code error;
  if (!fs::is_regular_file(file, error)) throw InputError(name + ": no such file");
  const std::string extension = lowercase_extension(file);
  if (extension == ".gltf" || extension == ".glb") {
    check_file_size(file, options);
    return import_gltf(file, options);
  }
  if (extension == ".drc") return import_draco(file, options);
  if (extension == ".obj") return import_obj(file, options);
  if (extension == ".ply" || extension == ".off" || extension == ".stl") {
    check_file_size(file, options);
    ImportedScene scene;
    LenientDrops drops;
    scene.meshes.push_back(
        {file.stem().string(), load_triangle_mesh(file, options.lenient ? &drops : nullptr), true});
    check_triangle_limit(scene.meshes.back().mesh.triangles.size(), name, options);
    warn_of_drops(drops, name, scene);
    return scene;
  }
  throw InputError(name + ": expected .obj, .ply, .off, .stl, .gltf, .glb or .drc, found '" +
                   extension + "'");
}

}  // namespace wedge
