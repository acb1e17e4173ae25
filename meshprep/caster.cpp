#include "meshprep/caster.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "core/file_io.h"
#include "formats/adjacency.h"
#include "formats/shadow_mesh.h"
#include "meshprep/detail/float_rounding.h"
#include "meshprep/detail/sheet_slab.h"
#include "meshprep/detail/solid_orientation.h"
#include "meshprep/detail/surface_check.h"
#include "meshprep/shadow_lod.h"

namespace wedge::meshprep {

namespace {

std::array<float, 3> to_float(const std::array<double, 3>& p) {
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

// The mesh as the asset stores it: float positions, and the doubles those floats are,
// so everything derived later (facing, loops, bounds) sees exactly the stored geometry.
TriangleMesh rounded_to_float(TriangleMesh mesh) {
  for (auto& p : mesh.positions)
    for (double& c : p) c = float_rounded(c);
  return mesh;
}

double diagonal(const Aabb& box) {
  double sum = 0;
  for (int a = 0; a < 3; ++a) sum += (box.max[a] - box.min[a]) * (box.max[a] - box.min[a]);
  return std::sqrt(sum);
}

// `mesh` without its faces `drop` (sorted), and without the vertices only they used; the
// other vertices and faces keep their order.
TriangleMesh without_faces(const TriangleMesh& mesh, const std::vector<std::uint32_t>& drop) {
  std::vector<bool> dropped(mesh.triangles.size(), false);
  for (std::uint32_t f : drop) dropped[f] = true;
  constexpr std::uint32_t kUnused = ~std::uint32_t{0};
  std::vector<std::uint32_t> index(mesh.positions.size(), kUnused);
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    if (!dropped[f])
      for (std::uint32_t v : mesh.triangles[f]) index[v] = 0;
  TriangleMesh kept;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    if (index[v] == kUnused) continue;
    index[v] = static_cast<std::uint32_t>(kept.positions.size());
    kept.positions.push_back(mesh.positions[v]);
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    if (!dropped[f])
      kept.triangles.push_back(
          {index[mesh.triangles[f][0]], index[mesh.triangles[f][1]], index[mesh.triangles[f][2]]});
  return kept;
}

// Shells sealed inside another shell of the caster cast nothing the outer one does not
// (enclosed_shell_faces): their wedges would only cost. They go before any table is made;
// the check describes what is left.
// `orientation` is the stored mesh's analysis, from its closure check.
void drop_enclosed_shells(TriangleMesh& stored, const SolidOrientation& orientation,
                          const CasterOptions& options, CasterReport& report) {
  if (report.check.components < 2) return;
  size_t shells = 0;
  const std::vector<std::uint32_t> faces = enclosed_shell_faces(stored, orientation, shells);
  if (shells == 0) return;
  stored = without_faces(stored, faces);
  report.enclosed_shells = shells;
  report.enclosed_triangles = faces.size();
  report.check = check_closure(stored, options.check_self_intersections);
}

// "mesh 'name': STAGE", the label of a caster's stage on the progress line: `mesh` without
// the input file that starts it ("scene.glb: mesh 'name'").
std::string progress_stage(const std::string& mesh, const char* stage) {
  const size_t at = mesh.rfind(": mesh '");
  return (at == std::string::npos ? mesh : mesh.substr(at + 2)) + ": " + stage;
}

// How to mark a mesh as casting no shadow, in the terms of its input's format: only glTF
// carries extras; an OBJ, PLY, OFF, STL or Draco file has no place for the flag.
std::string receiver_advice(const std::string& source) {
  const std::string extension = lowercase_extension(source);
  if (extension == ".gltf" || extension == ".glb")
    return "set extras.castShadows false on it if it should cast no shadow";
  return "if it should cast no shadow, export the scene as glTF with extras.castShadows false "
         "on it (" +
         extension +
         " files cannot mark a mesh), or build it apart from the "
         "casters";
}

}  // namespace

bool looks_like_receiver(double capped_share, double mean_thickness, double diagonal) {
  return capped_share > 0.5 || mean_thickness < 1e-3 * diagonal;
}

namespace {

// Why `proxy` cannot stand in for the caster in the tables, or "" when it can: the checks
// the full mesh passed (simplify_inside has ruled out crossing faces).
std::string proxy_defect(const TriangleMesh& proxy) {
  const ClosureCheck check = check_closure(proxy, false);
  if (!check.closed || check.boundary_edges > 0 || !check.polygon_mesh)
    return "it is not a closed 2-manifold";
  if (!check.bounds_volume) return "it does not bound a volume";
  if (zero_area_face_count(rounded_to_float(proxy)) > 0)
    return "some of its faces have zero area as stored";
  return "";
}

// The shadow proxy of `full` when --shadow-lod gives one that saves triangles and passes
// every check; otherwise `full` itself, with a warning for a proxy that failed.
TriangleMesh shadow_geometry(const TriangleMesh& full, const LodTolerance& lod,
                             const std::string& mesh, CasterReport& report) {
  StageTimer timer(report.times.shadow_lod, progress_stage(mesh, "shadow lod"));
  ShadowProxy proxy = simplify_inside(full, lod);
  report.lod_min_tolerance = proxy.min_tolerance;
  report.lod_max_tolerance = proxy.max_tolerance;
  report.lod_self_shadowed = proxy.self_shadowed;
  report.lod_rounds = static_cast<size_t>(proxy.rounds);
  report.times.lod_rays += proxy.rays_seconds;
  report.times.lod_collapses += proxy.collapse_seconds;
  report.times.lod_checks += proxy.check_seconds;
  if (proxy.mesh.triangles.size() >= full.triangles.size()) return full;
  const std::string defect = proxy_defect(proxy.mesh);
  if (!defect.empty()) {
    report.warnings.push_back(mesh + ": its shadow proxy was dropped (" + defect +
                              "); the full mesh casts its shadows");
    return full;
  }
  report.proxy_triangles = proxy.mesh.triangles.size();
  return std::move(proxy.mesh);
}

}  // namespace

void add_caster_tables(AssetMesh& asset, const std::string& mesh, bool allow_open,
                       CasterReport& report, bool shadow_mesh) {
  TriangleMesh caster;
  caster.positions.reserve(asset.positions.size());
  for (const auto& p : asset.positions) caster.positions.push_back({p[0], p[1], p[2]});
  caster.triangles = asset.triangles;
  Adjacency adjacency;
  {
    StageTimer timer(report.times.adjacency, progress_stage(mesh, "adjacency"));
    adjacency = build_adjacency(caster, mesh, allow_open);
  }
  if (shadow_mesh) {
    StageTimer timer(report.times.shadow_mesh, progress_stage(mesh, "shadow mesh"));
    asset.shadow = build_shadow_mesh(caster, adjacency);
  }
  asset.edges = std::move(adjacency.edges);
  asset.face_edges = std::move(adjacency.face_edges);
  // A face's own triangle, and two per edge with two faces (build_shadow_mesh).
  const auto quads = static_cast<size_t>(std::count_if(
      asset.edges.begin(), asset.edges.end(), [](const EdgeRecord& e) { return e.f1 != kNoFace; }));
  report.shadow_triangles = asset.triangles.size() + 2 * quads;
  report.shadow_vertices = 3 * asset.triangles.size();
  report.edges = asset.edges.size();
}

namespace {

// What a caster's surface is prepared as: the solid it bounds, or the slab that stands
// for an open sheet (sheet_slab.h), which is thin by construction and takes no proxy.
enum class Surface { solid, slab };

// prepare_caster for a surface taken as `surface`; `mesh` names it in messages.
AssetMesh prepare_surface(const std::string& name, const std::string& mesh,
                          const TriangleMesh& input, const CasterOptions& options,
                          CasterReport& report, const LodTolerance* lod, Surface surface) {
  report.name = name;
  report.triangles_in = input.triangles.size();
  const bool allow_open = options.on_open == OnOpen::open;
  // Nothing to repair or orient: CGAL's repair would be handed no geometry at all.
  if (std::all_of(input.triangles.begin(), input.triangles.end(),
                  [&](const auto& t) { return zero_area(input, t); }))
    throw UnclosableMeshError(mesh + ": all " + std::to_string(input.triangles.size()) +
                              " faces have zero area; nothing to close");
  TriangleMesh closed;
  if (options.repair) {
    StageTimer timer(report.times.repair, progress_stage(mesh, "repair"));
    RepairResult repaired = repair_mesh(input);
    report.repairs = repaired.report;
    if (options.strict && report.repairs.changed())
      throw InputError(mesh +
                       " needs repair, which --strict forbids: " + report.repairs.describe());
    closed = std::move(repaired.mesh);
  } else {
    closed = input;
  }
  // Everything below sees the mesh exactly as the asset stores it. Rounding to floats can
  // flatten a sliver to zero area: such a face has no normal, so its edges' extrusion is
  // undefined, and it goes before anything is stored.
  TriangleMesh stored = rounded_to_float(std::move(closed));
  if (const size_t flattened = zero_area_face_count(stored)) {
    const std::string faces =
        std::to_string(flattened) + " faces have zero area as stored in floats";
    if (!options.repair) throw UnclosableMeshError(mesh + ": " + faces + " (--no-repair)");
    if (options.strict) throw InputError(mesh + " needs repair, which --strict forbids: " + faces);
    const size_t removed = remove_zero_area_faces(stored);
    report.repairs.degenerate_faces_removed += removed;
    stored = rounded_to_float(std::move(stored));
    const size_t left = zero_area_face_count(stored);
    if (left > 0 && !allow_open)
      throw UnclosableMeshError(mesh + ": " + faces + ", and repair could not remove " +
                                (left == flattened ? "them" : std::to_string(left) + " of them"));
    // Marked open, a face that is a line goes: it casts nothing, and leaves a border.
    if (left > 0) {
      std::erase_if(stored.triangles, [&](const auto& t) { return zero_area(stored, t); });
      report.repairs.degenerate_faces_removed += left;
    }
  }
  SolidOrientation orientation;  // the closure check's analysis of the stored mesh
  {
    StageTimer timer(report.times.closure, progress_stage(mesh, "closure"));
    report.check = check_closure(stored, options.check_self_intersections, &orientation);
    // Repair oriented the parts in doubles; a part that touches another's surface (a
    // pane in its frame's groove) can change its nesting when the floats move it across
    // by a rounding step. The stored mesh is what must bound a volume: orient it again.
    if (options.repair && report.check.closed && report.check.boundary_edges == 0 &&
        !report.check.bounds_volume) {
      if (const size_t flipped = orient_outward(stored)) {
        report.repairs.faces_flipped_outward += flipped;
        report.check = check_closure(stored, options.check_self_intersections, &orientation);
      }
    }
  }
  const bool open = !report.check.closed || report.check.boundary_edges > 0 ||
                    (allow_open && !report.check.bounds_volume);
  if (open && !allow_open) {
    if (report.repairs.holes_unfilled > 0)
      throw UnclosableMeshError(mesh + ": " + std::to_string(report.repairs.holes_unfilled) +
                                " boundary loops could not be filled");
    throw UnclosableMeshError(mesh + ": not closed (" +
                              std::to_string(report.check.boundary_edges) + " border edges" +
                              (options.repair ? " remain after repair)" : "; --no-repair)"));
  }
  if (!report.check.polygon_mesh)
    throw UnclosableMeshError(mesh + ": not a 2-manifold after repair");
  if (report.check.self_intersections > 0)
    throw InputError(mesh + ": self-intersections remain in " +
                     std::to_string(report.check.self_intersections) + " face pairs");
  if (!open && !report.check.bounds_volume)
    throw UnclosableMeshError(
        mesh +
        ": does not bound a volume as stored (a component encloses no volume, or "
        "the wrong sign of it for its nesting)");
  if (open)
    report.warnings.push_back(
        mesh +
        (!report.check.closed || report.check.boundary_edges > 0
             ? " is open (" + std::to_string(report.check.boundary_edges) + " border edges)"
             : " bounds no volume as stored") +
        "; written marked open (--on-open open)");

  if (!open && surface == Surface::solid)
    drop_enclosed_shells(stored, orientation, options, report);

  AssetMesh asset;
  asset.name = name;
  asset.closed = !open;
  for (const auto& p : stored.positions) {
    asset.positions.push_back(to_float(p));
    asset.bounds.add(p);
  }
  if (!open && !report.check.nesting_tested) {
    report.warnings.push_back(mesh + ": its " + std::to_string(report.check.components) +
                              " parts overlap too much for the nesting test's budget (" +
                              std::to_string(static_cast<int>(kNestingBudgetPerTriangle)) +
                              " triangle visits per triangle), so each part is oriented by its own "
                              "volume and cavities are not told "
                              "from solids");
  }
  if (!open && report.check.area > 0) {
    report.capped_share = std::min(1.0, report.repairs.hole_area_added / report.check.area);
    report.mean_thickness = 3 * report.check.volume / report.check.area;
    if (surface == Surface::slab) {
      // Thin by construction: prepare_caster names it.
    } else if (looks_like_receiver(report.capped_share, report.mean_thickness,
                                   diagonal(asset.bounds))) {
      char figures[160];
      std::snprintf(figures, sizeof figures,
                    "repair capped %.0f%% of its area and it is %.3g m thick on average",
                    100 * report.capped_share, report.mean_thickness / 1.5);
      report.warnings.push_back(mesh + " looks like a receiver, not a solid (" + figures + "); " +
                                receiver_advice(options.source));
    } else if (report.check.flat_components > 0) {
      report.warnings.push_back(mesh + ": " + std::to_string(report.check.flat_components) +
                                " of its " + std::to_string(report.check.components) +
                                " parts enclose no volume (sheets closed into slabs); they "
                                "cast shadows as if solid");
    }
  }
  // The tables belong to the shadow geometry: the proxy when --shadow-lod gives one.
  const TriangleMesh shadow = lod && !open && surface == Surface::solid
                                  ? shadow_geometry(stored, *lod, mesh, report)
                                  : TriangleMesh{};
  const bool proxied = report.proxy_triangles > 0;
  const TriangleMesh& caster = proxied ? shadow : stored;
  if (proxied) {
    AssetShadowLod& kept = asset.lod.emplace();
    kept.render_positions = std::move(asset.positions);
    kept.render_triangles = stored.triangles;
    kept.min_tolerance = report.lod_min_tolerance;
    kept.max_tolerance = report.lod_max_tolerance;
    asset.positions.clear();
    asset.bounds = Aabb{};
    for (const auto& p : caster.positions) {
      asset.positions.push_back(to_float(p));
      asset.bounds.add(p);
    }
  }
  asset.triangles = caster.triangles;
  add_caster_tables(asset, mesh, allow_open, report, options.shadow_mesh);
  return asset;
}

// `error`'s message without the "FILE: mesh 'NAME': " that starts it.
std::string reason_of(const std::string& message, const std::string& mesh) {
  return message.rfind(mesh + ": ", 0) == 0 ? message.substr(mesh.size() + 2) : message;
}

}  // namespace

AssetMesh prepare_caster(const std::string& name, const TriangleMesh& input,
                         const CasterOptions& options, CasterReport& report,
                         const LodTolerance* lod) {
  const std::string mesh =
      (options.source.empty() ? "" : options.source + ": ") + "mesh '" + name + "'";
  try {
    return prepare_surface(name, mesh, input, options, report, lod, Surface::solid);
  } catch (const UnclosableMeshError& error) {
    // A slab is a repair: --strict and --no-repair refuse it as they refuse any.
    if (options.on_open != OnOpen::slab || options.strict || !options.repair) throw;
    const std::string why = reason_of(error.what(), mesh);
    const TriangleMesh sheet = oriented_sheet(input);
    if (sheet.triangles.empty())
      throw UnclosableMeshError(mesh + ": " + why + "; nothing with area is left to cast");
    const double thickness = sheet_slab_thickness(sheet);
    CasterOptions as_solid = options;
    as_solid.on_open = OnOpen::fail;
    CasterReport slab_report;
    AssetMesh asset;
    try {
      asset = prepare_surface(name, mesh, sheet_slab(sheet, thickness), as_solid, slab_report,
                              nullptr, Surface::slab);
    } catch (const UnclosableMeshError& slab_error) {
      throw UnclosableMeshError(mesh + ": " + why + "; nor does its surface close as a slab (" +
                                reason_of(slab_error.what(), mesh) + ")");
    }
    char figures[96];
    std::snprintf(figures, sizeof figures, "%.3g mm", 1000 * thickness);
    slab_report.triangles_in = input.triangles.size();
    slab_report.warnings.insert(
        slab_report.warnings.begin(),
        mesh + " is not a solid (" + why + "): it casts two-sided as drawn, thickened into a " +
            figures + " slab (--on-open fail refuses it, --on-open skip keeps it as a receiver)");
    report = std::move(slab_report);
    return asset;
  }
}

}  // namespace wedge::meshprep
