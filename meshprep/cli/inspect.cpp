// `meshprep info ASSET` and `meshprep check ASSET`.
#include <cstdio>
#include <iostream>

#include "core/errors.h"
#include "core/json_report.h"
#include "meshprep/asset_check.h"
#include "meshprep/cli/commands.h"
#include "meshprep/report.h"

namespace wedge::meshprep::cli {

namespace {

struct InspectCommand {
  std::filesystem::path asset, json;
};

void info(const InspectCommand& command) {
  const ShadowAsset asset = read_shadow_asset(command.asset);
  const nlohmann::json report = asset_info_json(asset);
  std::printf("%s: %s, WEDGE_shadow_asset version %d\n", command.asset.string().c_str(),
              asset.generator.c_str(), asset.version);
  for (const AssetMesh& m : asset.meshes) {
    std::printf(
        "  mesh %-24s %8zu triangles, %8zu edges, %8zu shadow triangles, %s, tree node %u\n",
        m.name.c_str(), m.triangles.size(), m.edges.size(), m.shadow.indices.size() / 3,
        m.closed ? "closed" : "open", m.tree_node);
    if (m.lod)
      std::printf("    shadow proxy of its %zu-triangle render mesh, tolerance %.3g to %.3g m\n",
                  m.lod->render_triangles.size(), m.lod->min_tolerance, m.lod->max_tolerance);
  }
  for (const AssetReceiver& r : asset.receivers)
    std::printf("  receiver %-20s %8zu triangles, casts no shadow\n", r.name.c_str(),
                r.triangles.size());
  for (const AssetLight& l : asset.lights) {
    if (l.shape != AssetLightShape::rect) {
      std::printf("  light %-23s at (%g, %g, %g), radius %g m, range %g m\n", l.name.c_str(),
                  l.position[0], l.position[1], l.position[2], l.radius, l.range);
      continue;
    }
    const std::array<double, 3> emits = emission_direction(l);
    std::printf(
        "  light %-23s at (%g, %g, %g), rectangle %g x %g m along u (%g, %g, %g) and "
        "v (%g, %g, %g), emits towards (%g, %g, %g), range %g m\n",
        l.name.c_str(), l.position[0], l.position[1], l.position[2], 2 * l.half_size[0],
        2 * l.half_size[1], l.axis_u[0], l.axis_u[1], l.axis_u[2], l.axis_v[0], l.axis_v[1],
        l.axis_v[2], emits[0], emits[1], emits[2], l.range);
    if (!l.texture.png.empty())
      std::printf("    texture %s, %zu bytes, SHA-256 %s\n", l.texture.file_name.c_str(),
                  l.texture.png.size(), l.texture.sha256.c_str());
  }
  for (const AssetLoops& t : asset.loops) {
    std::printf("  loops %s / %s: %zu loops, %zu edges\n", asset.lights[t.light].name.c_str(),
                asset.meshes[t.mesh].name.c_str(), t.flags.size(), t.edges.size());
  }
  std::printf("  scene tree: depth %u, leaf %g m\n", asset.tree.depth, asset.tree.leaf_size);
  write_json_report(command.json, report);
}

void check(const InspectCommand& command) {
  const ShadowAsset asset = read_shadow_asset(command.asset);
  const AssetCheck result = check_asset(asset);
  for (const std::string& failure : result.failures)
    std::fprintf(stderr, "meshprep: check failed: %s: %s\n", command.asset.string().c_str(),
                 failure.c_str());
  std::printf("%s: %zu meshes, %zu edge quads, %zu loop tables checked: %s\n",
              command.asset.string().c_str(), result.meshes, result.quads, result.loop_tables,
              result.failures.empty() ? "ok" : "FAILED");
  write_json_report(command.json, {{"asset", command.asset.string()},
                                   {"meshes", result.meshes},
                                   {"quads", result.quads},
                                   {"loopTables", result.loop_tables},
                                   {"failures", result.failures},
                                   {"ok", result.failures.empty()}});
  if (!result.failures.empty())
    throw VerificationError(command.asset.string() + ": " + std::to_string(result.failures.size()) +
                            " checks failed");
}

void add_inspect(CLI::App& app, const char* name, const char* description,
                 void (*action)(const InspectCommand&)) {
  auto command = std::make_shared<InspectCommand>();
  CLI::App* sub = app.add_subcommand(name, description);
  sub->add_option("asset", command->asset, "a shadow asset (.glb)")
      ->required()
      ->check(input_file());
  sub->add_option("--json", command->json, "write the report as JSON")
      ->check(output_file({".json"}, "--json"));
  sub->callback([command, action] { action(*command); });
}

}  // namespace

void add_info_command(CLI::App& app) { add_inspect(app, "info", "describe a shadow asset", &info); }
void add_check_command(CLI::App& app) {
  add_inspect(app, "check", "re-derive every table of an asset and compare (exit 3 on a mismatch)",
              &check);
}

}  // namespace wedge::meshprep::cli
