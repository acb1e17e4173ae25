// run_cli's mapping of errors to exit codes (core/cli_main.h, docs/cli.md): each
// wedgebake error keeps its own code, a filesystem error is an output error, and anything
// else is an internal error that names its type and the command it came from.
#include "core/cli_main.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace wedge {
namespace {

// Runs `tool run` with a subcommand whose work is `work`; returns the exit code and
// fills `error_output` with what the run printed on stderr.
int run_throwing(const std::function<void()>& work, std::string& error_output) {
  CLI::App app("a tool whose one command fails");
  CLI::App* command = app.add_subcommand("run", "does the work");
  command->callback(work);
  std::vector<std::string> words{"tool", "run"};
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  testing::internal::CaptureStderr();
  const int code = run_cli(app, static_cast<int>(argv.size()), argv.data(), "tool");
  error_output = testing::internal::GetCapturedStderr();
  return code;
}

TEST(CliExitCodes, AnUnexpectedStandardExceptionIsAnInternalErrorNamingItsTypeAndCommand) {
  std::string error_output;
  EXPECT_EQ(run_throwing([] { throw std::out_of_range("index 7 past 3"); }, error_output), 6);
  EXPECT_EQ(error_output,
            "tool: internal error: index 7 past 3 (std::out_of_range, thrown in 'tool run'); "
            "please report it with the command line and its inputs\n");
}

TEST(CliExitCodes, OutOfMemoryAndNonStandardExceptionsAreInternalErrors) {
  std::string error_output;
  EXPECT_EQ(run_throwing([] { throw std::bad_alloc(); }, error_output), 6);
  EXPECT_NE(error_output.find("tool: internal error: out of memory (std::bad_alloc"),
            std::string::npos)
      << error_output;
  EXPECT_EQ(run_throwing([] { throw 42; }, error_output), 6);
  EXPECT_NE(error_output.find("not a std::exception (int, thrown in 'tool run')"),
            std::string::npos)
      << error_output;
}

TEST(CliExitCodes, WedgebakeErrorsKeepTheirCodesAndFilesystemErrorsAreOutputErrors) {
  std::string error_output;
  EXPECT_EQ(run_throwing([] { throw InputError("mesh.obj: line 3: a face with 2 corners"); },
                         error_output),
            2);
  EXPECT_EQ(error_output, "tool: error: mesh.obj: line 3: a face with 2 corners\n");
  EXPECT_EQ(run_throwing(
                [] {
                  throw std::filesystem::filesystem_error(
                      "cannot create directory", std::filesystem::path("/read-only/out"),
                      std::make_error_code(std::errc::read_only_file_system));
                },
                error_output),
            4);
  EXPECT_NE(error_output.find("/read-only/out"), std::string::npos) << error_output;
  EXPECT_EQ(run_throwing([] {}, error_output), 0);
  EXPECT_EQ(error_output, "");
}

}  // namespace
}  // namespace wedge
