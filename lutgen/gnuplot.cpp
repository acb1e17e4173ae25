#include "lutgen/gnuplot.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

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

// How a gnuplot run ended.
struct GnuplotEnd {
  bool started = false;
  int status = 0;  ///< its exit status, when it exited
  int signal = 0;  ///< the signal that ended it, if one did
};

// Runs `gnuplot -e ASSIGNMENTS -` with `script` on its standard input (no shell, so no
// quoting beyond gnuplot's own).
GnuplotEnd run_gnuplot(const std::string& assignments, std::string_view script) {
  int pipe_ends[2];
  if (::pipe(pipe_ends) != 0) return {};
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
    return {};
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
  if (WIFSIGNALED(status)) return {true, 0, WTERMSIG(status)};
  return {true, WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0};
}

// Whether `file` is a whole PNG: the signature, and an IEND chunk at the end (PNG 1.2,
// 3.1 and 11.2.5). gnuplot's cairo terminal ignores a failed write (EFBIG under a
// file-size limit, ENOSPC), so it may exit 0 after writing part of the image.
bool is_whole_png(const std::filesystem::path& file) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  static const std::string end("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? std::streamoff(in.tellg()) : -1;
  if (size < std::streamoff(signature.size() + end.size())) return false;
  std::string head(signature.size(), '\0'), tail(end.size(), '\0');
  in.seekg(0);
  in.read(head.data(), std::streamsize(head.size()));
  in.seekg(size - std::streamoff(end.size()));
  in.read(tail.data(), std::streamsize(tail.size()));
  return in && head == signature && tail == end;
}

}  // namespace

void render_gnuplot(const std::filesystem::path& png, std::string_view script,
                    const std::vector<GnuplotVariable>& variables, std::pair<int, int> size) {
  write_atomically(png, [&](const std::filesystem::path& temporary) {
    std::string assignments = "set terminal pngcairo size " + std::to_string(size.first) + "," +
                              std::to_string(size.second) + " enhanced font 'sans,11'; ";
    assignments += "set output " + gnuplot_string(temporary.string());
    for (const auto& [name, value] : variables) assignments += "; " + name + " = " + value;
    const GnuplotEnd end = run_gnuplot(assignments, std::string(script) + "\nset output\n");
    if (!end.started)
      throw OutputError(png.string() + ": cannot start gnuplot (Debian package gnuplot-nox)");
    if (end.signal != 0)
      throw OutputError(png.string() + ": gnuplot was killed by signal " +
                        std::to_string(end.signal) + " (" + strsignal(end.signal) + ")" +
                        (end.signal == SIGXFSZ ? ": the file-size limit" : ""));
    if (end.status != 0)
      throw OutputError(png.string() + ": gnuplot failed (status " + std::to_string(end.status) +
                        ")");
    if (!is_whole_png(temporary))
      throw OutputError(png.string() +
                        ": gnuplot wrote no whole PNG (no IEND chunk at its end): a full disk "
                        "or a file-size limit?");
  });
}

}  // namespace wedge
