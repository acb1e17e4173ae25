#include "lutgen/fit.h"

namespace wedge {

namespace {

// Sizes tried in order; error falls roughly monotonically along it.
std::vector<int> size_ladder(int largest) {
  std::vector<int> sizes;
  for (int n : {2,  3,  4,  5,  6,  8,   10,  12,  14,  16,  20,  24,  28,  32,  40,
                48, 56, 64, 80, 96, 112, 128, 160, 192, 224, 256, 320, 384, 448, 512}) {
    if (n <= largest) sizes.push_back(n);
  }
  return sizes;
}

struct SphereTrial {
  Sphere3dTable table;
  VerifyReport report;
};

SphereTrial try_sphere(const Sphere3dParameterization& param, Sphere3dDims dims,
                       const FitOptions& options) {
  Sphere3dTable table = bake_sphere3d(param, dims, options.storage);
  VerifyReport report = verify_sphere3d(table, options.verify);
  return {std::move(table), std::move(report)};
}

}  // namespace

nlohmann::json FitCandidate::to_json() const {
  return {{"kind", kind},
          {"param", param},
          {"light", light},
          {"met", met},
          {"dims", dims},
          {"bytes", bytes},
          {"maxAbsError", report.max_error()},
          {"rmsError", report.random.rms}};
}

FitCandidate fit_sphere3d(const Sphere3dParameterization& param, const FitOptions& options) {
  FitCandidate candidate;
  candidate.kind = "sphere3d";
  candidate.param = param.name();
  candidate.light = "disk";
  std::optional<SphereTrial> best;
  for (int n : size_ladder(options.max_sphere_size)) {
    SphereTrial trial = try_sphere(param, {n, n, n}, options);
    const bool met = trial.report.max_error() <= options.max_error;
    best = std::move(trial);
    if (met) {
      candidate.met = true;
      break;
    }
  }
  if (candidate.met) {
    // Shrink each axis on its own (binary search on the texel count), keeping the target.
    for (int axis = 0; axis < 3; ++axis) {
      Sphere3dDims dims = best->table.dims;
      int* size = axis == 0 ? &dims.n0 : axis == 1 ? &dims.n1 : &dims.n2;
      int lo = 2, hi = *size;  // hi meets the target
      while (lo < hi) {
        const int mid = (lo + hi) / 2;
        *size = mid;
        SphereTrial trial = try_sphere(param, dims, options);
        if (trial.report.max_error() <= options.max_error) {
          hi = mid;
          best = std::move(trial);
        } else {
          lo = mid + 1;
        }
      }
    }
    candidate.sphere = best->table;
  }
  candidate.report = best->report;
  candidate.dims = best->table.dims.text();
  candidate.bytes = candidate.report.bytes;
  return candidate;
}

FitCandidate fit_ama4d(const LightShape& shape, Ama4dLayout layout, const FitOptions& options) {
  FitCandidate candidate;
  candidate.kind = "ama4d";
  candidate.param = ama4d_layout_name(layout);
  candidate.light = shape.name();
  const auto trial = [&](int n) {
    Ama4dTable table = bake_ama4d(shape, n, options.storage, layout);
    VerifyReport report = verify_ama4d(table, shape, options.verify);
    const bool met = report.max_error() <= options.max_error;
    if (met || !candidate.met) {
      candidate.met = met;
      candidate.report = std::move(report);
      candidate.dims = candidate.report.dims;
      candidate.bytes = candidate.report.bytes;
      if (met) candidate.ama = std::move(table);
    }
    return met;
  };
  int missed = 1;  // the largest size known to miss
  for (int n : size_ladder(options.max_ama_size)) {
    if (trial(n)) break;
    missed = n;
  }
  if (!candidate.met) return candidate;
  int lo = missed + 1, hi = candidate.ama->n;  // hi meets the target
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (trial(mid)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return candidate;
}

}  // namespace wedge
