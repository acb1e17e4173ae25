// The thesis's 3D sphere-light tables (thesis section 4.2.2, docs/tables.md section 2):
// two channels `same` and `diff` over (d0, d1, d2), stored as a 2D atlas of 3D slices,
// with a choice of parameterization, a GPU-exact trilinear sampler, and the baker.
#pragma once

#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "formats/exr_table.h"

namespace wedge {

/// Texel counts per axis: n0 along the first coordinate (d0), n1 and n2 along the others.
struct Sphere3dDims {
  int n0 = 32, n1 = 32, n2 = 32;
  /// "N0xN1xN2", the `wedge.dims` value.
  std::string text() const;
  /// Texel count per channel.
  size_t texels() const { return static_cast<size_t>(n0) * n1 * n2; }
};

/// Maps an edge (d0, d1, d2, same/diff) to texture coordinates, and says what each texel
/// stores. d0 in [0, 1) is |distance of the edge line|, d1 and d2 the endpoint distances
/// from the foot F (clamped to [0, 1]); `same` when both lie on the same side of F.
class Sphere3dParameterization {
 public:
  virtual ~Sphere3dParameterization() = default;
  /// The `wedge.param` name.
  virtual std::string name() const = 0;
  /// The exact mapping in words and as a formula (`wedge.paramMapping`).
  virtual std::string mapping() const = 0;
  /// Normalized texture coordinates for a lookup.
  virtual glm::dvec3 texcoord(double d0, double d1, double d2, const Sphere3dDims& dims) const = 0;
  /// The value texel (i, j, k) of channel `same` (or `diff`) stores.
  virtual double texel_value(int i, int j, int k, bool same, const Sphere3dDims& dims) const = 0;
};

/// The parameterization called `name`: `thesis` (texture coordinate = (d0, d1, d2),
/// the baseline), `angle` (docs/tables.md section 2's example) or `angle-sorted`
/// (this project's design, see its mapping()). Throws UsageError for another name.
const Sphere3dParameterization& sphere3d_parameterization(const std::string& name);

/// Names of all parameterizations, baseline first.
std::vector<std::string> sphere3d_parameterization_names();

/// A sphere3d table in memory. Channel values are already rounded to the storage type.
struct Sphere3dTable {
  Sphere3dDims dims;
  const Sphere3dParameterization* param = nullptr;
  PixelStorage storage = PixelStorage::half;
  std::vector<float> same;  ///< atlas order: index (k * n1 + j) * n0 + i
  std::vector<float> diff;
  int subtexel_bits = 8;  ///< filtering precision of lookups (0: exact weights)

  /// E looked up as a GPU would: channel by side, trilinear, clamp-to-edge. Only
  /// |d0| < 1 is meaningful (callers branch to E = 0 beyond, as a shader must).
  double lookup(double d0, double d1, double d2, bool same_side) const;
};

/// Bakes the table (in parallel; the result does not depend on the thread count).
Sphere3dTable bake_sphere3d(const Sphere3dParameterization& param, Sphere3dDims dims,
                            PixelStorage storage);

/// The exact value a sphere3d lookup approximates: the disk's E for the canonical segment
/// with the limiting values of docs/coverage.md section 1 (E = 0 at an endpoint on O).
double sphere3d_exact(double d0, double d1, double d2, bool same_side);

/// Converts to the EXR atlas of docs/tables.md section 2 (attributes other than the
/// measured errors filled in).
ExrTable sphere3d_to_exr(const Sphere3dTable& table);

/// Reads the atlas back; throws InputError naming `source` and the attribute when dims,
/// param or channels do not match the contract.
Sphere3dTable sphere3d_from_exr(const ExrTable& image, const std::string& source);

}  // namespace wedge
