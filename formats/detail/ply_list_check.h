// A check of a PLY file's list counts before OpenMesh reads it. OpenMesh sizes a face's
// index list from the count the file gives, so a 219-byte binary PLY whose one face claims
// two billion indices takes gigabytes before the reader finds the file short.
#pragma once

#include <cstdint>
#include <filesystem>

namespace wedge {

/// Walks every element of the PLY `file` (of `size` bytes, its header already checked by
/// check_mesh_header), ASCII or binary, and throws InputError naming the file, the element
/// and the record when a list's count is negative or more than the bytes left in the file
/// can hold. A file that ends early passes, for the reader's own count check to name.
void check_ply_lists(const std::filesystem::path& file, std::uint64_t size);

}  // namespace wedge
