// The Akenine-Moeller/Assarsson 4D coverage tables (Assarsson and Akenine-Moeller, "A
// Geometry-based Soft Shadow Volume Algorithm using Graphics Hardware", 2003, AAM03; and
// Assarsson, Dougherty, Mounier and Akenine-Moeller, "An Optimized Soft Shadow Volume
// Algorithm with Real-Time Performance", 2003, ADMAM03; docs/tables.md section 3): E(A, B) over the
// two clipped endpoints, stored as an (N*N) x (N*N) atlas of N x N tiles. A picks the tile
// (nearest), B the texel in it (bilinear, clamped).
#pragma once

#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "formats/exr_table.h"
#include "lutgen/light_shape.h"

namespace wedge {

/// An ama4d table in memory. Values are already rounded to the storage type.
struct Ama4dTable {
  int n = 32;         ///< texels per axis; the atlas is (n*n) x (n*n)
  std::string light;  ///< `disk`, `rect` or `textured`
  PixelStorage storage = PixelStorage::half;
  std::vector<float> coverage;  ///< index y * (n*n) + x, x = i1*n + i2, y = j1*n + j2
  std::string texture_file;     ///< textured only: the texture's file name
  std::string texture_sha256;   ///< textured only
  int subtexel_bits = 8;        ///< filtering precision of lookups (0: exact weights)

  /// E looked up with the papers' sampling: nearest tile for A, bilinear for B clamped
  /// inside the tile. A and B are in the light frame, already clipped to the light.
  double lookup(glm::dvec2 a, glm::dvec2 b) const;
};

/// The light-frame coordinate of texel index `index` on an axis of n: -1 + 2 (index+0.5)/n.
double ama4d_texel_centre(int index, int n);

/// Bakes E(A', B') at every texel pair, A' and B' the texel centres clamped into the light
/// (radially for the disk, per coordinate for the square). Parallel, thread-count
/// independent.
Ama4dTable bake_ama4d(const LightShape& shape, int n, PixelStorage storage);

/// Converts to the EXR atlas (channel `coverage`) with its attributes.
ExrTable ama4d_to_exr(const Ama4dTable& table);

/// Reads the atlas back; throws InputError naming `source` and the attribute.
Ama4dTable ama4d_from_exr(const ExrTable& image, const std::string& source);

}  // namespace wedge
