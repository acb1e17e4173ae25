#include "lutgen/scene.h"

#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "formats/json_nesting.h"
#include "formats/mesh_import.h"

namespace wedge {

namespace {

using nlohmann::json;

// Reports a malformed value at `pointer` (a JSON pointer such as /loops/2/1).
[[noreturn]] void fail(const std::string& source, const std::string& pointer,
                       const std::string& expected, const json& found) {
  std::string shown = found.dump();
  if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
  throw InputError(source + ": " + (pointer.empty() ? "/" : pointer) + ": expected " + expected +
                   ", found " + shown);
}

const json& member(const json& object, const char* key, const std::string& source,
                   const std::string& pointer) {
  if (!object.is_object()) fail(source, pointer, "an object", object);
  const auto it = object.find(key);
  if (it == object.end())
    fail(source, pointer + "/" + key, std::string("member \"") + key + "\"", json());
  return *it;
}

double number(const json& value, const std::string& source, const std::string& pointer) {
  if (!value.is_number() || !std::isfinite(value.get<double>()))
    fail(source, pointer, "a finite number", value);
  return value.get<double>();
}

std::vector<double> numbers(const json& value, size_t count, const std::string& source,
                            const std::string& pointer) {
  if (!value.is_array() || value.size() != count) {
    fail(source, pointer, "an array of " + std::to_string(count) + " numbers", value);
  }
  std::vector<double> result;
  for (size_t i = 0; i < count; ++i)
    result.push_back(number(value[i], source, pointer + "/" + std::to_string(i)));
  return result;
}

glm::dvec3 point(const json& value, const std::string& source, const std::string& pointer) {
  const std::vector<double> v = numbers(value, 3, source, pointer);
  return {v[0], v[1], v[2]};
}

std::vector<glm::dvec3> grid(const json& spec, const std::string& source) {
  const std::string at = "/receivers/grid";
  const double z = number(member(spec, "z", source, at), source, at + "/z");
  const std::vector<double> lo = numbers(member(spec, "min", source, at), 2, source, at + "/min");
  const std::vector<double> hi = numbers(member(spec, "max", source, at), 2, source, at + "/max");
  const json& n_value = member(spec, "n", source, at);
  if (!n_value.is_number_integer() || n_value.get<long long>() < 1 ||
      n_value.get<long long>() > 4096) {
    fail(source, at + "/n", "an integer from 1 to 4096", n_value);
  }
  const int n = n_value.get<int>();
  // Each bound is finite, but their difference can overflow (-1e308 to 1e308).
  if (!std::isfinite(hi[0] - lo[0]) || !std::isfinite(hi[1] - lo[1]))
    fail(source, at + "/max", "a grid extent within double range", spec["max"]);
  std::vector<glm::dvec3> points;
  points.reserve(static_cast<size_t>(n) * n);
  // The share i / (n - 1) first, so the product stays within the extent: (hi - lo) * i
  // overflows when the extent is near the double range (scene_reader_fuzz).
  const auto along = [&](int i, int axis) {
    return n == 1 ? lo[axis] : lo[axis] + (hi[axis] - lo[axis]) * (double(i) / (n - 1));
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) points.emplace_back(along(i, 0), along(j, 1), z);
  }
  return points;
}

}  // namespace

void add_mesh(Scene& scene, const std::vector<glm::dvec3>& vertices,
              const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const auto offset = static_cast<std::uint32_t>(scene.mesh_vertices.size());
  scene.mesh_vertices.insert(scene.mesh_vertices.end(), vertices.begin(), vertices.end());
  for (const auto& t : triangles) {
    scene.mesh_triangles.push_back({vertices[t[0]], vertices[t[1]], vertices[t[2]]});
    scene.mesh_corners.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
}

namespace {

void add_meshes(const json& meshes, const std::string& source,
                const std::filesystem::path& base_folder, Scene& scene) {
  if (!meshes.is_array()) fail(source, "/meshes", "an array of {\"file\": ...}", meshes);
  for (size_t m = 0; m < meshes.size(); ++m) {
    const std::string at = "/meshes/" + std::to_string(m);
    const json& file = member(meshes[m], "file", source, at);
    if (!file.is_string()) fail(source, at + "/file", "a file name", file);
    const double scale =
        meshes[m].contains("scale") ? number(meshes[m]["scale"], source, at + "/scale") : 1.0;
    const glm::dvec3 translate = meshes[m].contains("translate")
                                     ? point(meshes[m]["translate"], source, at + "/translate")
                                     : glm::dvec3(0.0);
    const TriangleMesh mesh = load_triangle_mesh(base_folder / file.get<std::string>());
    if (const size_t open = mesh.boundary_edges()) {
      throw InputError(source + ": " + at + ": mesh " + file.get<std::string>() +
                       " is not closed (" + std::to_string(open) +
                       " boundary edges); give open occluders as loops");
    }
    std::vector<glm::dvec3> placed;
    placed.reserve(mesh.positions.size());
    for (const auto& p : mesh.positions) {
      placed.push_back(glm::dvec3(p[0], p[1], p[2]) * scale + translate);
      // Finite factors can still overflow (scale 1e300 on a vertex at 1e10).
      if (!std::isfinite(placed.back().x) || !std::isfinite(placed.back().y) ||
          !std::isfinite(placed.back().z))
        fail(source, at + "/scale",
             "a scale that keeps vertex " + std::to_string(placed.size() - 1) +
                 " within double range",
             meshes[m]["scale"]);
    }
    add_mesh(scene, placed, mesh.triangles);
  }
}

// A planar light (docs/scenes.md section 9): centre, unit orthogonal axes u and v, half
// sizes, and an optional texture relative to the scene file.
PlanarLight planar_light(const json& light, const std::string& source,
                         const std::filesystem::path& base_folder) {
  PlanarLight planar;
  planar.center = point(member(light, "center", source, "/light"), source, "/light/center");
  planar.u = point(member(light, "u", source, "/light"), source, "/light/u");
  planar.v = point(member(light, "v", source, "/light"), source, "/light/v");
  const std::vector<double> half =
      numbers(member(light, "halfSize", source, "/light"), 2, source, "/light/halfSize");
  planar.half_size = {half[0], half[1]};
  // Unit and orthogonal to within what a float export keeps (1e-6).
  for (const auto& [axis, name] : {std::pair{planar.u, "u"}, std::pair{planar.v, "v"}}) {
    if (std::abs(glm::length(axis) - 1) > 1e-6)
      fail(source, std::string("/light/") + name, "a unit vector", light[name]);
  }
  if (std::abs(glm::dot(planar.u, planar.v)) > 1e-6)
    fail(source, "/light/v", "a vector orthogonal to u", light["v"]);
  if (!(half[0] > 0) || !(half[1] > 0))
    fail(source, "/light/halfSize", "two positive half sizes (metres)", light["halfSize"]);
  if (light.contains("texture")) {
    if (!light["texture"].is_string())
      fail(source, "/light/texture", "a texture file name", light["texture"]);
    const std::filesystem::path file = base_folder / light["texture"].get<std::string>();
    planar.texture_file = file.string();
    planar.texture = std::make_shared<const LightTexture>(load_light_texture(file));
  }
  return planar;
}

}  // namespace

Scene parse_scene(const std::string& json_text, const std::string& source,
                  const std::filesystem::path& base_folder) {
  check_json_nesting(json_text.data(), json_text.data() + json_text.size(), source);
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& error) {
    throw InputError(source + ": byte " + std::to_string(error.byte) +
                     ": not valid JSON: " + error.what());
  } catch (const json::exception& error) {  // e.g. a number out of range, 1e999
    throw InputError(source + ": not valid JSON: " + error.what());
  }
  Scene scene;
  const json& light = member(document, "light", source, "");
  const json shape = light.is_object() && light.contains("shape") ? light["shape"] : json("sphere");
  if (shape == "rect") {
    scene.planar_light = planar_light(light, source, base_folder);
  } else if (shape == "sphere") {
    scene.light.center = point(member(light, "center", source, "/light"), source, "/light/center");
    scene.light.radius = number(member(light, "radius", source, "/light"), source, "/light/radius");
    if (!(scene.light.radius > 0))
      fail(source, "/light/radius", "a positive radius (metres)", light["radius"]);
  } else {
    fail(source, "/light/shape", "\"sphere\" or \"rect\"", shape);
  }

  if (document.contains("meshes")) add_meshes(document["meshes"], source, base_folder, scene);
  const json& loops = member(document, "loops", source, "");
  if (!loops.is_array() || (loops.empty() && scene.mesh_triangles.empty())) {
    fail(source, "/loops", "a non-empty array of loops (or \"meshes\")", loops);
  }
  for (size_t l = 0; l < loops.size(); ++l) {
    const std::string at = "/loops/" + std::to_string(l);
    if (!loops[l].is_array() || loops[l].size() < 3)
      fail(source, at, "a loop of at least 3 [x, y, z] points", loops[l]);
    Loop3 loop;
    for (size_t v = 0; v < loops[l].size(); ++v)
      loop.push_back(point(loops[l][v], source, at + "/" + std::to_string(v)));
    scene.loops.push_back(std::move(loop));
  }

  const json& receivers = member(document, "receivers", source, "");
  if (receivers.is_object() && receivers.contains("grid")) {
    scene.receivers = grid(receivers["grid"], source);
  } else if (receivers.is_object() && receivers.contains("points")) {
    const json& points = receivers["points"];
    if (!points.is_array() || points.empty())
      fail(source, "/receivers/points", "a non-empty array of points", points);
    for (size_t i = 0; i < points.size(); ++i) {
      scene.receivers.push_back(point(points[i], source, "/receivers/points/" + std::to_string(i)));
    }
  } else {
    fail(source, "/receivers", "{\"grid\": {...}} or {\"points\": [...]}", receivers);
  }
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string(),
                     file.parent_path().empty() ? "." : file.parent_path());
}

}  // namespace wedge
