// Verification of baked tables against their closed forms, sampling exactly as a GPU
// would (docs/tables.md sections 2-4): the analyzer beside every baker.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lutgen/ama4d.h"
#include "lutgen/atan2cube.h"
#include "lutgen/error_stats.h"
#include "lutgen/sphere3d.h"

namespace wedge {

/// How many points to draw.
struct VerifyOptions {
  size_t random_points = 400000;
  std::uint64_t seed = 20031;
};

/// A verification report. `random` are uniform points over the table's domain;
/// `adversarial` the known failure points (d0 near 0 and 1, endpoints at F, endpoints
/// near O with d1/d0 fixed, points on the light's boundary); `singular` the exact
/// discontinuities of the contract (an endpoint exactly at O, where the contract's
/// limiting value differs from every one-sided limit; for atan2cube the branch cut and
/// the poles), which no filtered table can match and which are reported apart.
struct VerifyReport {
  std::string kind, dims, param, light, storage;
  size_t bytes = 0;  ///< texel payload in bytes
  ErrorStats random, adversarial, singular;

  /// max over `random` and `adversarial`: the figure `--max-error` gates on.
  double max_error() const;
  /// The report as stable JSON.
  nlohmann::json to_json() const;
  /// A few lines for a terminal.
  std::string to_text() const;
};

/// One sphere3d lookup's input: |d0|, the endpoint distances from F, and their side.
struct SphereProbe {
  double d0, d1, d2;
  bool same;
};

/// The sphere3d points every verification probes: d0 near 0 and 1, endpoints at F, on
/// the light's boundary (just inside and outside), at the clamp, and at fixed d1/d0 as
/// d0 -> 0 (in line with O), both sides; an endpoint exactly at O is left out (singular).
std::vector<SphereProbe> sphere3d_adversarial_probes();

/// One edge's endpoints in the light frame, inside the light.
struct EdgeProbe {
  glm::dvec2 a, b;
};

/// The ama4d points every verification probes for `shape`, drawn from `seed`: A = B,
/// endpoints on the boundary, chords through O, an endpoint next to O, and chords at d0
/// near 0 and 1 with endpoints on the boundary or at F.
std::vector<EdgeProbe> ama4d_adversarial_probes(const LightShape& shape, std::uint64_t seed);

/// Verifies a sphere3d table (trilinear, clamp-to-edge, HALF as stored).
VerifyReport verify_sphere3d(const Sphere3dTable& table, const VerifyOptions& options);

/// Verifies an ama4d table against `shape`'s exact E with A, B inside the light.
VerifyReport verify_ama4d(const Ama4dTable& table, const LightShape& shape,
                          const VerifyOptions& options);

/// Verifies an atan2 cube map (bilinear within the face).
VerifyReport verify_atan2cube(const Atan2Cube& cube, const VerifyOptions& options);

}  // namespace wedge
