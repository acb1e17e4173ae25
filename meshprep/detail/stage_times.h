// Where a build's time goes, stage by stage, for `meshprep build -v` and `--json`
// (gltfpack-style reporting: a user must be able to see which step a slow build spends
// its time in).
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "core/progress.h"

namespace wedge::meshprep {

/// Seconds spent in each stage of one build. Per-caster stages (repair to shadow mesh)
/// are summed over the casters, which run in parallel, so they may add up to more than
/// the wall time.
struct StageTimes {
  double import = 0;      ///< reading and flattening the input file
  double repair = 0;      ///< CGAL repair, or the linear check that none is needed
  double closure = 0;     ///< the closure, manifold and orientation checks of the stored mesh
  double shadow_lod = 0;  ///< --shadow-lod: simplification and the proxy's checks, in all
  /// Of shadow_lod: the self-shadow rays (self_shadow.h), the edge collapses of every
  /// round, and the checks after each round with the sink (shadow_lod.h).
  double lod_rays = 0, lod_collapses = 0, lod_checks = 0;
  double adjacency = 0;    ///< the edge table
  double shadow_mesh = 0;  ///< the degenerate-quad mesh
  double loops = 0;        ///< silhouette loops for every light and caster in range
  double tree = 0;         ///< scene tree, bounds and effective ranges
  double encode = 0;       ///< the glTF/GLB bytes (and Draco)
  double write = 0;        ///< the file on disk

  /// Adds `other`'s seconds to these.
  void add(const StageTimes& other) {
    import += other.import, repair += other.repair, closure += other.closure;
    shadow_lod += other.shadow_lod;
    lod_rays += other.lod_rays, lod_collapses += other.lod_collapses;
    lod_checks += other.lod_checks;
    adjacency += other.adjacency, shadow_mesh += other.shadow_mesh, loops += other.loops;
    tree += other.tree, encode += other.encode, write += other.write;
  }
};

/// Adds the wall time from its construction to its destruction to `seconds`; with a
/// `stage` label, the stage also shows on the progress line (core/progress.h) while it runs.
class StageTimer {
 public:
  explicit StageTimer(double& seconds) : seconds_(seconds), start_(Clock::now()) {}
  StageTimer(double& seconds, std::string stage) : StageTimer(seconds) {
    progress_.emplace(std::move(stage), 0);
  }
  ~StageTimer() { seconds_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double& seconds_;
  Clock::time_point start_;
  std::optional<Progress> progress_;
};

}  // namespace wedge::meshprep
