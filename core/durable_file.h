// Files written so that a full disk, a file-size limit or an I/O error can never pass for
// success: every write(2), the fsync(2) and the close(2) are checked, and the data is on
// disk before write_atomically renames the file into place (a crash after the rename
// then cannot leave the target empty). Streams and stdio hide errors of their final
// flush in destructors, which is how a small EXR on a full disk once came out as a
// 0-byte file with exit 0.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace wedge {

/// A new file (created or truncated) written with checked POSIX calls and a user-space
/// buffer. Errors throw OutputError naming `target` (the output the file stands in for)
/// and the system's reason.
class DurableFile {
 public:
  /// Opens `path` for writing; `target` names the output in errors.
  DurableFile(const std::filesystem::path& path, std::string target);
  /// Closes the file if commit() was not reached (after an error); errors are ignored.
  ~DurableFile();
  DurableFile(const DurableFile&) = delete;
  DurableFile& operator=(const DurableFile&) = delete;

  /// Appends `size` bytes.
  void write(const void* data, size_t size);
  /// Writes what is buffered, fsyncs and closes; throws OutputError on any failure.
  void commit();

 private:
  void flush();
  int fd_ = -1;
  std::string target_;
  std::string buffer_;
};

/// Writes `size` bytes to `path` durably (DurableFile); `target` names the output.
void write_file_durably(const std::filesystem::path& path, const void* data, size_t size,
                        const std::string& target);

}  // namespace wedge
