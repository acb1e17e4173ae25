// Small file helpers every reader in formats/ shares.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wedge {

/// The whole file as bytes. Throws InputError naming the file when it cannot be read.
std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& file);

/// The file's extension in lower case, with its dot (".glb"); empty when it has none.
std::string lowercase_extension(const std::filesystem::path& file);

}  // namespace wedge
