#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <mutex>
#include <utility>
#include <vector>

#include "core/durable_file.h"
#include "core/errors.h"
#include "core/temporary_files.h"

namespace wedge {

namespace fs = std::filesystem;

namespace {

// The open transaction's staged files: (target, temporary), in write order.
struct Staging {
  std::mutex mutex;
  bool open = false;
  std::vector<std::pair<fs::path, fs::path>> files;
};

Staging& staging() {
  static Staging instance;
  return instance;
}

void move_into_place(const fs::path& temporary, const fs::path& target) {
  std::error_code ec;
  fs::rename(temporary, target, ec);
  untrack_temporary(temporary);
  if (ec) {
    fs::remove(temporary, ec);
    throw OutputError(target.string() +
                      ": cannot move the finished file into place: " + ec.message());
  }
}

void remove_quietly(const fs::path& file) {
  std::error_code ignored;
  fs::remove(file, ignored);
  untrack_temporary(file);
}

}  // namespace

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) {
      throw OutputError(target.string() + ": cannot create folder " +
                        target.parent_path().string() + ": " + ec.message());
    }
  }
  remove_stale_temporaries(target.parent_path());
  const fs::path temporary = temporary_for(target);
  track_temporary(temporary);
  try {
    write(temporary);
  } catch (...) {
    remove_quietly(temporary);
    throw;
  }
  Staging& staged = staging();
  {
    std::lock_guard<std::mutex> lock(staged.mutex);
    if (staged.open) {
      // A target written twice in one run keeps only its last contents.
      for (auto& [file, previous] : staged.files) {
        if (file != target) continue;
        remove_quietly(previous);
        previous = temporary;
        return;
      }
      staged.files.emplace_back(target, temporary);
      return;
    }
  }
  move_into_place(temporary, target);
}

namespace {

void write_all(const fs::path& target, const char* data, size_t size) {
  write_atomically(target, [&](const fs::path& temporary) {
    write_file_durably(temporary, data, size, target.string());
  });
}

}  // namespace

void write_text_atomically(const fs::path& target, const std::string& contents) {
  write_all(target, contents.data(), contents.size());
}

void write_bytes_atomically(const fs::path& target, const std::vector<std::uint8_t>& bytes) {
  write_all(target, reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

fs::path readable_path(const fs::path& target) {
  Staging& staged = staging();
  std::lock_guard<std::mutex> lock(staged.mutex);
  for (const auto& [file, temporary] : staged.files)
    if (file == target) return temporary;
  return target;
}

OutputTransaction::OutputTransaction() {
  Staging& staged = staging();
  std::lock_guard<std::mutex> lock(staged.mutex);
  staged.open = true;
  staged.files.clear();
}

OutputTransaction::~OutputTransaction() {
  Staging& staged = staging();
  std::lock_guard<std::mutex> lock(staged.mutex);
  for (const auto& [target, temporary] : staged.files) remove_quietly(temporary);
  staged.files.clear();
  staged.open = false;
}

void OutputTransaction::commit() {
  Staging& staged = staging();
  std::vector<std::pair<fs::path, fs::path>> files;
  {
    std::lock_guard<std::mutex> lock(staged.mutex);
    files.swap(staged.files);
    staged.open = false;
  }
  for (size_t i = 0; i < files.size(); ++i) {
    try {
      move_into_place(files[i].second, files[i].first);
    } catch (...) {
      for (size_t j = i + 1; j < files.size(); ++j) remove_quietly(files[j].second);
      throw;
    }
  }
}

}  // namespace wedge
