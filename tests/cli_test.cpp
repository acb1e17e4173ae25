// End-to-end: the lutgen CLI's outputs, exit codes (docs/architecture.md: 0 ok, 1 usage, 2 bad
// input, 3 verification failed, 4 output error) and its refusal to leave partial files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

const fs::path kData = WEDGE_DATA_DIR;
const wedge::testing::CliRunner kRunner(WEDGE_LUTGEN_PATH, "wedge_cli_test");

fs::path work_dir() { return kRunner.folder(); }

int lutgen(const std::string& arguments, std::string* output = nullptr,
           const std::string& prefix = "") {
  return kRunner.run(arguments, output, prefix);
}

using wedge::testing::read_bytes;
using wedge::testing::read_json;

TEST(LutgenCli, BakeVerifyAndJsonReport) {
  std::string output;
  ASSERT_EQ(lutgen("bake sphere3d --param angle-sorted -n 24 -o s.exr --json bake.json", &output),
            0)
      << output;
  ASSERT_EQ(lutgen("verify s.exr --points 50000 --json verify.json --max-error 0.01", &output), 0)
      << output;
  const nlohmann::json report = read_json(work_dir() / "verify.json");
  EXPECT_EQ(report["kind"], "sphere3d");
  EXPECT_EQ(report["dims"], "24x24x24");
  EXPECT_EQ(report["param"], "angle-sorted");
  EXPECT_TRUE(report["pass"].get<bool>());
  EXPECT_LT(report["maxAbsError"].get<double>(), 0.01);
  EXPECT_GT(report["categories"]["adversarial"]["count"].get<int>(), 100);
  EXPECT_NE(output.find("worst at"), std::string::npos);
  // The header records the bake's own measurement of the same figure.
  EXPECT_NEAR(report["headerMaxAbsError"].get<double>(),
              read_json(work_dir() / "bake.json")["maxAbsError"].get<double>(), 1e-6);
  // A table that falls short exits 3.
  EXPECT_EQ(lutgen("verify s.exr --points 1000 --max-error 1e-9", &output), 3) << output;
}

TEST(LutgenCli, UsageErrorsExitOne) {
  EXPECT_EQ(lutgen("bake sphere3d --param spiral -o x.exr"), 1);
  EXPECT_EQ(lutgen("bake sphere3d -n 32"), 1);          // no -o
  EXPECT_EQ(lutgen("bake sphere3d -n 1 -o x.exr"), 1);  // size out of range
  EXPECT_EQ(lutgen("bake ama4d --light textured -o x.exr"), 1);
  EXPECT_EQ(lutgen("frobnicate"), 1);
  EXPECT_EQ(lutgen(""), 1);
  EXPECT_FALSE(fs::exists(work_dir() / "x.exr"));
  EXPECT_EQ(lutgen("--help"), 0);
  std::string version;
  EXPECT_EQ(lutgen("--version", &version), 0);
  EXPECT_NE(version.find("lutgen"), std::string::npos);
}

TEST(LutgenCli, BadInputExitsTwoAndNamesTheFile) {
  std::string output;
  EXPECT_EQ(lutgen("verify missing.exr", &output), 2);
  EXPECT_NE(output.find("missing.exr"), std::string::npos) << output;
  std::ofstream(work_dir() / "empty.exr").close();
  EXPECT_EQ(lutgen("verify empty.exr", &output), 2);
  EXPECT_NE(output.find("empty.exr"), std::string::npos) << output;
  std::ofstream(work_dir() / "scene.json")
      << R"({"light": {"center": [0, 0, 4]}, "loops": [], "receivers": {}})";
  EXPECT_EQ(lutgen("compare scene.json", &output), 2);
  EXPECT_NE(output.find("/light/radius"), std::string::npos) << output;
  // A rect table has no meaning for a sphere light.
  ASSERT_EQ(lutgen("bake ama4d --light rect -n 4 -o rect.exr"), 0);
  EXPECT_EQ(lutgen("compare " + (kData / "scenes/tie_corner.json").string() + " --table rect.exr",
                   &output),
            2);
  EXPECT_NE(output.find("rect.exr"), std::string::npos) << output;
  // A PNG that is not one.
  std::ofstream(work_dir() / "fake.png", std::ios::binary) << "\x89PNG\r\n\x1a\nnot really";
  EXPECT_EQ(lutgen("bake ama4d --light textured --texture fake.png -n 4 -o t.exr", &output), 2);
  EXPECT_FALSE(fs::exists(work_dir() / "t.exr"));
  // fit --for: a file that is no shadow asset, named, and no manifest or table left.
  std::ofstream(work_dir() / "not_an_asset.glb", std::ios::binary) << "glTF but not really";
  EXPECT_EQ(lutgen("fit --for not_an_asset.glb --max-error 0.01 -o for_tables", &output), 2);
  EXPECT_NE(output.find("not_an_asset.glb"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(work_dir() / "for_tables/tables.json"));
  // --for picks the light shapes itself: --texture and --ama-lights are refused beside it.
  EXPECT_EQ(lutgen("fit --for not_an_asset.glb --texture fake.png --max-error 0.01"), 1);
  EXPECT_EQ(lutgen("fit --for not_an_asset.glb --ama-lights rect --max-error 0.01"), 1);
}

TEST(LutgenCli, OutputErrorExitsFourAndLeavesNothing) {
  EXPECT_EQ(lutgen("bake atan2cube -n 8 -o /proc/wedge_no/cube.exr"), 4);
  // A folder where the file should go: the rename fails, no temporary is left.
  fs::create_directories(work_dir() / "occupied.exr" / "inside");
  EXPECT_EQ(lutgen("bake atan2cube -n 8 -o occupied.exr"), 4);
  for (const auto& entry : fs::directory_iterator(work_dir())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

TEST(LutgenCli, TexturedTableRecordsAndChecksItsTexture) {
  const fs::path texture = work_dir() / "softbox.png";
  fs::copy_file(kData / "textures/softbox.png", texture, fs::copy_options::overwrite_existing);
  std::string output;
  ASSERT_EQ(lutgen("bake ama4d --light textured --texture softbox.png -n 8 -o tex.exr", &output), 0)
      << output;
  ASSERT_EQ(lutgen("verify tex.exr --points 2000", &output), 0) << output;
  std::ofstream(texture, std::ios::app) << "changed";
  EXPECT_EQ(lutgen("verify tex.exr --points 2000", &output), 2);
  EXPECT_NE(output.find("SHA-256"), std::string::npos) << output;
}

TEST(LutgenCli, OutputsAreIdenticalWhateverTheThreadCount) {
  ASSERT_EQ(lutgen("bake ama4d --light disk -n 16 -o many.exr"), 0);
  ASSERT_EQ(lutgen("bake ama4d --light disk -n 16 -o one.exr", nullptr, "taskset -c 0 "), 0);
  EXPECT_EQ(read_bytes(work_dir() / "many.exr"), read_bytes(work_dir() / "one.exr"));
  const std::string scene = (kData / "scenes/tie_reflex.json").string();
  ASSERT_EQ(lutgen("compare " + scene + " --strata 8 --csv many.csv"), 0);
  ASSERT_EQ(lutgen("compare " + scene + " --strata 8 --csv one.csv", nullptr, "taskset -c 0 "), 0);
  EXPECT_EQ(read_bytes(work_dir() / "many.csv"), read_bytes(work_dir() / "one.csv"));
}

TEST(LutgenCli, CompareWritesTheContractCsv) {
  ASSERT_EQ(lutgen("bake sphere3d --param thesis -n 16 -o thesis16.exr"), 0);
  std::string output;
  ASSERT_EQ(
      lutgen("compare " + (kData / "scenes/square_h2_r0.5.json").string() +
                 " --strata 8 --table thesis16.exr --csv c.csv --json c.json --max-error 0.05",
             &output),
      0)
      << output;
  const std::string csv = read_bytes(work_dir() / "c.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "x,y,z,truth,truth_stderr,common-exact,thesis-exact,common-alu,thesis-alu,common-solid,"
            "thesis-solid,"
            "common-solid-alu,thesis-solid-alu,common-thesis16,thesis-thesis16,common-union,"
            "common-fused");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 121 * 121 + 1);
  EXPECT_EQ(read_json(work_dir() / "c.json")["methods"].size(), 12u);
}

TEST(LutgenCli, FitBakesTheSmallestTables) {
  std::string output;
  ASSERT_EQ(lutgen("fit --max-error 0.01 --max-size 48 --max-ama-size 8 --verify-points 20000 -o "
                   "fit --json fit.json",
                   &output),
            0)
      << output;
  const nlohmann::json report = read_json(work_dir() / "fit.json");
  bool sorted_met = false;
  for (const auto& c : report["candidates"]) {
    if (c["param"] == "angle-sorted") {
      sorted_met = c["met"].get<bool>();
      EXPECT_LE(c["maxAbsError"].get<double>(), 0.01);
      EXPECT_TRUE(fs::exists(c["file"].get<std::string>().insert(0, work_dir().string() + "/")));
    }
    if (c["param"] == "thesis") {
      EXPECT_FALSE(c["met"].get<bool>());  // the corner never resolves
    }
  }
  EXPECT_TRUE(sorted_met);
  // Per light shape, the 4D layouts: sector-triangle meets the target with a few texels
  // (a uniform light's triangle term is multilinear), endpoints misses at every size.
  for (const char* light : {"disk", "rect"}) {
    bool sector_met = false, endpoints_met = true;
    for (const auto& c : report["candidates"]) {
      if (c["kind"] != "ama4d" || c["light"] != light) continue;
      if (c["param"] == "sector-triangle") sector_met = c["met"].get<bool>();
      if (c["param"] == "endpoints") endpoints_met = c["met"].get<bool>();
    }
    EXPECT_TRUE(sector_met) << light;
    EXPECT_FALSE(endpoints_met) << light;
    EXPECT_TRUE(report["smallestPerLight"].contains(light)) << light;
  }
  EXPECT_EQ(report["smallest"], report["smallestPerLight"]["disk"]);
  EXPECT_EQ(
      lutgen("fit --max-error 1e-9 --max-size 8 --max-ama-size 4 --verify-points 1000 -o fit2"), 3);
}

TEST(LutgenCli, ChartWritesPngsWithCsvBeside) {
  std::string output;
  ASSERT_EQ(lutgen("chart -o charts --verify-points 5000 --strata 4", &output), 0) << output;
  for (const char* stem :
       {"error_vs_bytes", "error_vs_cost", "method_error_vs_cost", "fused_error_vs_samples"}) {
    const std::string png = read_bytes(work_dir() / "charts" / (std::string(stem) + ".png"));
    ASSERT_GT(png.size(), 1000u) << stem;
    EXPECT_EQ(png.substr(1, 3), "PNG") << stem;
    const std::string csv = read_bytes(work_dir() / "charts" / (std::string(stem) + ".csv"));
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 4) << stem;
  }
  // The fused chart has both rules at each of its seven sample counts (its convergence is
  // tested in lutgen_fused_test, against a truth far less noisy than 4^2 samples).
  const std::string fused = read_bytes(work_dir() / "charts" / "fused_error_vs_samples.csv");
  for (const char* rule : {"\ncontrol-variate,", "\nshare,"}) {
    size_t rows = 0;
    for (size_t at = fused.find(rule); at != std::string::npos; at = fused.find(rule, at + 1))
      ++rows;
    EXPECT_EQ(rows, 7u) << rule;
  }
}

}  // namespace
