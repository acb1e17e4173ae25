// One caster through the pipeline: repair (or refusal), verification, adjacency and the
// shadow mesh, with a report of every step.
#pragma once

#include <string>
#include <vector>

#include "core/errors.h"
#include "formats/shadow_asset.h"
#include "meshprep/detail/stage_times.h"
#include "meshprep/lod_tolerance.h"
#include "meshprep/repair.h"

namespace wedge::meshprep {

/// What `meshprep build --on-open` does with a caster that cannot be closed into a solid
/// (open after repair, not a 2-manifold, bounding no volume, or keeping faces of zero area).
enum class OnOpen {
  fail,  ///< the build fails, after every caster was tried, listing all of them
  skip,  ///< the mesh is kept as a receiver (drawn, casting nothing), with a warning
  open,  ///< the mesh is written marked open (--allow-open), with a warning
  /// the default: its surface, as drawn, is thickened into a thin closed slab that casts
  /// from both sides (sheet_slab.h), with a warning; it fails only when even the slab
  /// does not close
  slab,
};

/// How strictly casters are treated (the meshprep build flags).
struct CasterOptions {
  bool repair = true;                     ///< false: --no-repair, fail instead
  bool strict = false;                    ///< --strict: fail when any repair would be needed
  OnOpen on_open = OnOpen::slab;          ///< --on-open
  bool check_self_intersections = false;  ///< --check-self-intersections
  /// Build the shadow mesh: off where the asset derives it on read (version 4), so that a
  /// build neither computes nor holds it (`AssetMesh::shadow` stays empty).
  bool shadow_mesh = true;
  /// The input file, which starts every message about a mesh ("scene.glb: mesh 'x'").
  std::string source;
};

/// A caster that cannot be made a closed, outward 2-manifold: open after repair, not a
/// 2-manifold, not bounding a volume, or with no area at all (exit 2).
class UnclosableMeshError : public InputError {
 public:
  using InputError::InputError;
};

/// What happened to one caster.
struct CasterReport {
  std::string name;
  size_t triangles_in = 0;
  RepairReport repairs;
  ClosureCheck check;
  size_t shadow_triangles = 0, shadow_vertices = 0, edges = 0;
  std::vector<std::string> warnings;
  /// Seconds in repair, closure, adjacency and shadow mesh.
  StageTimes times;
  /// The share of the final area that hole filling added, 0 to 1.
  double capped_share = 0;
  /// 3 x volume / area, metres: the radius of a sphere, 1.5 x the thickness of a slab.
  double mean_thickness = 0;
  /// --shadow-lod: the proxy's triangles (0 without a proxy) and the tolerance it kept
  /// (metres, over the render mesh's vertices).
  size_t proxy_triangles = 0;
  double lod_min_tolerance = 0, lod_max_tolerance = 0;
  /// --shadow-lod auto: render vertices whose tolerance the caster's own shadow set.
  size_t lod_self_shadowed = 0;
  /// --shadow-lod: simplifications run (ShadowProxy::rounds), 0 without one.
  size_t lod_rounds = 0;
  /// Shells sealed inside another shell of the caster, dropped (enclosed_shell_faces in
  /// repair.h), and their triangles.
  size_t enclosed_shells = 0, enclosed_triangles = 0;
  /// Read from the --cache folder, not prepared here (its stage times are then 0).
  bool cached = false;
};

/// The rule by which a closed caster looks like a receiver that repair turned into a
/// slab (an open ground plane, a single-sided wall): hole filling added more than half
/// of its final area, or its mean thickness 3V/A is below 1/1000 of its box diagonal.
bool looks_like_receiver(double capped_share, double mean_thickness, double diagonal);

/// Fills `asset`'s edges, face edges and shadow mesh from its positions and triangles
/// (the shadow geometry, float positions as stored), and `report`'s edge and shadow-mesh
/// counts: the last step of prepare_caster, which the caster cache runs afresh on the
/// geometry it stores (the tables are a pure function of it, and several times its size).
/// `mesh` names the mesh in errors; `allow_open` lets edges with one face through
/// (build_adjacency); without `shadow_mesh` the shadow mesh is left empty (its counts are
/// still reported).
void add_caster_tables(AssetMesh& asset, const std::string& mesh, bool allow_open,
                       CasterReport& report, bool shadow_mesh = true);

/// Runs a caster through repair, verification, adjacency and shadow-mesh building. The
/// checks run on the mesh as stored (float positions), the same ones `meshprep check`
/// runs, so build never writes a closed mesh that check would refuse. Throws
/// UnclosableMeshError naming the file, the mesh and the reason when it cannot be closed
/// (unless OnOpen::open), InputError when --strict or --no-repair finds a defect or when
/// self-intersections remain and were asked about. Warns (CasterReport::warnings) when
/// the mesh looks like a receiver (looks_like_receiver). Fills `report` as it goes.
///
/// A caster that cannot be closed into a solid goes as `options.on_open` says: under
/// OnOpen::slab (the default) its surface is thickened into a slab (oriented_sheet,
/// sheet_slab) that is checked as any caster is and casts without a shadow proxy; under
/// OnOpen::open it is written marked open, its faces of zero area dropped.
///
/// With `lod` (--shadow-lod), a closed caster's tables come from its shadow proxy
/// (simplify_inside), checked for closure, volume and self-intersections as the full mesh
/// is; the full mesh is kept as the asset's render mesh. A proxy that fails a check, or
/// that saves nothing, is dropped with a warning (the first case) and the caster is its
/// own shadow mesh.
AssetMesh prepare_caster(const std::string& name, const TriangleMesh& input,
                         const CasterOptions& options, CasterReport& report,
                         const LodTolerance* lod = nullptr);

}  // namespace wedge::meshprep
