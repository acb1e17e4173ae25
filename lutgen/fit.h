// `lutgen fit`: the smallest table that meets an accuracy target, per parameterization
// and table kind ("model no more than a scene needs").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lutgen/ama4d.h"
#include "lutgen/sphere3d.h"
#include "lutgen/verify.h"

namespace wedge {

/// What to search.
struct FitOptions {
  double max_error = 1.0 / 256;
  PixelStorage storage = PixelStorage::half;
  int max_sphere_size = 128;  ///< largest N per sphere3d axis tried
  int max_ama_size = 64;      ///< largest ama4d N tried
  VerifyOptions verify;
};

/// The outcome for one parameterization or table kind.
struct FitCandidate {
  std::string kind;   ///< sphere3d or ama4d
  std::string param;  ///< the parameterization (`wedge.param`)
  std::string light;  ///< the light shape (`wedge.light`)
  bool met = false;   ///< false when even the largest size misses the target
  std::string dims;
  size_t bytes = 0;
  VerifyReport report;                  ///< of the chosen (or the largest tried) table
  std::optional<Sphere3dTable> sphere;  ///< the chosen table, when met
  std::optional<Ama4dTable> ama;

  /// {"kind", "param", "light", "met", "dims", "bytes", "maxAbsError", "rmsError"}.
  nlohmann::json to_json() const;
};

/// For one sphere3d parameterization: the smallest cube N^3 (N on a ladder from 2 up)
/// that meets the target, then each axis shrunk on its own as far as the target allows.
FitCandidate fit_sphere3d(const Sphere3dParameterization& param, const FitOptions& options);

/// For an ama4d layout and light shape: the smallest N that meets the target (up the size
/// ladder, then a binary search below the first size that meets it).
FitCandidate fit_ama4d(const LightShape& shape, Ama4dLayout layout, const FitOptions& options);

}  // namespace wedge
