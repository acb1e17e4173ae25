// Small file helpers every reader in formats/ shares.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wedge {

/// Throws InputError "FILE: no such file" unless `file` names a regular file, or with
/// the system's reason when it refuses the name ("File name too long"): never
/// std::filesystem::filesystem_error, which a hostile name in a scene or a table
/// attribute would otherwise raise past the readers (found by scene_reader_fuzz).
void require_regular_file(const std::filesystem::path& file);

/// True when `file` exists; false, not an exception, for a name the system refuses.
bool file_exists(const std::filesystem::path& file);

/// The whole file as bytes. Throws InputError naming the file when it cannot be read.
std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& file);

/// The file's extension in lower case, with its dot (".glb"); empty when it has none.
std::string lowercase_extension(const std::filesystem::path& file);

}  // namespace wedge
