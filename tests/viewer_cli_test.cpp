// End-to-end: wedgeview --headless on the bundled scene's asset: dumps, screenshot, JSON
// report, comparison against its own reference dump, and the exit codes for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "cli_runner.h"
#include "formats/image_files.h"
#include "formats/shadow_asset.h"

namespace wedge::viewer {
namespace {

namespace fs = std::filesystem;

const testing::CliRunner kMeshprep(WEDGE_MESHPREP_PATH, "wedge_viewer_cli");
const testing::CliRunner kWedgeview(WEDGE_WEDGEVIEW_PATH, "wedge_viewer_cli");
const testing::CliRunner kLutgen(WEDGE_LUTGEN_PATH, "wedge_viewer_cli");

TEST(WedgeviewCli, RendersTheCourtyardHeadlessAndComparesWithTheReference) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o assets", &output), 0)
      << output;
  ASSERT_EQ(kWedgeview.run(
                "--headless assets/courtyard.glb --method reference --samples 1 --size 160x120 "
                "--dump-visibility ref.exr --dump-position pos.exr",
                &output),
            0)
      << output;
  ASSERT_EQ(
      kWedgeview.run(
          "--headless assets/courtyard.glb --method hard --size 160x120 --frames 3 --screenshot "
          "hard.png "
          "--dump-visibility hard.exr --compare-to ref.exr --difference diff.png --json hard.json",
          &output),
      0)
      << output;
  const auto report = testing::read_json(kWedgeview.folder() / "hard.json");
  EXPECT_EQ(report["method"], "hard");
  EXPECT_EQ(report["frames"], 3);
  EXPECT_EQ(report["lights"], 2);
  // Per light one multi-draw of the volumes kept, plus one lit pass; the lamp (range 6 m)
  // does not reach crate_far, so culling drops that volume (thesis 5.4).
  EXPECT_EQ(report["drawCalls"], 2 * (1 + 1));
  EXPECT_EQ(report["culling"]["castersOutOfRange"], 1);
  EXPECT_GE(report["frameMilliseconds"]["median"].get<double>(), 0);
  // Against the one-ray reference (the light's centre), hard shadows differ only on edges.
  EXPECT_LT(report["compare"]["shareOver0.05"].get<double>(), 0.02);
  // The worst pixel is named, and its two values are the max error apart.
  const auto& worst = report["compare"]["worst"];
  EXPECT_LT(worst["pixel"][0].get<int>(), 160);
  EXPECT_LT(worst["pixel"][1].get<int>(), 120);
  EXPECT_NEAR(std::abs(worst["value"].get<double>() - worst["reference"].get<double>()),
              report["compare"]["max"].get<double>(), 1e-6);
  const FloatImage hard = read_float_exr(kWedgeview.folder() / "hard.exr");
  EXPECT_EQ(hard.channel_names, (std::vector<std::string>{"V0", "V1"}));
  EXPECT_TRUE(fs::file_size(kWedgeview.folder() / "hard.png") > 1000);
  // The difference picture: one panel per light side by side, and the colour bar's scale
  // reported, a nice number no smaller than the 99.5th percentile of the visible errors
  // (soft shadows against the one-ray reference differ across every penumbra).
  ASSERT_EQ(kWedgeview.run("--headless assets/courtyard.glb --method wedge-batched --size 160x120 "
                           "--dump-visibility soft.exr --compare-to ref.exr --difference diff.png "
                           "--json soft.json",
                           &output),
            0)
      << output;
  const FloatImage soft = read_float_exr(kWedgeview.folder() / "soft.exr");
  const std::string diff = testing::read_bytes(kWedgeview.folder() / "diff.png");
  ASSERT_GT(diff.size(), 24u);
  ASSERT_EQ(diff.substr(12, 4), "IHDR");
  auto be32 = [&](size_t at) {
    return (std::uint32_t(std::uint8_t(diff[at])) << 24) |
           (std::uint32_t(std::uint8_t(diff[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(diff[at + 2])) << 8) |
           std::uint32_t(std::uint8_t(diff[at + 3]));
  };
  EXPECT_GE(be32(16), 2u * 160u);
  EXPECT_GT(be32(20), 120u);
  const double scale =
      testing::read_json(kWedgeview.folder() / "soft.json")["compare"]["differenceScale"];
  const FloatImage truth = read_float_exr(kWedgeview.folder() / "ref.exr");
  const FloatImage where = read_float_exr(kWedgeview.folder() / "pos.exr");
  const ShadowAsset asset = read_shadow_asset(kWedgeview.folder() / "assets/courtyard.glb");
  std::vector<double> errors;
  for (size_t l = 0; l < 2; ++l) {
    const AssetLight& light = asset.lights[l];
    for (size_t p = 0; p < truth.channels[l].size(); ++p) {
      const double x = where.channels[0][p], y = where.channels[1][p], z = where.channels[2][p];
      if (std::isnan(x)) continue;  // no surface
      const double distance =
          std::hypot(x - light.position[0], y - light.position[1], z - light.position[2]);
      if (light.range > 0 && distance > light.range) continue;  // out of the light's reach
      if (const double e = std::abs(double(soft.channels[l][p]) - truth.channels[l][p]); e > 1e-3)
        errors.push_back(e);
    }
  }
  ASSERT_GT(errors.size(), 10u);
  std::sort(errors.begin(), errors.end());
  const double percentile = errors[size_t(0.995 * double(errors.size()))];
  EXPECT_GE(scale, percentile * (1 - 1e-6)) << scale;
  EXPECT_LT(scale, 5 * percentile) << scale;
  const double decade = std::pow(10.0, std::floor(std::log10(scale) + 1e-9));
  const double mantissa = scale / decade;
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
              std::abs(mantissa - 5) < 1e-9)
      << scale;
}

TEST(WedgeviewCli, BenchChartsErrorAgainstFrameTimeAndFrameTimeAgainstWedges) {
  std::string output;
  ASSERT_EQ(
      kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o bench_assets", &output), 0)
      << output;
  // A tables folder with one usable table and one the viewer cannot use.
  ASSERT_EQ(kLutgen.run("bake ama4d --light disk -n 8 -o tables/disk.exr", &output), 0) << output;
  ASSERT_EQ(kLutgen.run("bake ama4d --light rect -n 4 -o tables/rect.exr", &output), 0) << output;
  // The same scene with shadow proxies, for the growth chart's LOD series.
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o bench_lod "
                          "--shadow-lod 0.05",
                          &output),
            0)
      << output;
  ASSERT_EQ(kWedgeview.run("bench bench_assets/courtyard.glb -o chart --size 64x48 --frames 2 "
                           "--truth-samples 256 --tables tables --json chart/bench.json "
                           "--growth-lod bench_lod/courtyard.glb",
                           &output),
            0)
      << output;
  // A --coverage table for another light shape serves none of the courtyard's spheres:
  // refused with exit 2, naming both shapes.
  EXPECT_EQ(kWedgeview.run("--headless bench_assets/courtyard.glb --method wedge-batched "
                           "--coverage tables/rect.exr --size 32x24",
                           &output),
            2)
      << output;
  EXPECT_NE(output.find("a table for a 'rect' light"), std::string::npos) << output;
  EXPECT_NE(output.find("'disk' (sun)"), std::string::npos) << output;
  const auto report = testing::read_json(kWedgeview.folder() / "chart/bench.json");
  // hard, wedge-thesis; wedge-loop and wedge-batched each analytic, solid and the table;
  // wedge-fused at 8, 16, 32 and 64 samples; the reference at 1 to 1024 samples; the
  // planar runs without a texture: the sphere light, and the rectangle analytic,
  // sector-triangle and endpoints.
  ASSERT_EQ(report["runs"].size(), 2u + 2 * 3 + 4 + 6 + 4);
  const auto& fused = report["targets"]["wedgeFused"]["bySamples"];
  ASSERT_EQ(fused.size(), 4u);
  for (const auto& row : fused) {
    // Frame by frame in pairs, and between the two runs: both are timings, positive.
    EXPECT_GT(row["shadowPassOverWedgeBatched"].get<double>(), 0.0);
    EXPECT_GT(row["shadowPassOverWedgeBatchedSeparateRuns"].get<double>(), 0.0);
    // On the courtyard wedge-fused is as accurate as wedge-batched (within 0.002).
    EXPECT_LE(row["rmsOverWedgeBatched"].get<double>(), 0.002) << row["samples"];
  }
  const auto& planar = report["targets"]["planarLights"];
  for (const char* coverage : {"analytic", "sector-triangle-8"})
    EXPECT_LE(planar["rms"]["rect"][coverage].get<double>(), 0.02) << coverage;
  EXPECT_TRUE(planar["rms"]["rect"].contains("endpoints-32"));
  EXPECT_FALSE(planar["rms"].contains("softbox"));  // no --planar-texture
  EXPECT_GT(planar["wedgePassWith4dTable"]["ratio"].get<double>(), 0.0);
  EXPECT_GT(planar["analyticAgainst4dTable"]["ratio"].get<double>(), 0.0);
  EXPECT_EQ(planar["analyticAgainst4dTable"]["coverage"], "analytic");  // the uniform rectangle
  ASSERT_EQ(report["skippedTables"].size(), 1u);
  EXPECT_NE(report["skippedTables"][0]["reason"].get<std::string>().find("disk"),
            std::string::npos);
  std::map<std::string, double> rms;
  for (const auto& run : report["runs"]) rms[run["method"]] = run["rms"];
  // The reference converges to its own truth, and soft shadows beat hard ones.
  EXPECT_LT(rms["reference-256"], rms["reference-16"]);
  EXPECT_LT(rms["reference-16"], rms["reference-1"]);
  for (const char* method : {"wedge-batched", "wedge-batched solid", "wedge-batched disk.exr",
                             "wedge-loop", "wedge-loop disk.exr", "wedge-thesis"})
    EXPECT_LT(rms[method], rms["hard"]) << method;
  const auto& cost = report["targets"]["wedgePassOverHardPass"];
  EXPECT_GE(cost["ratio"].get<double>(), 0.0);
  const auto& against = report["targets"]["wedgeBatchedAgainstReference"];
  ASSERT_TRUE(against.contains("series"));
  const auto& series = against["series"];
  EXPECT_LE(series["rms"].get<double>(), against["wedgeBatchedRms"].get<double>());
  // The equal-error point exists exactly when two series runs bracket wedge-batched's
  // error (errors, unlike times, do not depend on load); it is interpolated inside that
  // bracket, at wedge-batched's error.
  const double batched_rms = against["wedgeBatchedRms"];
  bool some_worse = false, some_better = false;
  for (const auto& run : report["runs"]) {
    if (run["kind"] != "reference") continue;
    (run["rms"].get<double>() > batched_rms ? some_worse : some_better) = true;
  }
  ASSERT_TRUE(against.contains("equalError"));
  const auto& equal = against["equalError"];
  if (some_worse && some_better) {
    ASSERT_FALSE(equal.contains("skipped")) << equal.dump();
    EXPECT_EQ(equal["rms"].get<double>(), batched_rms);
    EXPECT_TRUE(equal.contains("interpolated"));
    EXPECT_LE(equal["samples"].get<double>(), series["samples"].get<double>());
    EXPECT_GE(equal["samples"].get<double>(), series["samples"].get<double>() / 4);
    // Whole frames add the same geometry pass to both sides: always between 1 and the
    // shadow-work ratio, whatever the timings (the arithmetic: WedgeviewBench tests).
    const double shadow = equal["speedupShadowWork"], whole = equal["speedupWholeFrame"];
    EXPECT_GE(whole, std::min(1.0, shadow) * (1 - 1e-12));
    EXPECT_LE(whole, std::max(1.0, shadow) * (1 + 1e-12));
  } else {
    EXPECT_TRUE(equal.contains("skipped")) << equal.dump();
  }
  EXPECT_TRUE(fs::file_size(kWedgeview.folder() / "chart/speed_vs_accuracy.png") > 2000);
  EXPECT_NE(testing::read_bytes(kWedgeview.folder() / "chart/speed_vs_accuracy.csv")
                .find("wedge-batched,gpu,"),
            std::string::npos);
  // The growth chart over the courtyard's 1, 2 and 4 casters: wedge-batched's and
  // wedge-fused's draws stay constant, the original's grow four per wedge, the per-loop
  // ones stay below them.
  std::map<std::string, std::vector<nlohmann::json>> growth;
  for (const auto& row : report["growth"]) growth[row["method"]].push_back(row);
  // Five methods with LOD off, and the four penumbra-wedge ones with LOD auto.
  ASSERT_EQ(growth.size(), 9u);
  // LOD off against auto: each series' whole-scene row draws its own asset's silhouette
  // edges, one wedge each (every caster is in view and in range).
  const auto loop_edges = [](const fs::path& file) {
    size_t edges = 0;
    for (const AssetLoops& table : read_shadow_asset(file).loops) edges += table.edges.size();
    return edges;
  };
  const auto& lod = report["shadowLod"];
  EXPECT_EQ(lod["auto"], growth["wedge-batched+lod"].back());
  EXPECT_EQ(lod["off"], growth["wedge-batched"].back());
  EXPECT_EQ(lod["auto"]["wedges"].get<size_t>(),
            loop_edges(kWedgeview.folder() / "bench_lod/courtyard.glb"));
  EXPECT_EQ(lod["off"]["wedges"].get<size_t>(),
            loop_edges(kWedgeview.folder() / "bench_assets/courtyard.glb"));
  EXPECT_DOUBLE_EQ(lod["wedgesOffOverAuto"].get<double>(),
                   lod["off"]["wedges"].get<double>() / lod["auto"]["wedges"].get<double>());
  // Each penumbra-wedge method's own shadow pass, LOD off against auto, at the same wedges.
  ASSERT_EQ(lod["methods"].size(), 4u);
  for (const auto& method : lod["methods"]) {
    const std::string name = method["method"];
    EXPECT_EQ(method["off"], growth[name].back()) << name;
    EXPECT_EQ(method["auto"], growth[name + "+lod"].back()) << name;
    EXPECT_EQ(method["auto"]["wedges"], lod["auto"]["wedges"]) << name;
    EXPECT_DOUBLE_EQ(method["shadowPassOffOverAuto"].get<double>(),
                     method["off"]["shadowPassMilliseconds"].get<double>() /
                         method["auto"]["shadowPassMilliseconds"].get<double>())
        << name;
  }
  EXPECT_EQ(growth["wedge-fused"].front()["drawCalls"], growth["wedge-fused"].back()["drawCalls"]);
  const auto& batched = growth["wedge-batched"];
  ASSERT_EQ(batched.size(), 3u);
  EXPECT_LT(batched.front()["wedges"].get<size_t>(), batched.back()["wedges"].get<size_t>());
  EXPECT_EQ(batched.front()["drawCalls"], batched.back()["drawCalls"]);
  for (size_t i = 0; i < batched.size(); ++i) {
    EXPECT_EQ(growth["wedge-thesis"][i]["wedges"], batched[i]["wedges"]);
    EXPECT_LT(growth["wedge-loop"][i]["drawCalls"].get<size_t>(),
              growth["wedge-thesis"][i]["drawCalls"].get<size_t>());
  }
  EXPECT_TRUE(fs::file_size(kWedgeview.folder() / "chart/frame_time_vs_wedges.png") > 2000);
}

// --camera and --fov frame a part of the scene; frustum and light culling (thesis 5.4)
// then drop what the view does not need, and the report's counters say so.
// `lutgen fit --for` bakes the tables of the softbox courtyard's two lights (a sphere and a
// textured rectangle); `wedgeview --tables DIR` without --coverage takes each for the light
// it serves: each light's channel is the one its own table gives alone, bit for bit.
TEST(WedgeviewCli, TablesOfAFitForManifestServeTheirLights) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard_softbox.gltf' -o fit_assets",
                          &output),
            0)
      << output;
  ASSERT_EQ(kLutgen.run("fit --for fit_assets/courtyard_softbox.glb --max-error 0.02 --max-size 16 "
                        "--max-ama-size 12 --verify-points 5000 -o fit_tables -q",
                        &output),
            0)
      << output;
  const auto manifest = testing::read_json(kLutgen.folder() / "fit_tables/tables.json");
  ASSERT_EQ(manifest["tables"].size(), 2u);
  const std::string render =
      "--headless fit_assets/courtyard_softbox.glb --method wedge-batched --size 96x72 "
      "--tables fit_tables -q ";
  ASSERT_EQ(kWedgeview.run(render + "--dump-visibility both.exr --json both.json", &output), 0)
      << output;
  const std::string first = manifest["tables"][0]["file"], second = manifest["tables"][1]["file"];
  EXPECT_EQ(testing::read_json(kWedgeview.folder() / "both.json")["coverage"],
            first + " + " + second);
  const FloatImage both = read_float_exr(kWedgeview.folder() / "both.exr");
  ASSERT_EQ(both.channels.size(), 2u);
  // The sphere light (V0) takes the sphere3d table, the softbox (V1) its textured table.
  for (size_t light = 0; light < 2; ++light) {
    const std::string alone = "alone" + std::to_string(light) + ".exr";
    ASSERT_EQ(kWedgeview.run(render + "--coverage " + (light == 0 ? first : second) +
                                 " --dump-visibility " + alone,
                             &output),
              0)
        << output;
    const FloatImage single = read_float_exr(kWedgeview.folder() / alone);
    EXPECT_EQ(single.channels[light], both.channels[light]) << "V" << light;
  }
  // A folder with no manifest: analytic, and a warning that says so.
  fs::create_directories(kWedgeview.folder() / "no_manifest");
  EXPECT_EQ(kWedgeview.run("--headless fit_assets/courtyard_softbox.glb --method wedge-batched "
                           "--size 32x24 --tables "
                           "no_manifest --json none.json",
                           &output),
            0);
  EXPECT_NE(output.find("warning: --tables no_manifest has no tables.json"), std::string::npos)
      << output;
  EXPECT_EQ(testing::read_json(kWedgeview.folder() / "none.json")["coverage"], "analytic");
  // A manifest that does not parse, or names a table that is not there: exit 2, named.
  fs::create_directories(kWedgeview.folder() / "bad_tables");
  std::ofstream(kWedgeview.folder() / "bad_tables/tables.json") << "{\"tables\": [";
  EXPECT_EQ(
      kWedgeview.run("--headless fit_assets/courtyard_softbox.glb --tables bad_tables", &output),
      2);
  EXPECT_NE(output.find("tables.json"), std::string::npos) << output;
  std::ofstream(kWedgeview.folder() / "bad_tables/tables.json")
      << R"({"tables": [{"file": "gone.exr"}]})";
  EXPECT_EQ(
      kWedgeview.run("--headless fit_assets/courtyard_softbox.glb --tables bad_tables", &output),
      2);
  EXPECT_NE(output.find("gone.exr"), std::string::npos) << output;
}

TEST(WedgeviewCli, CameraFlagsFrameAPartOfTheSceneAndCullingFollows) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o assets4", &output),
            0)
      << output;
  auto culling = [&](const std::string& camera) {
    EXPECT_EQ(kWedgeview.run("--headless assets4/courtyard.glb --method hard --size 32x24 " +
                                 camera + " --json view.json",
                             &output),
              0)
        << output;
    return testing::read_json(kWedgeview.folder() / "view.json");
  };
  const auto whole = culling("");
  EXPECT_EQ(whole["culling"]["volumesOutsideView"], 0);
  EXPECT_EQ(whole["culling"]["lightsCulled"], 0);
  EXPECT_GT(whole["shadowVolumeTriangles"].get<size_t>(), 0u);
  // Close on crate_far, away from the lamp's reach: the lamp is culled as a light.
  const auto corner = culling("--camera 16,4,-5,12,1,-9 --fov 25");
  EXPECT_EQ(corner["camera"]["eye"], (std::vector<double>{16, 4, -5}));
  EXPECT_EQ(corner["camera"]["fovDegrees"], 25.0);
  EXPECT_EQ(corner["culling"]["lightsCulled"], 1);
  EXPECT_LT(corner["shadowVolumeTriangles"].get<size_t>(),
            whole["shadowVolumeTriangles"].get<size_t>());
  // Looking away from every caster: every remaining volume is outside the view.
  const auto away = culling("--camera 0,2,10,0,2,30");
  EXPECT_EQ(away["culling"]["volumesOutsideView"], 4);
  EXPECT_EQ(away["shadowVolumeTriangles"], 0);
  EXPECT_EQ(kWedgeview.run("--headless assets4/courtyard.glb --camera 1,2,3", &output), 1);
  EXPECT_NE(output.find("expected ex,ey,ez,tx,ty,tz"), std::string::npos) << output;
  EXPECT_EQ(kWedgeview.run("--headless assets4/courtyard.glb --camera 1,2,3,1,2,3", &output), 1);
}

// The EGL device platform, the headless path of drivers without Mesa's surfaceless one
// (NVIDIA's): Mesa offers its software device there too, and the frame is the same.
TEST(WedgeviewCli, RendersThroughAnEglDeviceAsThroughTheSurfacelessPlatform) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o assets3", &output),
            0)
      << output;
  const std::string render =
      "--headless assets3/courtyard.glb --method wedge-batched --size 48x36 ";
  ASSERT_EQ(kWedgeview.run(render + "--dump-visibility surfaceless.exr --json surfaceless.json",
                           &output, "WEDGE_EGL_PLATFORM=surfaceless "),
            0)
      << output;
  ASSERT_EQ(kWedgeview.run(render + "--dump-visibility device.exr --json device.json", &output,
                           "WEDGE_EGL_PLATFORM=device "),
            0)
      << output;
  EXPECT_EQ(testing::read_json(kWedgeview.folder() / "surfaceless.json")["eglPlatform"],
            "surfaceless");
  EXPECT_EQ(testing::read_json(kWedgeview.folder() / "device.json")["eglPlatform"]
                .get<std::string>()
                .rfind("device", 0),
            0u);
  const FloatImage a = read_float_exr(kWedgeview.folder() / "surfaceless.exr");
  const FloatImage b = read_float_exr(kWedgeview.folder() / "device.exr");
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_EQ(kWedgeview.run(render, &output, "WEDGE_EGL_PLATFORM=wayland "), 1);
  EXPECT_NE(output.find("WEDGE_EGL_PLATFORM"), std::string::npos) << output;
}

TEST(WedgeviewCli, RefusesBadInputAndUsage) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o assets2", &output),
            0)
      << output;
  // Without a display, a window cannot open: a graphics error (5) that points to --headless.
  EXPECT_EQ(kWedgeview.run("assets2/courtyard.glb --size 8x8", &output,
                           "env -u DISPLAY -u WAYLAND_DISPLAY "),
            5);
  EXPECT_NE(output.find("--headless"), std::string::npos) << output;
  std::ofstream(kWedgeview.folder() / "bad.glb") << "not a glb at all, just text";
  EXPECT_EQ(kWedgeview.run("--headless bad.glb", &output), 2);
  EXPECT_NE(output.find("bad.glb"), std::string::npos) << output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o assets2", &output),
            0)
      << output;
  EXPECT_EQ(kWedgeview.run("--headless assets2/courtyard.glb --size 0x5", &output), 1);
  // A scene without lights renders, but has no visibility to dump or compare, nor shadows
  // to bench: bad input (2) that says so, and no file.
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/meshes/cube.obj' -o dark.glb", &output), 0)
      << output;
  EXPECT_EQ(kWedgeview.run("--headless dark.glb --size 16x12", &output), 0) << output;
  EXPECT_EQ(kWedgeview.run("--headless dark.glb --size 16x12 --dump-visibility dark.exr", &output),
            2);
  EXPECT_NE(output.find("dark.glb: the scene has no lights, so it has no visibility to dump"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(kWedgeview.folder() / "dark.exr"));
  EXPECT_EQ(kWedgeview.run("bench dark.glb -o dark_bench --size 16x12", &output), 2);
  EXPECT_NE(output.find("no shadows to bench"), std::string::npos) << output;
  // A file that is not a sphere3d table (here a visibility dump) is refused as coverage.
  ASSERT_EQ(
      kWedgeview.run("--headless assets2/courtyard.glb --size 16x12 --dump-visibility dump.exr",
                     &output),
      0)
      << output;
  EXPECT_EQ(
      kWedgeview.run("--headless assets2/courtyard.glb --method wedge-batched --coverage dump.exr",
                     &output),
      2);
  EXPECT_NE(output.find("dump.exr"), std::string::npos) << output;
  // --tables: a bare --coverage name is looked up there; wedge-loop takes coverage too.
  ASSERT_EQ(kLutgen.run("bake ama4d --light disk -n 8 -o lut/disk8.exr", &output), 0) << output;
  ASSERT_EQ(kWedgeview.run("--headless assets2/courtyard.glb --size 16x12 --method wedge-loop "
                           "--tables lut --coverage disk8.exr --json loop.json",
                           &output),
            0)
      << output;
  const auto loop = testing::read_json(kWedgeview.folder() / "loop.json");
  EXPECT_EQ(loop["coverage"], "disk8.exr");
  EXPECT_GT(loop["wedges"].get<size_t>(), 0u);
  EXPECT_GE(loop["shadowPassMilliseconds"]["median"].get<double>(), 0.0);
  EXPECT_EQ(kWedgeview.run("--headless assets2/courtyard.glb --method wedge-nothing", &output), 1);
  EXPECT_NE(output.find("wedge-nothing"), std::string::npos) << output;
}

}  // namespace
}  // namespace wedge::viewer
