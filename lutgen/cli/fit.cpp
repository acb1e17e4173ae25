// `lutgen fit --max-error E -o DIR`: the smallest table per parameterization that meets E;
// with --for ASSET.glb, only the tables the asset's lights need, and their manifest.
#include "lutgen/fit.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

#include "core/progress.h"
#include "core/sha256.h"
#include "lutgen/cli/commands.h"
#include "lutgen/fit_for_asset.h"
#include "lutgen/table_file.h"

namespace wedge::cli {

void add_fit_command(CLI::App& app) {
  struct Options {
    std::filesystem::path output = "out/fit", json;
    FitOptions fit;
    bool full_float = false;
    std::vector<std::string> ama_lights{"disk", "rect"};
    std::filesystem::path texture, for_asset;
  };
  auto options = std::make_shared<Options>();
  options->fit.verify.random_points = 200000;
  CLI::App* fit = app.add_subcommand(
      "fit", "bake the smallest table that meets --max-error, for each parameterization");
  fit->add_option("--max-error", options->fit.max_error,
                  "target max abs error (random and adversarial points)")
      ->required()
      ->check(finite_positive());
  fit->add_option("-o,--output", options->output, "output folder")
      ->capture_default_str()
      ->check(output_folder("--output"));
  fit->add_option("--json", options->json, "write the fit report as JSON")
      ->check(output_file({".json"}, "--json"));
  fit->add_flag("--float", options->full_float, "FLOAT texels instead of HALF");
  fit->add_option("--max-size", options->fit.max_sphere_size, "largest sphere3d N per axis")
      ->capture_default_str()
      ->check(CLI::Range(2, 512));
  fit->add_option("--max-ama-size", options->fit.max_ama_size, "largest ama4d N")
      ->capture_default_str()
      ->check(CLI::Range(2, 128));
  CLI::Option* ama_lights =
      fit->add_option("--ama-lights", options->ama_lights,
                      "light shapes of the ama4d candidates: disk, rect, textured")
          ->delimiter(',')
          ->capture_default_str();
  CLI::Option* texture_option =
      fit->add_option("--texture", options->texture,
                      "light texture (EXR or PNG) of the textured candidates; adds textured to "
                      "--ama-lights")
          ->check(input_file());
  fit->add_option("--for", options->for_asset,
                  "a meshprep shadow asset (.glb): only the tables its lights need (a sphere3d "
                  "table for sphere lights, an ama4d table per planar light shape and texture), "
                  "each the smallest that meets --max-error, and their manifest DIR/tables.json")
      ->check(input_file())
      ->excludes(ama_lights)
      ->excludes(texture_option);
  fit->add_option("--verify-points", options->fit.verify.random_points, "random points per trial")
      ->capture_default_str();
  fit->callback([options] {
    if (options->full_float) options->fit.storage = PixelStorage::full_float;
    if (!options->for_asset.empty()) {
      const ShadowAsset asset = read_shadow_asset(options->for_asset);
      std::vector<AssetTableFit> fits;
      {
        Progress progress("fit", asset_fit_candidates(asset));
        fits = fit_tables_for_asset(asset, options->fit, [&] { progress.advance(); });
      }
      const nlohmann::json manifest = write_asset_tables(
          fits, options->for_asset.filename().string(), options->fit, options->output);
      for (const auto& table : manifest["tables"])
        if (table["kind"] == "exact")
          std::printf("exact texels for %s: %s\n", table["lights"].dump().c_str(),
                      table["reason"].get<std::string>().c_str());
        else
          std::printf("%s for %s: %zu bytes, max error %.3e\n",
                      table["file"].get<std::string>().c_str(), table["lights"].dump().c_str(),
                      table["bytes"].get<size_t>(), table["maxAbsError"].get<double>());
      write_json_report(options->json, manifest);
      return;
    }
    std::vector<std::string> lights = options->ama_lights;
    if (!options->texture.empty() &&
        std::find(lights.begin(), lights.end(), "textured") == lights.end())
      lights.push_back("textured");
    std::optional<LightTexture> texture;
    if (!options->texture.empty()) texture = load_light_texture(options->texture);
    std::vector<std::unique_ptr<LightShape>> shapes;
    for (const std::string& light : lights)
      shapes.push_back(make_light_shape(light, texture ? &*texture : nullptr));
    std::vector<FitCandidate> candidates;
    const std::vector<std::string> names = sphere3d_parameterization_names();
    const std::vector<std::string> layouts = ama4d_layout_names();
    {
      Progress progress("fit", names.size() + layouts.size() * shapes.size());
      for (const std::string& name : names) {
        candidates.push_back(fit_sphere3d(sphere3d_parameterization(name), options->fit));
        progress.advance();
      }
      for (const auto& shape : shapes) {
        for (const std::string& layout : layouts) {
          candidates.push_back(fit_ama4d(*shape, ama4d_layout(layout), options->fit));
          progress.advance();
        }
      }
    }
    nlohmann::json report = {{"maxErrorTarget", options->fit.max_error},
                             {"candidates", nlohmann::json::array()}};
    // The smallest table that meets the target, per light shape.
    std::map<std::string, const FitCandidate*> smallest;
    for (const FitCandidate& c : candidates) {
      nlohmann::json entry = c.to_json();
      if (c.met) {
        const std::string stem = c.kind + "_" + c.param + "_" + c.light + "_" + c.dims;
        const std::filesystem::path file = options->output / (stem + ".exr");
        if (c.sphere) {
          measure_and_write(file, sphere3d_to_exr(*c.sphere), *c.sphere, nullptr,
                            options->fit.verify);
        } else {
          Ama4dTable table = *c.ama;
          if (texture && c.light == "textured") {
            table.texture_file = options->texture.filename().string();
            table.texture_sha256 = sha256_of_file(options->texture);
          }
          const auto shape = std::find_if(shapes.begin(), shapes.end(),
                                          [&](const auto& s) { return s->name() == c.light; });
          measure_and_write(file, ama4d_to_exr(table), table, shape->get(), options->fit.verify);
        }
        entry["file"] = file.string();
        const FitCandidate*& best = smallest[c.light];
        if (!best || c.bytes < best->bytes) best = &c;
      }
      std::printf("%-8s %-15s %-8s %s %-14s %10zu bytes  max error %.3e\n", c.kind.c_str(),
                  c.param.c_str(), c.light.c_str(), c.met ? "meets " : "misses", c.dims.c_str(),
                  c.bytes, c.report.max_error());
      report["candidates"].push_back(entry);
    }
    report["smallestPerLight"] = nlohmann::json::object();
    for (const auto& [light, c] : smallest) {
      const std::string name = c->kind + " " + c->param + " " + c->dims;
      report["smallestPerLight"][light] = name;
      std::printf("smallest for %s: %s (%zu bytes)\n", light.c_str(), name.c_str(), c->bytes);
    }
    // The sphere light's, the one every other tool uses.
    if (smallest.count("disk")) report["smallest"] = report["smallestPerLight"]["disk"];
    write_json_report(options->json, report);
    std::set<std::string> wanted(lights.begin(), lights.end());
    wanted.insert("disk");  // the sphere3d candidates' light
    if (smallest.size() < wanted.size())
      throw VerificationError("fit: no table meets max error " +
                              std::to_string(options->fit.max_error) + " for every light shape");
  });
}

}  // namespace wedge::cli
