// Atomic file output: write to a temporary file beside the target, then rename, so a
// failed run never leaves a half-written output (ARCHITECTURE.md, "CLI behaviour").
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace wedge {

/// Calls `write(temporary_path)` to produce the file, then renames it onto `target`.
/// The temporary lives in the target's folder, so the rename is atomic on POSIX. If
/// `write` throws, the temporary is removed and the exception is rethrown; if the rename
/// fails, an OutputError naming `target` is thrown. Missing parent folders are created.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

/// Writes `contents` to `target` atomically (see write_atomically).
void write_text_atomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace wedge
