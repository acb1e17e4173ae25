// Draco mesh coding (Draco 1.5): decoding .drc files and KHR_draco_mesh_compression
// primitives, and encoding shadow meshes with the sequential method, which keeps the
// vertex and face order (docs/architecture.md, "Dependencies").
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wedge {

/// A decoded Draco triangle mesh, in Draco's point order.
struct DracoMesh {
  std::vector<std::array<float, 3>> positions;
  /// The second float3 attribute asked for (empty when none was asked for).
  std::vector<std::array<float, 3>> extra;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Decodes a Draco mesh. `position_id` and `extra_id` are Draco attribute unique ids as
/// glTF's extension gives them; -1 selects the named POSITION attribute, or no extra
/// attribute. Throws InputError starting with `where` when the data is not a valid mesh.
DracoMesh decode_draco_mesh(const std::uint8_t* data, size_t size, int position_id, int extra_id,
                            const std::string& where);

/// Attribute ids of an encoded mesh, for KHR_draco_mesh_compression's `attributes`.
struct DracoEncoded {
  std::vector<std::uint8_t> bytes;
  int position_id = -1;
  int extra_id = -1;
  /// Quantization bits chosen for POSITION.
  int position_bits = 0;
  /// The quantization step in scene units: the largest extent over 2^bits - 1.
  double position_step = 0;
};

/// Encodes triangles over `positions` with an optional float3 generic attribute `extra`
/// (one value per position), sequentially and without deduplication, so the decoder
/// returns the same points and faces in the same order. POSITION is quantized with the
/// fewest bits (at least 14, at most 30) that keep every pair of distinct positions
/// distinct; coincident positions quantize identically. `extra` is stored losslessly.
DracoEncoded encode_draco_mesh(const std::vector<std::array<float, 3>>& positions,
                               const std::vector<std::array<float, 3>>& extra,
                               const std::vector<std::uint32_t>& indices);

}  // namespace wedge
