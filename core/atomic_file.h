// Atomic file output: write to a temporary file beside the target, then rename, so a
// failed run never leaves a half-written output (docs/architecture.md, "CLI behaviour"). Inside
// an OutputTransaction the renames wait until the whole run has succeeded, so a failed
// run leaves no new file at all.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace wedge {

/// Calls `write(temporary_path)` to produce the file, then renames it onto `target`
/// (at once, or at OutputTransaction::commit while a transaction is open). The temporary
/// lives in the target's folder, so the rename is atomic on POSIX. If `write` throws, the
/// temporary is removed and the exception is rethrown; if the rename fails, an
/// OutputError naming `target` is thrown. Missing parent folders are created (the CLIs
/// decide beforehand which folders may be: output_paths.h). The temporary is removed on
/// SIGTERM, SIGINT and SIGHUP, and after a SIGKILL by the next write into its folder
/// (temporary_files.h). Safe from several threads.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

/// Writes `contents` to `target` atomically (see write_atomically).
void write_text_atomically(const std::filesystem::path& target, const std::string& contents);

/// Writes `bytes` to `target` atomically (see write_atomically).
void write_bytes_atomically(const std::filesystem::path& target,
                            const std::vector<std::uint8_t>& bytes);

/// Where the contents last written to `target` can be read back during the run: the
/// staged temporary while a transaction holds it, else `target` itself.
std::filesystem::path readable_path(const std::filesystem::path& target);

/// All-or-nothing output for one run of a tool. While it is open, every write_atomically
/// writes its temporary at once and defers the rename; commit() renames them all, and a
/// transaction destroyed without commit() removes them. One may be open at a time.
class OutputTransaction {
 public:
  OutputTransaction();
  /// Removes every temporary not committed.
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  /// Renames every staged temporary onto its target, in the order they were written.
  /// Throws OutputError naming the first target that cannot be moved into place (the
  /// rest are removed).
  void commit();
};

}  // namespace wedge
