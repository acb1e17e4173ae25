// Bounds-checked reads of glTF accessors (tinygltf's model, glTF 2.0 section 3.6):
// every offset, stride and count is checked against its buffer view and buffer first.
#pragma once

#include <tiny_gltf.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wedge {

/// The VEC3 values of accessor `index` as floats: float components, or byte and short
/// ones (normalized or not, as KHR_mesh_quantization allows). Throws InputError starting with
/// `where`.
std::vector<std::array<float, 3>> read_vec3_accessor(const tinygltf::Model& model, int index,
                                                     const std::string& where);

/// The unsigned integer SCALAR values of accessor `index` (UNSIGNED_BYTE, _SHORT or _INT).
std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int index,
                                               const std::string& where);

/// The bytes of buffer view `index`, checked against its buffer.
std::vector<std::uint8_t> read_buffer_view(const tinygltf::Model& model, int index,
                                           const std::string& where);

/// The element count of accessor `index`, checked to exist.
size_t accessor_count(const tinygltf::Model& model, int index, const std::string& where);

}  // namespace wedge
