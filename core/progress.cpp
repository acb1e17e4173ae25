#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

namespace wedge {

namespace {

std::atomic<bool> silenced{false};

}  // namespace

void Progress::silence() { silenced = true; }

Progress::Progress(std::string label, size_t total)
    : label_(std::move(label)),
      total_(total == 0 ? 1 : total),
      enabled_(!silenced && ::isatty(2) != 0) {}

Progress::~Progress() {
  if (enabled_ && shown_percent_ >= 0) std::fprintf(stderr, "\r%s: done        \n", label_.c_str());
}

void Progress::advance(size_t units) {
  if (!enabled_) return;
  const size_t done = done_ += units;
  const int percent = static_cast<int>(100 * done / total_);
  int shown = shown_percent_.load();
  if (percent <= shown || !shown_percent_.compare_exchange_strong(shown, percent)) return;
  std::lock_guard<std::mutex> lock(print_mutex_);
  std::fprintf(stderr, "\r%s: %3d%%", label_.c_str(), percent);
  std::fflush(stderr);
}

}  // namespace wedge
