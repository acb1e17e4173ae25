// Running a wedgebake CLI from the end-to-end tests: a private working folder per test
// program, the exit code, and the combined output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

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
  int run(const std::string& arguments, std::string* output = nullptr,
          const std::string& prefix = "") const {
    const std::filesystem::path log = folder_ / "last.log";
    const std::string command = "cd '" + folder_.string() + "' && " + prefix + "'" +
                                binary_.string() + "' " + arguments + " > '" + log.string() +
                                "' 2>&1";
    const int status = std::system(command.c_str());
    if (output) *output = read_bytes(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  std::filesystem::path binary_;
  std::filesystem::path folder_;
};

}  // namespace wedge::testing
