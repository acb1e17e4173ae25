// SHA-256 of a file, used to pin the light texture a textured ama4d table was baked from
// (docs/tables.md section 3).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace wedge {

/// Lower-case hex SHA-256 of the file's bytes (OpenSSL EVP). Throws InputError if the
/// file cannot be read.
std::string sha256_of_file(const std::filesystem::path& file);

/// Lower-case hex SHA-256 of `size` bytes at `data` (an embedded texture's bytes).
std::string sha256_hex(const void* data, size_t size);

}  // namespace wedge
