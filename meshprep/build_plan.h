// `meshprep plan INPUTS... -o build.ninja`: a Ninja file with one `meshprep build` job per
// scene over a shared caster cache (caster_cache.h), so that a studio's own build system
// runs and distributes the jobs: Ninja locally, or any farm that takes Ninja files or plain
// commands (each job is one command line).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wedge::meshprep {

/// What a plan is made of.
struct BuildPlan {
  std::vector<std::filesystem::path> inputs;  ///< scenes; their stems name the assets
  std::filesystem::path assets;               ///< the folder the assets go to
  std::filesystem::path cache;                ///< the shared --cache folder; empty for none
  /// The meshprep each job runs: a name looked up on PATH when the job runs ("meshprep"),
  /// or a path, written as given.
  std::string meshprep = "meshprep";
  std::string build_flags;  ///< more `meshprep build` flags for every job, as shell words
  /// The folder the Ninja file is written to: every path in it is relative to this
  /// folder, where ninja runs it (`ninja -C FOLDER`), so the folder can move.
  std::filesystem::path folder;
};

/// The files besides `input` that its build reads: a .gltf's or a .glb's external buffers
/// and images and its planar lights' textures, resolved beside it (a job reruns when one
/// changes). Throws InputError naming the file when a .gltf or a .glb's JSON chunk is not
/// glTF 2.x JSON.
std::vector<std::filesystem::path> input_dependencies(const std::filesystem::path& input);

/// The Ninja file of `plan`: every path relative to plan.folder, escaped for Ninja and
/// quoted for the shell; target `all` (the default) builds every asset. Throws UsageError
/// when two inputs share a stem (they would write one asset).
std::string ninja_plan(const BuildPlan& plan);

/// `text` split into words as a POSIX shell splits an unexpanded command line: blanks
/// separate, single quotes keep everything, double quotes keep all but `\`-escapes of
/// `"`, `\`, `$` and `` ` ``, and a backslash outside quotes keeps the next character.
/// Throws UsageError naming `what` on an unclosed quote.
std::vector<std::string> shell_words(const std::string& text, const std::string& what);

}  // namespace wedge::meshprep
