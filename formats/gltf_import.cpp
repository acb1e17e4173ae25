#include "formats/detail/gltf_import.h"

#include <Imath/ImathMatrix.h>
#include <Imath/ImathQuat.h>
#include <tiny_gltf.h>

#include <fstream>
#include <map>
#include <set>

#include "core/errors.h"
#include "core/file_io.h"
#include "formats/detail/draco_codec.h"
#include "formats/detail/gltf_accessors.h"
#include "formats/detail/gltf_extras.h"
#include "formats/detail/gltf_load.h"
#include "formats/detail/gltf_wedge_light.h"

namespace wedge {

namespace {

namespace fs = std::filesystem;

// Extensions whose meaning this importer honours; any other required one is refused.
const std::set<std::string> kSupportedRequired = {"KHR_draco_mesh_compression",
                                                  "KHR_lights_punctual", "KHR_mesh_quantization"};
constexpr size_t kMaxNodeDepth = 256;
constexpr std::uintmax_t kMaxExternalBytes = std::uintmax_t{4} << 30;

std::string format_metres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%g m", metres);
  return text;
}

// tinygltf file callbacks that only read regular files inside the input's own folder,
// so a hostile URI cannot pull in /etc/passwd or a device.
struct FolderSandbox {
  fs::path folder;
};

bool sandbox_exists(const std::string& path, void* user) {
  return regular_file_inside(path, static_cast<FolderSandbox*>(user)->folder);
}

std::string sandbox_expand(const std::string& path, void*) { return path; }

bool sandbox_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                  void* user) {
  if (!sandbox_exists(path, user)) {
    *err = "external file '" + path + "' is missing or outside the glTF's folder";
    return false;
  }
  std::error_code error;
  if (fs::file_size(path, error) > kMaxExternalBytes || error) {
    *err = "external file '" + path + "' is too large";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

bool sandbox_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "the importer writes no files";
  return false;
}

tinygltf::Model load_model(const fs::path& file, const std::string& name) {
  FolderSandbox sandbox{fs::weakly_canonical(fs::absolute(file).parent_path())};
  const std::vector<std::uint8_t> bytes = read_file_bytes(file);
  const std::string extension = lowercase_extension(file);
  const tinygltf::Model model =
      load_gltf(bytes, extension == ".glb", sandbox.folder.string(),
                {&sandbox_exists, &sandbox_expand, &sandbox_read, &sandbox_write, &sandbox}, name);
  if (model.asset.version.rfind("2.", 0) != 0)
    throw InputError(name + ": asset.version is '" + model.asset.version + "'; expected 2.x");
  for (const auto& required : model.extensionsRequired) {
    if (!kSupportedRequired.count(required))
      throw InputError(name + ": requires the unsupported extension " + required);
  }
  return model;
}

Imath::M44d local_transform(const tinygltf::Node& node, const std::string& where) {
  // glTF 2.0 5.25: a matrix has 16 numbers, translation 3, rotation 4, scale 3.
  if (!node.matrix.empty() && node.matrix.size() != 16)
    throw InputError(where + ": matrix has " + std::to_string(node.matrix.size()) +
                     " numbers; expected 16");
  if ((!node.translation.empty() && node.translation.size() != 3) ||
      (!node.rotation.empty() && node.rotation.size() != 4) ||
      (!node.scale.empty() && node.scale.size() != 3))
    throw InputError(where + ": translation, rotation or scale has the wrong number of values");
  // glTF stores column-major matrices for column vectors; read row by row they are
  // Imath's row-vector matrices, so v' = v * M holds without a transpose.
  if (node.matrix.size() == 16) {
    Imath::M44d m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[static_cast<size_t>(i)];
    return m;
  }
  Imath::M44d scale, rotation, translation;
  if (node.scale.size() == 3)
    scale.setScale(Imath::V3d(node.scale[0], node.scale[1], node.scale[2]));
  if (node.rotation.size() == 4) {
    const Imath::Quatd q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (q.length() == 0) throw InputError(where + ": rotation quaternion of length 0");
    rotation = q.normalized().toMatrix44();
  }
  if (node.translation.size() == 3) {
    translation.setTranslation(
        Imath::V3d(node.translation[0], node.translation[1], node.translation[2]));
  }
  return scale * rotation * translation;  // T * R * S applied to column vectors
}

struct Geometry {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct PrimitiveGeometry {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::uint32_t> indices;
};

PrimitiveGeometry read_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                 const std::string& where) {
  PrimitiveGeometry geometry;
  const auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
  if (draco != primitive.extensions.end()) {
    const tinygltf::Value& ext = draco->second;
    if (!ext.Has("bufferView") || !ext.Get("bufferView").IsInt() || !ext.Has("attributes") ||
        !ext.Get("attributes").Has("POSITION") || !ext.Get("attributes").Get("POSITION").IsInt()) {
      throw InputError(where +
                       ": KHR_draco_mesh_compression needs bufferView and attributes.POSITION");
    }
    const auto bytes = read_buffer_view(model, ext.Get("bufferView").Get<int>(), where);
    DracoMesh mesh = decode_draco_mesh(bytes.data(), bytes.size(),
                                       ext.Get("attributes").Get("POSITION").Get<int>(), -1, where);
    geometry.positions = std::move(mesh.positions);
    for (const auto& t : mesh.triangles)
      geometry.indices.insert(geometry.indices.end(), t.begin(), t.end());
    return geometry;
  }
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end())
    throw InputError(where + ": the primitive has no POSITION");
  geometry.positions = read_vec3_accessor(model, position->second, where);
  if (primitive.indices >= 0) {
    geometry.indices = read_index_accessor(model, primitive.indices, where);
  } else {
    geometry.indices.resize(geometry.positions.size());
    for (size_t i = 0; i < geometry.indices.size(); ++i)
      geometry.indices[i] = static_cast<std::uint32_t>(i);
  }
  return geometry;
}

// Triangle corner lists for TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (glTF 2.0 3.7.2.1).
std::vector<std::array<std::uint32_t, 3>> assemble_triangles(const std::vector<std::uint32_t>& idx,
                                                             int mode) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  if (mode == TINYGLTF_MODE_TRIANGLES || mode == -1) {
    for (size_t i = 0; i + 2 < idx.size(); i += 3)
      triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < idx.size(); ++i) {
      if (i % 2 == 0)
        triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
      else
        triangles.push_back({idx[i + 1], idx[i], idx[i + 2]});
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (size_t i = 1; i + 1 < idx.size(); ++i) triangles.push_back({idx[0], idx[i], idx[i + 1]});
  }
  return triangles;
}

bool is_triangle_mode(int mode) {
  return mode == -1 || mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

class SceneFlattener {
 public:
  SceneFlattener(const tinygltf::Model& model, const std::string& file, fs::path folder,
                 const ImportOptions& options)
      : model_(model), file_(file), folder_(std::move(folder)), options_(options) {}

  ImportedScene flatten() {
    check_triangle_budget();
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
      const size_t scene = model_.defaultScene >= 0 ? static_cast<size_t>(model_.defaultScene) : 0;
      if (scene >= model_.scenes.size())
        throw InputError(file_ + ": the default scene does not exist");
      roots = model_.scenes[scene].nodes;
    } else {
      // No scenes: glTF 2.0 (3.5.1) has such a file treated as a library of entities. Asked
      // to build one, meshprep builds all of it, every root node, and says so
      // (docs/meshprep.md).
      scene_.warnings.push_back(file_ +
                                ": no scenes (glTF 2.0 3.5.1: a library of entities); every "
                                "root node is built");
      std::set<int> children;
      for (const auto& node : model_.nodes)
        children.insert(node.children.begin(), node.children.end());
      for (int n = 0; n < static_cast<int>(model_.nodes.size()); ++n)
        if (!children.count(n)) roots.push_back(n);
    }
    for (int root : roots) visit(root, Imath::M44d(), 0, true);
    return std::move(scene_);
  }

 private:
  // Refuses a file whose primitives would exceed the triangle limit, before any
  // vertex data is decoded (counts come from the accessors).
  void check_triangle_budget() const {
    size_t corners = 0;
    for (const auto& mesh : model_.meshes) {
      for (const auto& primitive : mesh.primitives) {
        if (!is_triangle_mode(primitive.mode)) continue;
        const int counted = primitive.indices >= 0 ? primitive.indices
                            : primitive.attributes.count("POSITION")
                                ? primitive.attributes.at("POSITION")
                                : -1;
        if (counted >= 0) corners += accessor_count(model_, counted, file_);
      }
    }
    if (corners / 3 > options_.max_triangles) {
      throw InputError(file_ + ": " + std::to_string(corners / 3) +
                       " triangles exceed --max-triangles " +
                       std::to_string(options_.max_triangles) + " (about " +
                       std::to_string(estimated_memory_bytes(corners / 3) >> 20) + " MiB needed)");
    }
  }

  // `ancestors_cast` is false under a node whose castShadows is false: the flag is
  // inherited down the node tree (gltfpack -kn keeps extras on a parent and merges the
  // meshes below it), and false at any level wins.
  void visit(int index, const Imath::M44d& parent, size_t depth, bool ancestors_cast) {
    if (index < 0 || static_cast<size_t>(index) >= model_.nodes.size())
      throw InputError(file_ + ": node " + std::to_string(index) + " does not exist");
    if (depth > kMaxNodeDepth || !on_path_.insert(index).second)
      throw InputError(file_ + ": node " + std::to_string(index) + " is part of a cycle");
    const tinygltf::Node& node = model_.nodes[static_cast<size_t>(index)];
    const std::string where = file_ + ": node " + std::to_string(index) +
                              (node.name.empty() ? "" : " '" + node.name + "'");
    const Imath::M44d world = local_transform(node, where) * parent;
    const bool casts =
        cast_shadows_extra(node.extras, where, scene_.warnings).value_or(true) && ancestors_cast;
    if (node.mesh >= 0) add_mesh(node, world, where, casts);
    const auto light = node.extensions.find("KHR_lights_punctual");
    if (light != node.extensions.end()) add_light(node, light->second, world, where);
    if (const auto extra = wedge_light_extra(node.extras, where)) {
      if (light != node.extensions.end())
        throw InputError(where +
                         ": both KHR_lights_punctual and extras.wedgeLight; a node is one light");
      scene_.lights.push_back(place_wedge_light(
          *extra, world, folder_, where,
          unique_name(!node.name.empty() ? node.name : "light" + std::to_string(index))));
      require_light_within_bounds(scene_.lights.back(), where);
    }
    for (int child : node.children) visit(child, world, depth + 1, casts);
    on_path_.erase(index);
  }

  void add_mesh(const tinygltf::Node& node, const Imath::M44d& world, const std::string& where,
                bool node_and_ancestors_cast) {
    if (static_cast<size_t>(node.mesh) >= model_.meshes.size())
      throw InputError(where + ": mesh " + std::to_string(node.mesh) + " does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<size_t>(node.mesh)];
    // A negative determinant mirrors the node, which flips its winding (glTF 2.0 3.7.4).
    const bool mirrored = world.determinant() < 0;
    // Casting primitives form the node's caster; the others form a receiver, drawn but
    // casting no shadow. castShadows false on the node, its mesh or the primitive makes a
    // primitive a receiver, as does false on any ancestor node: false at any level wins,
    // because an explicit "does not cast" is the only thing a user ever has to say (true
    // is the default).
    const std::string mesh_what =
        "mesh " + std::to_string(node.mesh) + (mesh.name.empty() ? "" : " '" + mesh.name + "'");
    const bool node_casts =
        node_and_ancestors_cast &&
        cast_shadows_extra(mesh.extras, file_ + ": " + mesh_what, scene_.warnings).value_or(true);
    Geometry parts[2];  // [0] receiver, [1] caster
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string at = where + ", primitive " + std::to_string(p);
      // glTF 2.0 5.24.1: modes 0 to 6; points and lines are skipped, others are invalid.
      if (primitive.mode < -1 || primitive.mode > TINYGLTF_MODE_TRIANGLE_FAN)
        throw InputError(at + ": mode " + std::to_string(primitive.mode) +
                         " is not a glTF 2.0 primitive mode (0 to 6)");
      if (!is_triangle_mode(primitive.mode)) {
        scene_.warnings.push_back(at + ": not triangles (mode " + std::to_string(primitive.mode) +
                                  "), skipped");
        continue;
      }
      const bool casts =
          node_casts && cast_shadows_extra(primitive.extras, at, scene_.warnings).value_or(true);
      Geometry& part = parts[casts ? 1 : 0];
      const PrimitiveGeometry geometry = read_primitive(model_, primitive, at);
      if ((primitive.mode == TINYGLTF_MODE_TRIANGLES || primitive.mode == -1) &&
          geometry.indices.size() % 3 != 0)
        throw InputError(at + ": " + std::to_string(geometry.indices.size()) +
                         " triangle corners, not a multiple of 3");
      const auto base = static_cast<std::uint32_t>(part.positions.size());
      for (const auto& p3 : geometry.positions) {
        Imath::V3d v(p3[0], p3[1], p3[2]);
        world.multVecMatrix(v, v);
        part.positions.push_back({v.x, v.y, v.z});
      }
      for (auto t : assemble_triangles(geometry.indices, primitive.mode)) {
        if (mirrored) std::swap(t[1], t[2]);
        part.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      }
    }
    const std::string base_name = !node.name.empty()   ? node.name
                                  : !mesh.name.empty() ? mesh.name
                                                       : "mesh" + std::to_string(node.mesh);
    for (int casts = 1; casts >= 0; --casts) {
      if (parts[casts].triangles.empty()) continue;
      ImportedMesh imported;
      imported.name = unique_name(base_name);
      imported.casts_shadows = casts == 1;
      LenientDrops drops;
      imported.mesh = make_welded_mesh(parts[casts].positions, parts[casts].triangles, where,
                                       options_.lenient ? &drops : nullptr);
      if (std::string warning = drops.warning(where); !warning.empty())
        scene_.warnings.push_back(std::move(warning));
      scene_.meshes.push_back(std::move(imported));
    }
  }

  void add_light(const tinygltf::Node& node, const tinygltf::Value& ext, const Imath::M44d& world,
                 const std::string& where) {
    if (!ext.Has("light") || !ext.Get("light").IsInt())
      throw InputError(where + ": KHR_lights_punctual without a light index");
    const int index = ext.Get("light").Get<int>();
    if (index < 0 || static_cast<size_t>(index) >= model_.lights.size())
      throw InputError(where + ": light " + std::to_string(index) + " does not exist");
    const tinygltf::Light& light = model_.lights[static_cast<size_t>(index)];
    if (light.type != "point") {
      scene_.warnings.push_back(where + ": " + light.type +
                                " light skipped (only point lights are spheres)");
      return;
    }
    ImportedLight imported;
    imported.name = unique_name(!node.name.empty()    ? node.name
                                : !light.name.empty() ? light.name
                                                      : "light" + std::to_string(index));
    Imath::V3d origin(0, 0, 0);
    world.multVecMatrix(origin, origin);
    imported.position = {origin.x, origin.y, origin.z};
    // The node's extras.radius wins over the light's: the node is the one instance, the
    // light data may be shared by several nodes (Blender writes an object's custom
    // properties to the node and the light data's to the light).
    const std::string light_what = where + ", light " + std::to_string(index);
    if (const auto radius = radius_extra(node.extras, where)) {
      imported.radius = *radius;
      imported.radius_source = "node extras.radius";
    } else if (const auto light_radius = radius_extra(light.extras, light_what)) {
      imported.radius = *light_radius;
      imported.radius_source = "light extras.radius";
    } else {
      imported.radius = options_.default_light_radius;
      imported.radius_source = "--light-radius";
      scene_.warnings.push_back("light '" + imported.name + "' (" + where +
                                ") has no extras.radius on its node or its light; using "
                                "--light-radius " +
                                format_metres(options_.default_light_radius));
    }
    if (light.range < 0) throw InputError(where + ": light range must not be negative");
    imported.range = light.range;
    require_light_within_bounds(imported, where);
    scene_.lights.push_back(std::move(imported));
  }

  std::string unique_name(const std::string& base) {
    const int uses = name_uses_[base]++;
    return uses == 0 ? base : base + "#" + std::to_string(uses);
  }

  const tinygltf::Model& model_;
  std::string file_;
  fs::path folder_;  // the glTF's canonical folder, the sandbox of its external files
  const ImportOptions& options_;
  ImportedScene scene_;
  std::set<int> on_path_;
  std::map<std::string, int> name_uses_;
};

}  // namespace

ImportedScene import_gltf(const fs::path& file, const ImportOptions& options) {
  const std::string name = file.string();
  const tinygltf::Model model = load_model(file, name);
  return SceneFlattener(model, name, fs::weakly_canonical(fs::absolute(file).parent_path()),
                        options)
      .flatten();
}

}  // namespace wedge
