#include "meshprep/build_plan.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/file_io.h"

namespace wedge::meshprep {

namespace {

namespace fs = std::filesystem;

// A path in a Ninja build line: `$`, space and colon escaped (ninja_syntax, "Lexical syntax").
std::string ninja_path(const fs::path& path) {
  std::string out;
  for (char c : path.string()) {
    if (c == '$' || c == ' ' || c == ':') out += '$';
    out += c;
  }
  return out;
}

// Text for a Ninja variable: `$` doubled.
std::string ninja_text(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '$' ? "$$" : std::string(1, c);
  return out;
}

// A word for the POSIX shell that Ninja runs commands with, with `$` doubled for Ninja.
std::string shell_word(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "'\\''";
    else if (c == '$')
      out += "$$";
    else
      out += c;
  }
  return out + "'";
}

// `uri` with its percent-encoded octets decoded (RFC 3986, 2.1), as a glTF reader resolves
// a relative URI to a file (glTF 2.0, 2.8: "enc%20b.bin" is the file "enc b.bin").
std::string percent_decoded(const std::string& uri) {
  const auto hex = [](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += char(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// Relative URIs (not data: URIs) of `key`'s entries, decoded, and planar lights' textures
// (file names, docs/scenes.md section 9).
void collect_uris(const nlohmann::json& gltf, std::vector<std::string>& uris) {
  for (const char* key : {"buffers", "images"})
    if (gltf.contains(key) && gltf[key].is_array())
      for (const auto& entry : gltf[key])
        if (entry.is_object() && entry.contains("uri") && entry["uri"].is_string() &&
            entry["uri"].get<std::string>().rfind("data:", 0) != 0)
          uris.push_back(percent_decoded(entry["uri"].get<std::string>()));
  if (gltf.contains("nodes") && gltf["nodes"].is_array())
    for (const auto& node : gltf["nodes"]) {
      const auto extras = node.is_object() ? node.find("extras") : node.end();
      if (extras == node.end() || !extras->is_object()) continue;
      const auto light = extras->find("wedgeLight");
      if (light != extras->end() && light->is_object() && light->contains("texture") &&
          (*light)["texture"].is_string())
        uris.push_back((*light)["texture"].get<std::string>());
    }
}

// The JSON of a .gltf, or of a .glb's first chunk (glTF 2.0, 4.4: a 12-byte header, then
// the JSON chunk's length and type).
nlohmann::json gltf_json(const fs::path& input, bool binary) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(input);
  std::string text(bytes.begin(), bytes.end());
  if (binary) {
    std::uint32_t length = 0;
    if (text.size() < 20 || text.compare(0, 4, "glTF") != 0 || text.compare(16, 4, "JSON") != 0)
      throw InputError(input.string() + ": not a GLB file (no glTF header and JSON chunk)");
    std::memcpy(&length, text.data() + 12, 4);
    if (length > text.size() - 20)
      throw InputError(input.string() + ": the JSON chunk runs past the end of the file");
    text = text.substr(20, length);
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(input.string() + ": not a glTF JSON file (" + error.what() + ")");
  }
}

// `path` as written in the plan: relative to the plan's folder where one leads there.
fs::path from_folder(const fs::path& path, const fs::path& folder) {
  const fs::path absolute = fs::absolute(path).lexically_normal();
  const fs::path relative = absolute.lexically_relative(fs::absolute(folder).lexically_normal());
  return relative.empty() ? absolute : relative;
}

}  // namespace

std::vector<std::string> shell_words(const std::string& text, const std::string& what) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\\' && i + 1 < text.size()) {
      word += text[++i];
    } else if (c == '\'' || c == '"') {
      size_t j = i + 1;
      for (; j < text.size() && text[j] != c; ++j) {
        // Inside double quotes a backslash escapes only these four.
        if (c == '"' && text[j] == '\\' && j + 1 < text.size() &&
            std::string("\"\\$`").find(text[j + 1]) != std::string::npos)
          ++j;
        word += text[j];
      }
      if (j == text.size())
        throw UsageError(what + " '" + text + "': the " + (c == '"' ? "double" : "single") +
                         " quote is not closed");
      i = j;
    } else {
      word += c;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

std::vector<fs::path> input_dependencies(const fs::path& input) {
  std::vector<fs::path> files;
  const std::string extension = lowercase_extension(input);
  if (extension != ".gltf" && extension != ".glb") return files;
  const nlohmann::json gltf = gltf_json(input, extension == ".glb");
  // JSON is not yet glTF: a file the build would refuse is refused here, before a job.
  const auto asset = gltf.is_object() ? gltf.find("asset") : gltf.end();
  if (asset == gltf.end() || !asset->is_object() || !asset->contains("version") ||
      !(*asset)["version"].is_string() ||
      (*asset)["version"].get<std::string>().rfind("2.", 0) != 0)
    throw InputError(input.string() + ": not a glTF 2.x file (no asset.version \"2.x\")");
  std::vector<std::string> uris;
  collect_uris(gltf, uris);
  for (const std::string& uri : uris) files.push_back(fs::absolute(input).parent_path() / uri);
  return files;
}

std::string ninja_plan(const BuildPlan& plan) {
  std::set<std::string> stems;
  for (const fs::path& input : plan.inputs)
    if (!stems.insert(input.stem().string()).second)
      throw UsageError("two inputs would both write " + input.stem().string() + ".glb; rename one");
  // A Ninja file is line-based, and no escape carries a line break or another control
  // character (ninja_syntax, "Lexical syntax").
  const auto require_plain = [](const std::string& text, const std::string& what) {
    if (std::any_of(text.begin(), text.end(), [](char c) { return (unsigned char)c < 0x20; }))
      throw InputError(what + " '" + text +
                       "' holds a line break or another control character, which a Ninja "
                       "file cannot hold; rename it");
  };
  // Each input's files, read once: its JSON is parsed for them here and nowhere else.
  std::vector<std::vector<fs::path>> dependencies;
  for (const fs::path& input : plan.inputs) {
    require_plain(input.string(), "input");
    dependencies.push_back(input_dependencies(fs::absolute(input)));
    for (const fs::path& file : dependencies.back()) require_plain(file.string(), "dependency");
  }
  require_plain(plan.assets.string(), "--assets");
  require_plain(plan.cache.string(), "--cache");
  require_plain(plan.build_flags, "the build flags");
  require_plain(plan.meshprep, "--meshprep");
  const fs::path& folder = plan.folder;
  std::ostringstream out;
  out << "# Written by `meshprep plan`: one `meshprep build` job per scene"
      << (plan.cache.empty() ? "" : ", all over the\n# shared caster cache") << ".\n"
      << "# Every path is relative to this file's folder: run `ninja -C FOLDER` (and `-f NAME`\n"
         "# when it is not build.ninja). Each job is one command line; its warnings show.\n"
         "ninja_required_version = 1.3\n\n"
      << "meshprep = " << shell_word(plan.meshprep) << "\n"
      << "cache_flag = "
      << (plan.cache.empty() ? ""
                             : "--cache " + shell_word(from_folder(plan.cache, folder).string()))
      << "\n"
      << "flags = " << ninja_text(plan.build_flags) << "\n\n"
      << "rule build_scene\n"
         "  command = $meshprep build $input -o $output $cache_flag $flags\n"
         "  description = meshprep build $input\n\n";
  std::vector<std::string> assets;
  for (size_t i = 0; i < plan.inputs.size(); ++i) {
    const fs::path& input = plan.inputs[i];
    const fs::path source = from_folder(input, folder);
    const fs::path asset = from_folder(plan.assets / (input.stem().string() + ".glb"), folder);
    assets.push_back(ninja_path(asset));
    out << "build " << assets.back() << ": build_scene " << ninja_path(source);
    const std::vector<fs::path>& extra = dependencies[i];
    if (!extra.empty()) {
      out << " |";
      for (const fs::path& file : extra) out << " " << ninja_path(from_folder(file, folder));
    }
    out << "\n  input = " << shell_word(source.string())
        << "\n  output = " << shell_word(asset.string()) << "\n";
  }
  out << "\nbuild all: phony";
  for (const std::string& asset : assets) out << " " << asset;
  out << "\ndefault all\n";
  return out.str();
}

}  // namespace wedge::meshprep
