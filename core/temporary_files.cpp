#include "core/temporary_files.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

namespace wedge {

namespace fs = std::filesystem;

namespace {

// Tracked paths, as strdup'ed strings in lock-free slots: a signal handler may only use
// async-signal-safe calls, and an atomic exchange and unlink(2) are. Whoever exchanges a
// path out of its slot owns it, so the handler and untrack_temporary never both use one.
constexpr size_t kSlots = 1024;
std::array<std::atomic<char*>, kSlots> tracked{};

void remove_tracked_and_die(int signal_number) {
  for (auto& slot : tracked) {
    char* path = slot.exchange(nullptr);
    if (path != nullptr) ::unlink(path);
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

// The writer's PID of a temporary name "NAME.tmp-PID-N" (or the older "NAME.tmp-PID"),
// or 0 when `name` is not one.
pid_t writer_of(const std::string& name) {
  const size_t at = name.rfind(".tmp-");
  if (at == std::string::npos) return 0;
  const std::string rest = name.substr(at + 5);
  const size_t dash = rest.find('-');
  const std::string pid = rest.substr(0, dash);
  const std::string counter = dash == std::string::npos ? "0" : rest.substr(dash + 1);
  auto digits = [](const std::string& text) {
    return !text.empty() && text.size() < 10 &&
           text.find_first_not_of("0123456789") == std::string::npos;
  };
  return digits(pid) && digits(counter) ? static_cast<pid_t>(std::stol(pid)) : 0;
}

}  // namespace

fs::path temporary_for(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  fs::path temporary = target;
  temporary += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return temporary;
}

void track_temporary(const fs::path& temporary) {
  char* copy = ::strdup(temporary.c_str());
  if (copy == nullptr) return;
  for (auto& slot : tracked) {
    char* empty = nullptr;
    if (slot.compare_exchange_strong(empty, copy)) return;
  }
  std::free(copy);  // every slot taken: this one is cleaned only on the next run
}

void untrack_temporary(const fs::path& temporary) {
  for (auto& slot : tracked) {
    char* path = slot.load();
    if (path == nullptr || std::strcmp(path, temporary.c_str()) != 0) continue;
    if (slot.compare_exchange_strong(path, nullptr)) std::free(path);
    return;
  }
}

void remove_temporaries_on_signals() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    for (int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
      struct sigaction action {};
      action.sa_handler = &remove_tracked_and_die;
      sigemptyset(&action.sa_mask);
      ::sigaction(signal_number, &action, nullptr);
    }
  });
}

void remove_stale_temporaries(const fs::path& folder) {
  static std::mutex mutex;
  static std::set<fs::path> swept;
  const fs::path where = folder.empty() ? fs::path(".") : folder;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(where).second) return;
  }
  std::error_code ec;
  for (fs::directory_iterator it(where, ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t writer = writer_of(it->path().filename().string());
    if (writer <= 0 || writer == ::getpid()) continue;
    if (::kill(writer, 0) == 0 || errno != ESRCH) continue;  // running, or not ours to ask
    std::error_code ignored;
    if (it->is_regular_file(ignored)) fs::remove(it->path(), ignored);
  }
}

}  // namespace wedge
