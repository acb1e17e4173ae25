// `lutgen chart -o DIR`: speed-against-accuracy plots with their CSV data.
#include "lutgen/chart.h"

#include <iostream>

#include "lutgen/cli/commands.h"

namespace wedge::cli {

void add_chart_command(CLI::App& app) {
  struct Options {
    ChartOptions chart;
    std::filesystem::path json;
    std::filesystem::path texture;
  };
  auto options = std::make_shared<Options>();
  CLI::App* chart = app.add_subcommand("chart", "plot error against table bytes and against cost");
  chart->add_option("-o,--output", options->chart.output, "output folder")
      ->capture_default_str()
      ->check(output_folder("--output"));
  chart->add_option("--json", options->json, "write an index of the charts as JSON")
      ->check(output_file({".json"}, "--json"));
  chart->add_option("--verify-points", options->chart.verify_points, "random points per table")
      ->capture_default_str();
  chart->add_option("--strata", options->chart.strata, "ground-truth samples per axis")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  chart
      ->add_option("--texture", options->texture,
                   "light texture (EXR or PNG): adds the textured ama4d series")
      ->check(input_file());
  chart->callback([options] {
    if (!options->texture.empty()) options->chart.texture = load_light_texture(options->texture);
    const nlohmann::json index = write_charts(options->chart);
    for (const auto& entry : index) std::cout << entry["png"].get<std::string>() << "\n";
    write_json_report(options->json, index);
  });
}

}  // namespace wedge::cli
