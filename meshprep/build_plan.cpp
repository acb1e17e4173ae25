#include "meshprep/build_plan.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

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

// Relative URIs (not data: URIs) of `key`'s entries, and of planar lights' textures.
void collect_uris(const nlohmann::json& gltf, std::vector<std::string>& uris) {
  for (const char* key : {"buffers", "images"})
    if (gltf.contains(key) && gltf[key].is_array())
      for (const auto& entry : gltf[key])
        if (entry.is_object() && entry.contains("uri") && entry["uri"].is_string())
          uris.push_back(entry["uri"].get<std::string>());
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

}  // namespace

std::vector<fs::path> input_dependencies(const fs::path& input) {
  std::vector<fs::path> files;
  if (lowercase_extension(input) != ".gltf") return files;
  nlohmann::json gltf;
  try {
    std::ifstream in(input);
    gltf = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(input.string() + ": not a glTF JSON file (" + error.what() + ")");
  }
  std::vector<std::string> uris;
  collect_uris(gltf, uris);
  for (const std::string& uri : uris)
    if (uri.rfind("data:", 0) != 0) files.push_back(fs::absolute(input).parent_path() / uri);
  return files;
}

std::string ninja_plan(const BuildPlan& plan) {
  std::set<std::string> stems;
  for (const fs::path& input : plan.inputs)
    if (!stems.insert(input.stem().string()).second)
      throw UsageError("two inputs would both write " + input.stem().string() + ".glb; rename one");
  std::ostringstream out;
  out << "# Written by `meshprep plan`: one `meshprep build` job per scene, all over the\n"
         "# shared caster cache. Run it with `ninja -f FILE`; each job is one command line.\n"
         "ninja_required_version = 1.3\n\n"
      << "meshprep = " << shell_word(fs::absolute(plan.meshprep).string()) << "\n"
      << "cache = " << shell_word(fs::absolute(plan.cache).string()) << "\n"
      << "flags = " << ninja_text(plan.build_flags) << "\n\n"
      << "rule build_scene\n"
         "  command = $meshprep build $input -o $output --cache $cache $flags -q\n"
         "  description = meshprep build $input\n\n";
  std::vector<std::string> assets;
  for (const fs::path& input : plan.inputs) {
    const fs::path source = fs::absolute(input);
    const fs::path asset = fs::absolute(plan.assets) / (input.stem().string() + ".glb");
    assets.push_back(ninja_path(asset));
    out << "build " << assets.back() << ": build_scene " << ninja_path(source);
    const std::vector<fs::path> extra = input_dependencies(source);
    if (!extra.empty()) {
      out << " |";
      for (const fs::path& file : extra) out << " " << ninja_path(file.lexically_normal());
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
