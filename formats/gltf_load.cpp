#include "formats/detail/gltf_load.h"

#include <cstring>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "formats/json_nesting.h"

namespace wedge {

namespace {

bool refuse_exists(const std::string&, void*) { return false; }
std::string keep_path(const std::string& path, void*) { return path; }
bool refuse_read(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  *err = "the file refers to the external file '" + path +
         "'; only self-contained files are read here";
  return false;
}
bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "read-only";
  return false;
}

// Images play no part in shadows; they are neither decoded nor required to exist.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

std::uint32_t read_u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

void append_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), bytes, bytes + 4);
}

// tinygltf 2.7 built without TINYGLTF_ENABLE_DRACO (as Debian ships it) refuses any
// primitive whose indices accessor has no buffer view, which KHR_draco_mesh_compression
// primitives have by design. Their indices come from the Draco data anyway, so they are
// dropped from the JSON before tinygltf sees it. Returns false when nothing changed.
bool drop_draco_indices(nlohmann::json& document) {
  bool changed = false;
  if (!document.is_object() || !document.contains("meshes") || !document["meshes"].is_array())
    return false;
  for (auto& mesh : document["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array())
      continue;
    for (auto& primitive : mesh["primitives"]) {
      if (primitive.is_object() && primitive.contains("extensions") &&
          primitive["extensions"].is_object() &&
          primitive["extensions"].contains("KHR_draco_mesh_compression") &&
          primitive.contains("indices")) {
        primitive.erase("indices");
        changed = true;
      }
    }
  }
  return changed;
}

std::vector<std::uint8_t> rewrite_glb(const std::vector<std::uint8_t>& glb,
                                      const std::string& name) {
  if (glb.size() < 20 || std::memcmp(glb.data(), "glTF", 4) != 0)
    return glb;  // tinygltf reports it
  const std::uint32_t json_length = read_u32(glb.data() + 12);
  if (json_length > glb.size() - 20 || std::memcmp(glb.data() + 16, "JSON", 4) != 0) return glb;
  nlohmann::json document =
      nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + json_length, nullptr, false);
  if (document.is_discarded()) throw InputError(name + ": the JSON chunk is not valid JSON");
  if (!drop_draco_indices(document)) return glb;
  std::string json = document.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  const size_t rest = 20 + json_length;
  std::vector<std::uint8_t> out;
  out.insert(out.end(), glb.begin(), glb.begin() + 8);
  append_u32(out, static_cast<std::uint32_t>(20 + json.size() + (glb.size() - rest)));
  append_u32(out, static_cast<std::uint32_t>(json.size()));
  out.insert(out.end(), glb.begin() + 16, glb.begin() + 20);
  out.insert(out.end(), json.begin(), json.end());
  out.insert(out.end(), glb.begin() + static_cast<std::ptrdiff_t>(rest), glb.end());
  return out;
}

constexpr const char* kReexportAdvice =
    " is not supported; re-export it as glTF 2.0 (Blender, or the Khronos gltf1-to-gltf2 "
    "converter)";

// glTF 1.0 keyed its objects by name ("meshes": {"box": ...}) where 2.0 has arrays, and
// may carry asset.version "1.x" or no asset at all; tinygltf would only say that an
// "asset" object is missing.
void refuse_gltf1(const nlohmann::json& document, const std::string& name) {
  if (!document.is_object()) return;
  const auto asset = document.find("asset");
  const bool says_1 = asset != document.end() && asset->is_object() && asset->contains("version") &&
                      (*asset)["version"].is_string() &&
                      (*asset)["version"].get<std::string>().rfind("1.", 0) == 0;
  bool keyed_by_name = false;
  for (const char* list : {"meshes", "nodes", "accessors", "buffers", "scenes"}) {
    const auto found = document.find(list);
    keyed_by_name = keyed_by_name || (found != document.end() && found->is_object());
  }
  if (says_1 || (asset == document.end() && keyed_by_name))
    throw InputError(name + ": glTF 1.0" + kReexportAdvice);
}

}  // namespace

bool regular_file_inside(const std::filesystem::path& path, const std::filesystem::path& folder) {
  std::error_code error;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, error);
  if (error) return false;
  const auto relative = resolved.lexically_relative(folder);
  return !relative.empty() && *relative.begin() != ".." &&
         std::filesystem::is_regular_file(resolved, error);
}

tinygltf::FsCallbacks no_external_files() {
  return {&refuse_exists, &keep_path, &refuse_read, &refuse_write, nullptr};
}

tinygltf::Model load_gltf(const std::vector<std::uint8_t>& bytes, bool binary,
                          const std::string& base_dir, const tinygltf::FsCallbacks& files,
                          const std::string& name) {
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(files);
  loader.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  bool ok = false;
  const char* raw = reinterpret_cast<const char*>(bytes.data());
  if (binary) {
    // The JSON chunk only (GLB header, then chunk length and type); a broken header is
    // left for the loader to refuse.
    if (bytes.size() >= 8 && read_u32(bytes.data() + 4) == 1)
      throw InputError(name + ": glTF 1.0 binary (KHR_binary_glTF)" + kReexportAdvice);
    if (bytes.size() >= 8 && read_u32(bytes.data() + 4) != 2)
      throw InputError(name + ": GLB container version " +
                       std::to_string(read_u32(bytes.data() + 4)) + "; expected 2");
    if (bytes.size() >= 20) {
      const size_t length = std::min<size_t>(read_u32(bytes.data() + 12), bytes.size() - 20);
      check_json_nesting(raw + 20, raw + 20 + length, name);
    }
    const std::vector<std::uint8_t> glb = rewrite_glb(bytes, name);
    if (glb.size() > 0xffffffffu) throw InputError(name + ": larger than a .glb can be");
    ok = loader.LoadBinaryFromMemory(&model, &error, &warning, glb.data(),
                                     static_cast<unsigned int>(glb.size()), base_dir);
  } else {
    check_json_nesting(raw, raw + bytes.size(), name);
    nlohmann::json document = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (document.is_discarded()) throw InputError(name + ": not valid JSON");
    refuse_gltf1(document, name);
    drop_draco_indices(document);
    const std::string text = document.dump();
    ok = loader.LoadASCIIFromString(&model, &error, &warning, text.c_str(),
                                    static_cast<unsigned int>(text.size()), base_dir);
  }
  if (!ok) throw InputError(name + ": not a readable glTF 2.0 file: " + error);
  return model;
}

}  // namespace wedge
