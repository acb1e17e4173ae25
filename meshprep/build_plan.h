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
  std::filesystem::path cache;                ///< the shared --cache folder
  std::filesystem::path meshprep;             ///< the meshprep each job runs
  std::string build_flags;  ///< more `meshprep build` flags for every job, as shell words
};

/// The files besides `input` that its build reads: a .gltf's external buffers and images
/// and its planar lights' textures, resolved beside it (a job reruns when one changes).
/// Throws InputError naming the file when a .gltf is not JSON.
std::vector<std::filesystem::path> input_dependencies(const std::filesystem::path& input);

/// The Ninja file of `plan`: every path absolute, escaped for Ninja and quoted for the
/// shell; target `all` (the default) builds every asset. Throws UsageError when two inputs
/// share a stem (they would write one asset).
std::string ninja_plan(const BuildPlan& plan);

}  // namespace wedge::meshprep
