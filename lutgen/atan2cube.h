// The atan2 cube map of the AMA sphere shader (ADMAM03; docs/tables.md section 4): an EXR
// environment map (envmap = ENVMAP_CUBE), faces N x N stacked +X, -X, +Y, -Y, +Z, -Z,
// storing atan2(y, x)/(2 pi) + 1/2 for the direction through each texel centre.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "formats/exr_table.h"

namespace wedge {

/// The cube map in memory: one channel `Y`, width n, height 6n (OpenEXR's cube layout).
struct Atan2Cube {
  int n = 64;
  PixelStorage storage = PixelStorage::half;
  std::vector<float> values;
  int subtexel_bits = 8;  ///< filtering precision of lookups (0: exact weights)

  /// Bilinear lookup inside the face the direction hits, clamp-to-edge at face borders.
  double lookup(glm::dvec3 direction) const;
};

/// The exact value: atan2(y, x)/(2 pi) + 1/2.
double atan2cube_exact(glm::dvec3 direction);

/// Bakes the cube, with texel directions from OpenEXR's own CubeMap convention.
Atan2Cube bake_atan2cube(int n, PixelStorage storage);

/// Converts to the EXR environment map with its attributes.
ExrTable atan2cube_to_exr(const Atan2Cube& cube);

/// Reads the map back; throws InputError naming `source` and the attribute.
Atan2Cube atan2cube_from_exr(const ExrTable& image, const std::string& source);

}  // namespace wedge
