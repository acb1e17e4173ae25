// Progress on long work: a percentage on stderr, only when stderr is a terminal
// (ARCHITECTURE.md, "CLI behaviour"). Safe to advance from several threads.
#pragma once

#include <atomic>
#include <mutex>
#include <string>

namespace wedge {

/// Reports `done / total` as it advances; prints nothing when stderr is not a terminal.
class Progress {
 public:
  /// Starts a task called `label` of `total` units.
  Progress(std::string label, size_t total);
  /// Ends the line if anything was printed.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Records `units` more units done.
  void advance(size_t units = 1);
  /// Turns progress off for the rest of the process (`-q`).
  static void silence();

 private:
  std::string label_;
  size_t total_;
  bool enabled_;
  std::atomic<size_t> done_{0};
  std::atomic<int> shown_percent_{-1};
  std::mutex print_mutex_;
};

}  // namespace wedge
