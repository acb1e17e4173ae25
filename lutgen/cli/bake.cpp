// `lutgen bake`: one table of a given kind, verified in memory, written atomically.
#include <iostream>
#include <memory>

#include "core/errors.h"
#include "core/sha256.h"
#include "lutgen/cli/commands.h"
#include "lutgen/table_file.h"

namespace wedge::cli {

namespace {

struct BakeOptions {
  std::filesystem::path output;
  std::filesystem::path json;
  bool full_float = false;
  bool verbose = false;
  size_t verify_points = 200000;
};

void add_common(CLI::App* command, BakeOptions& options) {
  command->add_option("-o,--output", options.output, "output EXR file")
      ->required()
      ->check(output_file({".exr"}, "--output"));
  command->add_flag("--float", options.full_float, "store FLOAT texels instead of HALF");
  command->add_option("--json", options.json, "write the measured accuracy as a JSON report")
      ->check(output_file({".json"}, "--json"));
  command
      ->add_option("--verify-points", options.verify_points,
                   "random points for the accuracy recorded in the header")
      ->capture_default_str();
  command->add_flag("-v,--verbose", options.verbose, "print the verification report");
}

void finish(const BakeOptions& options, const VerifyReport& report) {
  if (options.verbose) std::cerr << report.to_text();
  std::printf("%s: %s %s, max error %.3e, rms %.3e\n", options.output.c_str(), report.kind.c_str(),
              report.dims.c_str(), report.max_error(), report.random.rms);
  nlohmann::json json = report.to_json();
  json["file"] = options.output.string();
  write_json_report(options.json, json);
}

PixelStorage storage_of(const BakeOptions& options) {
  return options.full_float ? PixelStorage::full_float : PixelStorage::half;
}

VerifyOptions verify_options(const BakeOptions& options) {
  VerifyOptions verify;
  verify.random_points = options.verify_points;
  return verify;
}

}  // namespace

void add_bake_command(CLI::App& app) {
  CLI::App* bake = app.add_subcommand("bake", "bake a coverage table into an EXR file");
  bake->require_subcommand(1);

  auto sphere_options = std::make_shared<BakeOptions>();
  auto param = std::make_shared<std::string>("angle-sorted");
  auto dims = std::make_shared<std::vector<int>>(std::vector<int>{32});
  CLI::App* sphere = bake->add_subcommand("sphere3d", "the thesis's two 3D sphere-light tables");
  add_common(sphere, *sphere_options);
  sphere->add_option("--param", *param, "parameterization: thesis, angle or angle-sorted")
      ->capture_default_str();
  sphere->add_option("-n,--size", *dims, "texels per axis: N, or N0 N1 N2")
      ->expected(1, 3)
      ->check(CLI::Range(2, 1024));
  sphere->callback([=] {
    if (dims->size() == 2) throw UsageError("--size takes one value (N) or three (N0 N1 N2)");
    const Sphere3dDims size = dims->size() == 1 ? Sphere3dDims{(*dims)[0], (*dims)[0], (*dims)[0]}
                                                : Sphere3dDims{(*dims)[0], (*dims)[1], (*dims)[2]};
    const Sphere3dTable table =
        bake_sphere3d(sphere3d_parameterization(*param), size, storage_of(*sphere_options));
    finish(*sphere_options, measure_and_write(sphere_options->output, sphere3d_to_exr(table), table,
                                              nullptr, verify_options(*sphere_options)));
  });

  auto ama_options = std::make_shared<BakeOptions>();
  auto light = std::make_shared<std::string>("disk");
  auto texture_file = std::make_shared<std::filesystem::path>();
  auto ama_size = std::make_shared<int>(32);
  auto layout = std::make_shared<std::string>("sector-triangle");
  CLI::App* ama = bake->add_subcommand("ama4d", "the Akenine-Moeller/Assarsson 4D table");
  add_common(ama, *ama_options);
  ama->add_option("--param", *layout,
                  "parameterization: endpoints (AAM03's layout) or sector-triangle")
      ->capture_default_str();
  ama->add_option("--light", *light, "light shape: disk, rect or textured")->capture_default_str();
  ama->add_option("--texture", *texture_file, "light texture (EXR or PNG) for --light textured")
      ->check(input_file());
  ama->add_option("-n,--size", *ama_size, "texels per axis N; the atlas is N*N square")
      ->capture_default_str()
      ->check(CLI::Range(2, 128));
  ama->callback([=] {
    if (*light == "textured" && texture_file->empty()) {
      throw UsageError("bake ama4d --light textured needs --texture IMG");
    }
    if (*light != "textured" && !texture_file->empty()) {
      throw UsageError("--texture goes with --light textured only");
    }
    const Ama4dLayout chosen_layout = ama4d_layout(*layout);
    std::optional<LightTexture> texture;
    if (!texture_file->empty()) texture = load_light_texture(*texture_file);
    const std::unique_ptr<LightShape> shape =
        make_light_shape(*light, texture ? &*texture : nullptr);
    Ama4dTable table = bake_ama4d(*shape, *ama_size, storage_of(*ama_options), chosen_layout);
    if (texture) {
      table.texture_file = texture_file->filename().string();
      table.texture_sha256 = sha256_of_file(*texture_file);
    }
    finish(*ama_options, measure_and_write(ama_options->output, ama4d_to_exr(table), table,
                                           shape.get(), verify_options(*ama_options)));
  });

  auto cube_options = std::make_shared<BakeOptions>();
  auto cube_size = std::make_shared<int>(64);
  CLI::App* cube = bake->add_subcommand("atan2cube", "the atan2 cube map of the AMA shader");
  add_common(cube, *cube_options);
  cube->add_option("-n,--size", *cube_size, "face size N (texels)")
      ->capture_default_str()
      ->check(CLI::Range(2, 4096));
  cube->callback([=] {
    const Atan2Cube table = bake_atan2cube(*cube_size, storage_of(*cube_options));
    finish(*cube_options, measure_and_write(cube_options->output, atan2cube_to_exr(table), table,
                                            nullptr, verify_options(*cube_options)));
  });
}

}  // namespace wedge::cli
