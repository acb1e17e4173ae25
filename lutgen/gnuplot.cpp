#include "lutgen/gnuplot.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/errors.h"

extern char** environ;

namespace wedge {

std::string gnuplot_string(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) {
    quoted += c;
    if (c == '\'') quoted += '\'';
  }
  return quoted + "'";
}

std::string gnuplot_words(const std::vector<std::string>& words) {
  std::string joined;
  for (const std::string& word : words) joined += (joined.empty() ? "" : " ") + word;
  return gnuplot_string(joined);
}

namespace {

// Runs `gnuplot -e ASSIGNMENTS -` with `script` on its standard input (no shell, so no
// quoting beyond gnuplot's own); returns its exit status, or -1 when it did not start.
int run_gnuplot(const std::string& assignments, std::string_view script) {
  int pipe_ends[2];
  if (::pipe(pipe_ends) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_ends[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_ends[1]);
  std::string program = "gnuplot", flag = "-e", argument = assignments, from_stdin = "-";
  char* argv[] = {program.data(), flag.data(), argument.data(), from_stdin.data(), nullptr};
  pid_t child = 0;
  const int spawned = posix_spawnp(&child, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_ends[0]);
  if (spawned != 0) {
    ::close(pipe_ends[1]);
    return -1;
  }
  // A gnuplot that quits early must fail the chart, not kill the tool with SIGPIPE.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  for (size_t written = 0; written < script.size();) {
    const ssize_t n = ::write(pipe_ends[1], script.data() + written, script.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // gnuplot quit early: its status says why
    written += size_t(n);
  }
  ::close(pipe_ends[1]);
  ::sigaction(SIGPIPE, &previous, nullptr);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void render_gnuplot(const std::filesystem::path& png, std::string_view script,
                    const std::vector<GnuplotVariable>& variables) {
  write_atomically(png, [&](const std::filesystem::path& temporary) {
    std::string assignments = "set terminal pngcairo size 1200,750 enhanced font 'sans,11'; ";
    assignments += "set output " + gnuplot_string(temporary.string());
    for (const auto& [name, value] : variables) assignments += "; " + name + " = " + value;
    const int status = run_gnuplot(assignments, std::string(script) + "\nset output\n");
    if (status == -1)
      throw OutputError(png.string() + ": cannot start gnuplot (Debian package gnuplot-nox)");
    if (status != 0 || !std::filesystem::exists(temporary) ||
        std::filesystem::file_size(temporary) == 0) {
      throw OutputError(png.string() + ": gnuplot failed (status " + std::to_string(status) +
                        "); is gnuplot-nox installed?");
    }
  });
}

}  // namespace wedge
