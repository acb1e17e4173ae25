// Per-process scratch folders for tests: created under the temp folder on first use, and
// removed when the test process ends having passed every test it ran (a failing run
// keeps them, so the files can be looked at).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <set>
#include <string>

namespace wedge::testing {

namespace detail {

// The folders handed out; its destructor runs at process exit.
class ScratchFolders {
 public:
  ~ScratchFolders() {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ignored;
    for (const auto& folder : folders_) std::filesystem::remove_all(folder, ignored);
  }
  const std::filesystem::path& add(std::filesystem::path folder) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::filesystem::create_directories(folder);
    return *folders_.insert(std::move(folder)).first;
  }

 private:
  std::mutex mutex_;
  std::set<std::filesystem::path> folders_;
};

inline ScratchFolders& scratch_folders() {
  // GoogleTest's UnitTest is a function-local static too: made first, it is destroyed
  // after the folders, so their destructor can still ask whether the run passed.
  ::testing::UnitTest::GetInstance();
  static ScratchFolders folders;
  return folders;
}

}  // namespace detail

/// The folder `TAG_PID` under the temp folder, created if needed, removed at exit when
/// every test of this process passed.
inline std::filesystem::path scratch_folder(const std::string& tag) {
  return detail::scratch_folders().add(std::filesystem::temp_directory_path() /
                                       (tag + "_" + std::to_string(::getpid())));
}

}  // namespace wedge::testing
