#include "meshprep/caster.h"

#include "formats/errors.h"
#include "meshprep/adjacency.h"
#include "meshprep/shadow_mesh.h"

namespace wedge::meshprep {

namespace {

std::array<float, 3> to_float(const std::array<double, 3>& p) {
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

// x rounded to the nearest float. The volatile is load-bearing: Debian's GCC 12.2 at -O2
// and -O3 folds the round trip double -> float -> double over std::array elements into
// nothing (seen with -O2 on `p = {f[0], f[1], f[2]}` and with -O3 on a per-component
// loop), which left the stored floats and the geometry derived from them out of step.
double float_rounded(double x) {
  volatile float rounded = static_cast<float>(x);
  return rounded;
}

// The mesh as the asset stores it: float positions, and the doubles those floats are,
// so everything derived later (facing, loops, bounds) sees exactly the stored geometry.
TriangleMesh rounded_to_float(const TriangleMesh& mesh) {
  TriangleMesh rounded = mesh;
  for (auto& p : rounded.positions)
    for (double& c : p) c = float_rounded(c);
  return rounded;
}

}  // namespace

AssetMesh prepare_caster(const std::string& name, const TriangleMesh& input,
                         const CasterOptions& options, CasterReport& report) {
  const std::string mesh = "mesh '" + name + "'";
  report.name = name;
  report.triangles_in = input.triangles.size();
  TriangleMesh closed = input;
  if (options.repair) {
    RepairResult repaired = repair_mesh(input);
    report.repairs = repaired.report;
    if (options.strict && report.repairs.changed())
      throw InputError(mesh +
                       " needs repair, which --strict forbids: " + report.repairs.describe());
    closed = std::move(repaired.mesh);
  }
  report.check = check_closure(closed, options.check_self_intersections);
  const bool open = !report.check.closed || report.check.boundary_edges > 0;
  if (open && !options.allow_open) {
    if (report.repairs.holes_unfilled > 0)
      throw InputError(mesh + ": " + std::to_string(report.repairs.holes_unfilled) +
                       " boundary loops could not be filled");
    throw InputError(mesh + ": not closed (" + std::to_string(report.check.boundary_edges) +
                     " border edges" +
                     (options.repair ? " remain after repair)" : "; --no-repair)"));
  }
  if (!report.check.polygon_mesh) throw InputError(mesh + ": not a 2-manifold after repair");
  if (report.check.self_intersections > 0)
    throw InputError(mesh + ": self-intersections remain in " +
                     std::to_string(report.check.self_intersections) + " face pairs");
  if (!open && !report.check.bounds_volume)
    throw InputError(mesh + ": does not bound a volume (inconsistent or inward orientation)");
  if (open)
    report.warnings.push_back(mesh + " is open (" + std::to_string(report.check.boundary_edges) +
                              " border edges); written with --allow-open");

  const TriangleMesh stored = rounded_to_float(closed);
  const Adjacency adjacency = build_adjacency(stored, mesh, options.allow_open);
  AssetMesh asset;
  asset.name = name;
  asset.closed = !open;
  for (const auto& p : stored.positions) {
    asset.positions.push_back(to_float(p));
    asset.bounds.add(p);
  }
  asset.triangles = stored.triangles;
  asset.edges = adjacency.edges;
  asset.face_edges = adjacency.face_edges;
  asset.shadow = build_shadow_mesh(stored, adjacency);
  report.shadow_triangles = asset.shadow.indices.size() / 3;
  report.shadow_vertices = asset.shadow.positions.size();
  report.edges = asset.edges.size();
  return asset;
}

}  // namespace wedge::meshprep
