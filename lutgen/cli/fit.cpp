// `lutgen fit --max-error E -o DIR`: the smallest table per parameterization that meets E.
#include "lutgen/fit.h"

#include <iostream>

#include "core/progress.h"
#include "lutgen/cli/commands.h"
#include "lutgen/table_file.h"

namespace wedge::cli {

void add_fit_command(CLI::App& app) {
  struct Options {
    std::filesystem::path output = "out/fit", json;
    FitOptions fit;
    bool full_float = false;
    bool with_ama = true;
  };
  auto options = std::make_shared<Options>();
  options->fit.verify.random_points = 200000;
  CLI::App* fit = app.add_subcommand(
      "fit", "bake the smallest table that meets --max-error, for each parameterization");
  fit->add_option("--max-error", options->fit.max_error,
                  "target max abs error (random and adversarial points)")
      ->required()
      ->check(CLI::PositiveNumber);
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
  fit->add_option("--verify-points", options->fit.verify.random_points, "random points per trial")
      ->capture_default_str();
  fit->callback([options] {
    if (options->full_float) options->fit.storage = PixelStorage::full_float;
    std::vector<FitCandidate> candidates;
    const std::vector<std::string> names = sphere3d_parameterization_names();
    {
      Progress progress("fit", names.size() + 1);
      for (const std::string& name : names) {
        candidates.push_back(fit_sphere3d(sphere3d_parameterization(name), options->fit));
        progress.advance();
      }
      candidates.push_back(fit_ama4d_disk(options->fit));
    }
    nlohmann::json report = {{"maxErrorTarget", options->fit.max_error},
                             {"candidates", nlohmann::json::array()}};
    const FitCandidate* smallest = nullptr;
    for (const FitCandidate& c : candidates) {
      nlohmann::json entry = c.to_json();
      if (c.met) {
        const std::string stem = c.kind + "_" + c.param + "_" + c.dims;
        const std::filesystem::path file = options->output / (stem + ".exr");
        if (c.sphere) {
          measure_and_write(file, sphere3d_to_exr(*c.sphere), *c.sphere, nullptr,
                            options->fit.verify);
        } else {
          const DiskLight disk;
          measure_and_write(file, ama4d_to_exr(*c.ama), *c.ama, &disk, options->fit.verify);
        }
        entry["file"] = file.string();
        if (!smallest || c.bytes < smallest->bytes) smallest = &c;
      }
      std::printf("%-8s %-13s %s %-14s %10zu bytes  max error %.3e\n", c.kind.c_str(),
                  c.param.c_str(), c.met ? "meets " : "misses", c.dims.c_str(), c.bytes,
                  c.report.max_error());
      report["candidates"].push_back(entry);
    }
    if (smallest) {
      report["smallest"] = smallest->kind + " " + smallest->param + " " + smallest->dims;
      std::printf("smallest: %s %s %s (%zu bytes)\n", smallest->kind.c_str(),
                  smallest->param.c_str(), smallest->dims.c_str(), smallest->bytes);
    } else {
      std::printf("no table meets max error %g\n", options->fit.max_error);
    }
    write_json_report(options->json, report);
    if (!smallest)
      throw VerificationError("fit: no table meets max error " +
                              std::to_string(options->fit.max_error));
  });
}

}  // namespace wedge::cli
