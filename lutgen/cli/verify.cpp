// `lutgen verify FILE`: read a table back and check it against the closed form.
#include <iostream>

#include "lutgen/cli/commands.h"
#include "lutgen/table_file.h"

namespace wedge::cli {

void add_verify_command(CLI::App& app) {
  struct Options {
    std::filesystem::path file, json;
    std::optional<std::filesystem::path> texture;
    double max_error = -1;
    size_t points = 400000;
    std::uint64_t seed = 20031;
    int subtexel_bits = 8;
  };
  auto options = std::make_shared<Options>();
  CLI::App* verify =
      app.add_subcommand("verify", "check a table against the closed form, sampling as a GPU does");
  verify->add_option("file", options->file, "table EXR")->required()->check(input_file());
  verify->add_option("--json", options->json, "write the report as JSON")
      ->check(output_file({".json"}, "--json"));
  verify
      ->add_option("--max-error", options->max_error,
                   "exit 3 when the max error (random and adversarial points) exceeds this")
      ->check(finite_non_negative());
  verify->add_option("--points", options->points, "random points")->capture_default_str();
  verify->add_option("--seed", options->seed, "random seed")->capture_default_str();
  verify->add_option("--texture", options->texture, "texture of a textured ama4d table")
      ->check(input_file());
  verify
      ->add_option("--subtexel-bits", options->subtexel_bits,
                   "fractional bits of texel position in filtering, as the GPU (0: exact)")
      ->capture_default_str()
      ->check(CLI::Range(0, 24));
  verify->callback([options] {
    LoadedTable loaded = load_table(options->file);
    std::visit([&](auto& table) { table.subtexel_bits = options->subtexel_bits; }, loaded.table);
    VerifyOptions verify_options;
    verify_options.random_points = options->points;
    verify_options.seed = options->seed;
    const VerifyReport report = verify_loaded(loaded, verify_options, options->texture);
    std::cout << options->file.string() << ": " << report.to_text();
    nlohmann::json json = report.to_json();
    json["file"] = options->file.string();
    json["headerMaxAbsError"] = loaded.image.attributes.max_abs_error;
    json["headerRmsError"] = loaded.image.attributes.rms_error;
    const bool gated = options->max_error >= 0;
    const bool pass = !gated || report.max_error() <= options->max_error;
    if (gated) {
      json["maxErrorLimit"] = options->max_error;
      json["pass"] = pass;
      std::cout << (pass ? "PASS" : "FAIL") << ": max error " << report.max_error()
                << (pass ? " <= " : " > ") << options->max_error << "\n";
    }
    write_json_report(options->json, json);
    if (!pass)
      throw VerificationError(options->file.string() + ": max error " +
                              std::to_string(report.max_error()) + " > " +
                              std::to_string(options->max_error));
  });
}

}  // namespace wedge::cli
