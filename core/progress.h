// Progress on long work, on stderr when stderr is a terminal (docs/architecture.md, "CLI
// behaviour"; WEDGE_PROGRESS=always forces it, for tests and logs). One line per stage:
// the first Progress alive owns the line, which shows its bar, percentage and elapsed
// seconds, refreshed four times a second even while no unit completes, and ends as
// "LABEL: done in T s". A Progress made while another is alive (a bake inside `lutgen
// fit`, a caster's repair inside a build) prints no line of its own: the line shows the
// newest such one after the owner's figures. Safe to make and advance from several threads.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

namespace wedge {

/// Reports `done / total` as it advances.
class Progress {
 public:
  /// Starts a task called `label` of `total` units; 0 when the amount is unknown (the line
  /// then shows the elapsed time alone).
  Progress(std::string label, size_t total);
  /// Ends the task: the line owner's ends its line with "done in T s", or "stopped after
  /// T s" when an exception is unwinding through it.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Records `units` more units done.
  void advance(size_t units = 1);
  /// Turns progress off for the rest of the process (`-q`).
  static void silence();

  /// The task's label.
  const std::string& label() const { return label_; }
  /// Units done so far, and the total (0: unknown).
  size_t done() const { return done_.load(); }
  size_t total() const { return total_; }
  /// When the task started.
  std::chrono::steady_clock::time_point started() const { return started_; }

 private:
  std::string label_;
  size_t total_;
  bool enabled_;
  std::atomic<size_t> done_{0};
  std::atomic<int> shown_percent_{-1};
  std::chrono::steady_clock::time_point started_;
  int exceptions_at_start_;
};

}  // namespace wedge
