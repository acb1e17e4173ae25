// Running a wedgebake CLI from the end-to-end tests: a private working folder per test
// program, the exit code, and the combined output.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_folder.h"

namespace wedge::testing {

/// The contents of `file` (empty when it does not exist).
inline std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `file` parsed as JSON.
inline nlohmann::json read_json(const std::filesystem::path& file) {
  return nlohmann::json::parse(read_bytes(file));
}

/// Runs one executable in a working folder of its own.
class CliRunner {
 public:
  /// `binary` is the executable; `tag` names the working folder under the temp folder
  /// (a scratch_folder, removed after a passing run).
  CliRunner(std::filesystem::path binary, const std::string& tag)
      : binary_(std::move(binary)), folder_(scratch_folder(tag)) {}

  /// The working folder, where relative output paths land.
  const std::filesystem::path& folder() const { return folder_; }

  /// Runs the binary with `arguments` (shell syntax) after `prefix` (e.g. "taskset -c 0 ");
  /// returns the exit code, with stdout and stderr together in `output`.
  ///
  /// A property every test holds without asking: after a `meshprep build` that succeeds,
  /// `meshprep check` must accept every asset it wrote (a glTF with no `scenes` used to
  /// build and then be refused by check and wedgeview). So every asset any test
  /// builds through the CLI is round-tripped through the reader and the analyzer.
  int run(const std::string& arguments, std::string* output = nullptr,
          const std::string& prefix = "") const {
    const auto started = std::filesystem::file_time_type::clock::now();
    const int code = run_once(arguments, output, prefix);
    if (code == 0 && binary_.filename() == "meshprep" && arguments.rfind("build ", 0) == 0) {
      for (const std::filesystem::path& asset : assets_written_since(arguments, started)) {
        std::string check_output;
        if (run_once("check '" + asset.string() + "'", &check_output, "") != 0)
          ADD_FAILURE() << "meshprep check refuses what `meshprep " << arguments << "` wrote:\n"
                        << check_output;
      }
    }
    return code;
  }

 private:
  int run_once(const std::string& arguments, std::string* output, const std::string& prefix) const {
    const std::filesystem::path log = folder_ / "last.log";
    const std::string command = "cd '" + folder_.string() + "' && " + prefix + "'" +
                                binary_.string() + "' " + arguments + " > '" + log.string() +
                                "' 2>&1";
    const int status = std::system(command.c_str());
    if (output) *output = read_bytes(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // The .glb files that `-o OUT.glb` or `-o DIR` of `arguments` names and that changed
  // since `since`.
  std::vector<std::filesystem::path> assets_written_since(
      const std::string& arguments, std::filesystem::file_time_type since) const {
    std::istringstream words(arguments);
    std::string word, target;
    while (words >> word)
      if ((word == "-o" || word == "--output") && words >> target) break;
    if (target.size() >= 2 && target.front() == '\'' && target.back() == '\'')
      target = target.substr(1, target.size() - 2);
    std::vector<std::filesystem::path> assets;
    if (target.empty()) return assets;
    const std::filesystem::path out = folder_ / target;  // an absolute target replaces folder_
    std::error_code error;
    const auto fresh = [&](const std::filesystem::path& file) {
      return file.extension() == ".glb" && std::filesystem::is_regular_file(file, error) &&
             std::filesystem::last_write_time(file, error) >= since;
    };
    if (fresh(out)) assets.push_back(out);
    if (std::filesystem::is_directory(out, error))
      for (const auto& entry : std::filesystem::directory_iterator(out, error))
        if (fresh(entry.path())) assets.push_back(entry.path());
    return assets;
  }

  std::filesystem::path binary_;
  std::filesystem::path folder_;
};

}  // namespace wedge::testing
