#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace wedge {

namespace {

std::atomic<bool> silenced{false};

constexpr auto kRefresh = std::chrono::milliseconds(250);
constexpr int kBarWidth = 20;

bool progress_wanted() {
  if (silenced) return false;
  const char* force = std::getenv("WEDGE_PROGRESS");
  if (force != nullptr && std::strcmp(force, "always") == 0) return true;
  return ::isatty(2) != 0;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "label: [#####...............]  25%  3.1 s" for a known total, "label: 3.1 s" otherwise.
std::string figures(const Progress& task) {
  char text[96];
  const double elapsed = seconds_since(task.started());
  if (task.total() == 0) {
    std::snprintf(text, sizeof text, "%.1f s", elapsed);
  } else {
    const size_t done = std::min(task.done(), task.total());
    const int filled = static_cast<int>(kBarWidth * done / task.total());
    const int percent = static_cast<int>(100 * done / task.total());
    std::snprintf(text, sizeof text, "[%s%s] %3d%% %5.1f s",
                  std::string(size_t(filled), '#').c_str(),
                  std::string(size_t(kBarWidth - filled), '.').c_str(), percent, elapsed);
  }
  return task.label() + ": " + text;
}

// The one progress line of the process: its owner, the tasks nested in it, and the thread
// that redraws it while no unit completes.
class ProgressLine {
 public:
  static ProgressLine& get() {
    static ProgressLine line;
    return line;
  }

  void begin(Progress* task) {
    std::unique_lock<std::mutex> lock(mutex_);
    tasks_.push_back(task);
    if (tasks_.size() == 1) {
      stop_ = false;
      ticker_ = std::thread([this] { tick(); });
    }
    draw(lock);
  }

  void end(Progress* task, bool stopped) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (tasks_.empty() || tasks_.front() != task) {
      tasks_.erase(std::remove(tasks_.begin(), tasks_.end(), task), tasks_.end());
      draw(lock);
      return;
    }
    stop_ = true;
    wake_.notify_all();
    lock.unlock();
    ticker_.join();
    lock.lock();
    const std::string line = task->label() + (stopped ? ": stopped after " : ": done in ") +
                             format_seconds(seconds_since(task->started()));
    std::fprintf(stderr, "\r%s%s\n", line.c_str(), padding(line).c_str());
    std::fflush(stderr);
    shown_length_ = 0;
    tasks_.clear();
  }

  void changed() {
    std::unique_lock<std::mutex> lock(mutex_);
    draw(lock);
  }

 private:
  static std::string format_seconds(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", seconds);
    return text;
  }

  // Spaces over what the previous, longer line left.
  std::string padding(const std::string& line) const {
    return line.size() < shown_length_ ? std::string(shown_length_ - line.size(), ' ') : "";
  }

  void draw(std::unique_lock<std::mutex>&) {
    if (tasks_.empty()) return;
    std::string line = figures(*tasks_.front());
    if (tasks_.size() > 1) line += " | " + figures(*tasks_.back());
    std::fprintf(stderr, "\r%s%s", line.c_str(), padding(line).c_str());
    std::fflush(stderr);
    shown_length_ = line.size();
  }

  void tick() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, kRefresh, [this] { return stop_; })) draw(lock);
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Progress*> tasks_;  // the owner first, then nested tasks, newest last
  std::thread ticker_;
  bool stop_ = false;
  size_t shown_length_ = 0;
};

}  // namespace

void Progress::silence() { silenced = true; }

Progress::Progress(std::string label, size_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(progress_wanted()),
      started_(std::chrono::steady_clock::now()),
      exceptions_at_start_(std::uncaught_exceptions()) {
  if (enabled_) ProgressLine::get().begin(this);
}

Progress::~Progress() {
  if (enabled_) ProgressLine::get().end(this, std::uncaught_exceptions() > exceptions_at_start_);
}

void Progress::advance(size_t units) {
  const size_t done = done_ += units;
  if (!enabled_ || total_ == 0) return;
  const int percent = static_cast<int>(100 * std::min(done, total_) / total_);
  int shown = shown_percent_.load();
  if (percent <= shown || !shown_percent_.compare_exchange_strong(shown, percent)) return;
  ProgressLine::get().changed();
}

}  // namespace wedge
