// The Akenine-Moeller/Assarsson 4D coverage tables (Assarsson and Akenine-Moeller, "A
// Geometry-based Soft Shadow Volume Algorithm using Graphics Hardware", 2003, AAM03; and
// Assarsson, Dougherty, Mounier and Akenine-Moeller, "An Optimized Soft Shadow Volume
// Algorithm with Real-Time Performance", 2003, ADMAM03; docs/tables.md section 3): E(A, B) over the
// two clipped endpoints, stored as an (N*N) x (N*N) atlas of N x N tiles, in one of two
// layouts:
//  - `endpoints`, the papers' baseline: texels hold E, A picks the tile (nearest), B the
//    texel in it (bilinear, clamped). E jumps where the edge's line crosses O and the
//    nearest pick is an O(h) error, so its maximum error does not fall with N.
//  - `sector-triangle`, this project's: E = S - T, the sector term S from a 1D cumulative
//    table over the angle and the signed triangle term T, continuous in (A, B), from a
//    quadrilinear 4D lookup (docs/tables.md section 3).
#pragma once

#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "formats/exr_table.h"
#include "lutgen/light_shape.h"

namespace wedge {

/// How an ama4d table's texels are laid out and looked up (`wedge.param`).
enum class Ama4dLayout {
  endpoints,        ///< AAM03: texels hold E at clamped texel centres
  sector_triangle,  ///< texels hold T on grid nodes, plus the 1D sector table
};

/// The `wedge.param` name of a layout: `endpoints` or `sector-triangle`.
std::string ama4d_layout_name(Ama4dLayout layout);

/// The layout called `name`; throws UsageError naming the accepted names otherwise.
Ama4dLayout ama4d_layout(const std::string& name);

/// The layout names, baseline first.
std::vector<std::string> ama4d_layout_names();

/// Nodes of the sector-triangle layout's 1D sector table: F at theta_k = -pi + 2 pi k /
/// (M - 1), M = 1025, so the square's corners fall on nodes.
inline constexpr int kAma4dSectorNodes = 1025;

/// An ama4d table in memory. Values are already rounded to the storage type.
struct Ama4dTable {
  int n = 32;         ///< texels per axis; the atlas is (n*n) x (n*n)
  std::string light;  ///< `disk`, `rect` or `textured`
  Ama4dLayout layout = Ama4dLayout::endpoints;
  PixelStorage storage = PixelStorage::half;
  std::vector<float> coverage;  ///< index y * (n*n) + x, x = i1*n + i2, y = j1*n + j2
  /// sector-triangle only: F(theta_k), the light's measure in the sector from -pi to
  /// theta_k over the whole, at kAma4dSectorNodes nodes (stored as FLOAT: F(pi) = 1).
  std::vector<float> sector;
  std::string texture_file;    ///< textured only: the texture's file name
  std::string texture_sha256;  ///< textured only
  int subtexel_bits = 8;       ///< filtering precision of lookups (0: exact weights)

  /// E for endpoints A and B in the light frame, already clipped to the light, looked
  /// up with the layout's documented sampling (the `wedge.sampling` attribute).
  double lookup(glm::dvec2 a, glm::dvec2 b) const;

  /// Bytes a GPU holds for the table: the atlas, plus the sector table as FLOAT.
  size_t bytes() const;

 private:
  double lookup_endpoints(glm::dvec2 a, glm::dvec2 b) const;
  double lookup_sector_triangle(glm::dvec2 a, glm::dvec2 b) const;
  /// sector-triangle: F at angle theta in [-pi, pi], linear between nodes.
  double sector_cumulative(double theta) const;
  /// sector-triangle: the light's measure swept counter-clockwise from ray `from` to ray
  /// `to` (less than pi apart, or exactly pi).
  double sector_counter_clockwise(glm::dvec2 from, glm::dvec2 to) const;
  /// sector-triangle: T(A, B), bilinear over the four tiles around A (full-precision
  /// weights, as the shader computes them), each fetched bilinearly in B.
  double triangle_term(glm::dvec2 a, glm::dvec2 b) const;
};

/// The light-frame coordinate of texel index `index` on an axis of n: -1 + 2 (index+0.5)/n
/// (the endpoints layout).
double ama4d_texel_centre(int index, int n);

/// The light-frame coordinate of grid node `index` on an axis of n: -1 + 2 index/(n-1)
/// (the sector-triangle layout).
double ama4d_grid_node(int index, int n);

/// Bakes a table. `endpoints`: E(A', B') at every texel pair, A' and B' the texel centres
/// clamped into the light (radially for the disk, per coordinate for the square).
/// `sector-triangle`: LightShape::triangle_fraction at every pair of grid nodes, and the
/// cumulative sector table. Parallel, thread-count independent.
Ama4dTable bake_ama4d(const LightShape& shape, int n, PixelStorage storage,
                      Ama4dLayout layout = Ama4dLayout::endpoints);

/// The sector-triangle layout's 1D table for `shape`: F at the kAma4dSectorNodes angles,
/// summed from exact sector measures between consecutive nodes, F(-pi) = 0, F(pi) = 1.
std::vector<float> bake_sector_cumulative(const LightShape& shape);

/// Converts to the EXR atlas (channel `coverage`) with its attributes.
ExrTable ama4d_to_exr(const Ama4dTable& table);

/// Reads the atlas back; throws InputError naming `source` and the attribute.
Ama4dTable ama4d_from_exr(const ExrTable& image, const std::string& source);

}  // namespace wedge
