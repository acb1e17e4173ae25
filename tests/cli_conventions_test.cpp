// One set of CLI conventions for lutgen, meshprep and wedgeview (gltfpack's, docs/architecture.md
// "CLI behaviour"), each checked on all three tools: exit codes, output paths and the
// --mkdir rule, no partial outputs, -q, --version, help and "did you mean".
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <map>

#include "cli_runner.h"

namespace wedge {
namespace {

namespace fs = std::filesystem;
using testing::CliRunner;

const CliRunner kLutgen(WEDGE_LUTGEN_PATH, "wedge_conventions_lutgen");
const CliRunner kMeshprep(WEDGE_MESHPREP_PATH, "wedge_conventions_meshprep");
const CliRunner kWedgeview(WEDGE_WEDGEVIEW_PATH, "wedge_conventions_wedgeview");
const std::string kCourtyard = WEDGE_DATA_DIR "/scenes/courtyard.gltf";

// The files under `folder`, recursively, as relative paths.
std::set<std::string> files_under(const fs::path& folder) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), folder).string());
  return files;
}

// An asset of the courtyard in the wedgeview runner's folder.
void build_courtyard_for_wedgeview() {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o '" +
                              (kWedgeview.folder() / "courtyard.glb").string() + "'",
                          &output),
            0)
      << output;
}

TEST(CliConventions, AMissingInputIsBadInputInEveryTool) {
  std::string output;
  EXPECT_EQ(kLutgen.run("verify missing.exr", &output), 2);
  EXPECT_NE(output.find("missing.exr: no such file"), std::string::npos) << output;
  EXPECT_EQ(kLutgen.run("compare missing.json", &output), 2);
  EXPECT_EQ(kMeshprep.run("build missing.obj -o out", &output), 2);
  EXPECT_NE(output.find("missing.obj: no such file"), std::string::npos) << output;
  EXPECT_EQ(kMeshprep.run("info missing.glb", &output), 2);
  EXPECT_EQ(kMeshprep.run("check missing.glb", &output), 2);
  EXPECT_EQ(kWedgeview.run("--headless missing.glb", &output), 2);
  EXPECT_NE(output.find("missing.glb: no such file"), std::string::npos) << output;
  EXPECT_EQ(kWedgeview.run("bench missing.glb", &output), 2);
  // A folder where a file is expected is bad input too; usage errors stay 1.
  EXPECT_EQ(kMeshprep.run("build . -o out", &output), 2);
  EXPECT_EQ(kLutgen.run("bake sphere3d -n 1 -o t.exr", &output), 1);
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o out -j 0", &output), 1);
}

// NaN fails no comparison, so a range check alone lets it through: every number option
// refuses NaN and infinity as a usage error naming the option, before any work.
TEST(CliConventions, NumberOptionsRefuseNaNAndInfinity) {
  std::string output;
  for (const char* value : {"nan", "inf", "1e999"}) {
    SCOPED_TRACE(value);
    const std::string v = value;
    EXPECT_EQ(
        kMeshprep.run("build '" + kCourtyard + "' -o out --shadow-lod auto --shadow-lod-error " + v,
                      &output),
        1);
    EXPECT_NE(output.find("--shadow-lod-error: '" + v + "' is not a finite number"),
              std::string::npos)
        << output;
    EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o out --leaf " + v, &output), 1);
    EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o out --light-radius " + v, &output), 1);
    EXPECT_EQ(kLutgen.run("fit --max-error " + v, &output), 1);
    EXPECT_NE(output.find("--max-error: '" + v + "' is not a finite number"), std::string::npos)
        << output;
    EXPECT_EQ(kLutgen.run("verify '" + kCourtyard + "' --max-error " + v, &output), 1);
    EXPECT_EQ(kLutgen.run("compare '" + kCourtyard + "' --max-error " + v, &output), 1);
    EXPECT_EQ(kWedgeview.run("--headless '" + kCourtyard + "' --fov " + v, &output), 1);
    EXPECT_EQ(kWedgeview.run("bench '" + kCourtyard + "' --fov " + v, &output), 1);
  }
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "out"));
}

TEST(CliConventions, OutputExtensionsMustMatchTheirFormat) {
  std::string output;
  EXPECT_EQ(kLutgen.run("bake atan2cube -n 8 -o table.png", &output), 1);
  EXPECT_NE(output.find("expected a .exr file, found '.png'"), std::string::npos) << output;
  EXPECT_EQ(kLutgen.run("bake atan2cube -n 8 -o t.exr --json t.csv", &output), 1);
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o asset.png", &output), 1);
  build_courtyard_for_wedgeview();
  EXPECT_EQ(kWedgeview.run("--headless courtyard.glb --dump-visibility vis.png", &output), 1);
  EXPECT_EQ(kWedgeview.run("--headless courtyard.glb --screenshot shot.exr", &output), 1);
  EXPECT_TRUE(files_under(kLutgen.folder()).count("table.png") == 0);
}

TEST(CliConventions, OutputFileOrFolderAndTheMkdirRule) {
  std::string output;
  // -o FILE.glb with one input writes that file; with two it is a usage error.
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o named.glb", &output), 0) << output;
  EXPECT_TRUE(fs::exists(kMeshprep.folder() / "named.glb"));
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' '" + kCourtyard + "' -o two.glb", &output),
            1);
  // A missing folder is created when its parent exists; deeper needs --mkdir (exit 4).
  EXPECT_EQ(kLutgen.run("bake atan2cube -n 8 -o new/t.exr", &output), 0) << output;
  EXPECT_EQ(kLutgen.run("bake atan2cube -n 8 -o no/such/t.exr", &output), 4);
  EXPECT_NE(output.find("pass --mkdir"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(kLutgen.folder() / "no"));
  EXPECT_EQ(kLutgen.run("bake atan2cube -n 8 -o no/such/t.exr --mkdir", &output), 0) << output;
  EXPECT_TRUE(fs::exists(kLutgen.folder() / "no/such/t.exr"));
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o deep/er/assets", &output), 4);
  EXPECT_EQ(kMeshprep.run("--mkdir build '" + kCourtyard + "' -o deep/er/assets", &output), 0)
      << output;
  EXPECT_TRUE(fs::exists(kMeshprep.folder() / "deep/er/assets/courtyard.glb"));
  build_courtyard_for_wedgeview();
  EXPECT_EQ(kWedgeview.run("--headless courtyard.glb --size 8x6 --json a/b/r.json", &output), 4);
  EXPECT_EQ(kWedgeview.run("bench courtyard.glb -o x/y/bench", &output), 4);
  // A folder named with a trailing separator is the same folder: its parent is the
  // working folder, so it is created.
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o slashed/", &output), 0) << output;
  EXPECT_TRUE(fs::exists(kMeshprep.folder() / "slashed/courtyard.glb"));
  EXPECT_EQ(kLutgen.run("chart -o charted/", &output), 0) << output;
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o no/such/", &output), 4);
  EXPECT_NE(output.find("nor its parent no exists"), std::string::npos) << output;
}

TEST(CliConventions, AFailedRunLeavesNoNewFile) {
  std::string output;
  build_courtyard_for_wedgeview();
  // A reference of another size fails the comparison after the frame is rendered: the
  // screenshot and dumps asked for must not appear.
  ASSERT_EQ(
      kWedgeview.run("--headless courtyard.glb --size 8x6 --dump-visibility small.exr", &output), 0)
      << output;
  const auto before = files_under(kWedgeview.folder());
  EXPECT_EQ(kWedgeview.run("--headless courtyard.glb --size 16x12 --screenshot s.png "
                           "--dump-visibility v.exr --dump-position p.exr --compare-to small.exr "
                           "--difference d.png --json r.json",
                           &output),
            2);
  EXPECT_NE(output.find("small.exr"), std::string::npos) << output;
  std::set<std::string> after = files_under(kWedgeview.folder());
  after.erase("last.log");
  std::set<std::string> expected = before;
  expected.erase("last.log");
  EXPECT_EQ(after, expected);
  // meshprep: one bad input of two, nothing written for either.
  std::ofstream(kMeshprep.folder() / "broken.obj") << "v 0 0 0\nf 1 2 3\n";
  EXPECT_EQ(
      kMeshprep.run("build '" + kCourtyard + "' broken.obj -o batch --json batch/r.json", &output),
      2);
  EXPECT_NE(output.find("2 inputs failed; nothing was written"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "batch/courtyard.glb"));
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "batch/r.json"));
  for (const auto& file : files_under(kMeshprep.folder()))
    EXPECT_EQ(file.find(".tmp-"), std::string::npos) << file;
  // A verification failure is a result: its report is written, and the exit is 3.
  ASSERT_EQ(kLutgen.run("bake atan2cube -n 8 -o cube.exr", &output), 0) << output;
  EXPECT_EQ(kLutgen.run("verify cube.exr --max-error 1e-12 --json verify.json", &output), 3);
  EXPECT_NE(output.find("lutgen: error: cube.exr: max error"), std::string::npos) << output;
  EXPECT_TRUE(fs::exists(kLutgen.folder() / "verify.json"));
}

// A full disk, simulated without root by a file-size limit (RLIMIT_FSIZE, with SIGXFSZ
// ignored, so writes fail with EFBIG as they would with ENOSPC): every output format must
// fail with exit 4 and leave the previous file untouched, with no temporary behind.
TEST(CliConventions, AWriteThatFailsIsAnOutputErrorAndKeepsThePreviousFile) {
  build_courtyard_for_wedgeview();
  const std::string limit = "ulimit -f 2; trap '' XFSZ; ";  // 2 blocks of 512 bytes
  struct Case {
    const CliRunner& tool;
    std::string arguments, output;
  };
  const std::vector<Case> cases = {
      {kLutgen, "bake sphere3d -n 8 -o full/s.exr", "full/s.exr"},
      {kLutgen, "bake ama4d -n 4 -o full/a.exr", "full/a.exr"},
      {kLutgen, "bake atan2cube -n 8 -o full/c.exr", "full/c.exr"},
      {kLutgen, "bake atan2cube -n 8 -o full/c2.exr --json full/report.json", "full/report.json"},
      {kMeshprep, "build '" + kCourtyard + "' -o full/courtyard.glb", "full/courtyard.glb"},
      {kWedgeview, "--headless courtyard.glb --size 400x300 --dump-visibility full/vis.exr",
       "full/vis.exr"},
      {kWedgeview, "--headless courtyard.glb --size 160x120 --screenshot full/shot.png",
       "full/shot.png"},
  };
  for (const Case& c : cases) {
    std::string output;
    ASSERT_EQ(c.tool.run(c.arguments, &output), 0) << c.arguments << "\n" << output;
    const fs::path file = c.tool.folder() / c.output;
    const std::string before = testing::read_bytes(file);
    ASSERT_GT(before.size(), 1024u)
        << c.output << " must exceed the limit for the test to mean anything";
    EXPECT_EQ(c.tool.run(c.arguments, &output, limit), 4) << c.arguments << "\n" << output;
    EXPECT_NE(output.find("failed: File too large"), std::string::npos) << output;
    EXPECT_EQ(testing::read_bytes(file), before) << c.output;
    for (const auto& name : files_under(c.tool.folder() / "full"))
      EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  }
}

// gnuplot's PNG terminal ignores a failed write and exits 0 with part of a chart: under a
// file-size limit that the charts' CSVs fit in (8 KiB) but no PNG does, `lutgen chart`
// over complete charts is exit 4, naming the chart, and every chart stays as it was.
TEST(CliConventions, AChartGnuplotCouldNotFinishIsAnOutputError) {
  const std::string arguments = "chart -o charts --verify-points 2000 --strata 8";
  std::string output;
  ASSERT_EQ(kLutgen.run(arguments, &output), 0) << output;
  std::map<std::string, std::string> before;
  for (const auto& name : files_under(kLutgen.folder() / "charts"))
    before[name] = testing::read_bytes(kLutgen.folder() / "charts" / name);
  ASSERT_GT(before["error_vs_bytes.png"].size(), 8192u);
  EXPECT_EQ(kLutgen.run(arguments, &output, "ulimit -f 16; trap '' XFSZ; "), 4) << output;
  EXPECT_NE(output.find(".png: gnuplot wrote no whole PNG"), std::string::npos) << output;
  // Without the trap the limit's SIGXFSZ kills gnuplot: said as such, not "cannot start".
  EXPECT_EQ(kLutgen.run(arguments, &output, "ulimit -f 16; "), 4) << output;
  EXPECT_NE(output.find("gnuplot was killed by signal"), std::string::npos) << output;
  EXPECT_NE(output.find("the file-size limit"), std::string::npos) << output;
  for (const auto& [name, bytes] : before)
    EXPECT_EQ(testing::read_bytes(kLutgen.folder() / "charts" / name), bytes) << name;
  for (const auto& name : files_under(kLutgen.folder() / "charts"))
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

// The tools speak only in their own messages: the `comment` and `obj_info` lines real
// exporters write in a PLY header made OpenMesh's reader print "Unsupported keyword".
TEST(CliConventions, ReadersOfOtherLibrariesPrintNothing) {
  std::ofstream(kMeshprep.folder() / "noisy.ply")
      << "ply\nformat ascii 1.0\ncomment Created by an exporter\nobj_info generated\n"
         "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  std::string output;
  ASSERT_EQ(kMeshprep.run("build noisy.ply -o noisy.glb -q", &output), 0) << output;
  EXPECT_EQ(output, "");
}

// A closed tetrahedron as ASCII STL plus a fifth facet with a NaN coordinate, which
// OpenMesh's reader drops without a word.
std::string tetra_stl_with_a_nan_facet() {
  const char* facets[] = {"0 0 0|0 1 0|1 0 0", "0 0 0|1 0 0|0 0 1", "1 0 0|0 1 0|0 0 1",
                          "0 1 0|0 0 0|0 0 1", "0 0 0|1 0 0|nan 0 0"};
  std::string stl = "solid t\n";
  for (const char* facet : facets) {
    stl += " facet normal 0 0 0\n  outer loop\n";
    std::string corners = facet;
    for (size_t at = 0; at != std::string::npos;) {
      const size_t bar = corners.find('|', at);
      stl += "   vertex " + corners.substr(at, bar == std::string::npos ? bar : bar - at) + "\n";
      at = bar == std::string::npos ? bar : bar + 1;
    }
    stl += "  endloop\n endfacet\n";
  }
  return stl + "endsolid t\n";
}

// A binary PLY of three vertices and one face whose index list claims two billion
// entries, with 12 bytes of indices after it: what a reader must not allocate for.
std::string hostile_list_ply() {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list int int vertex_indices\nend_header\n";
  ply += std::string(36, '\0');  // three vertices at the origin
  const std::uint32_t count = 2000000000;
  for (int k = 0; k < 4; ++k) ply += char((count >> (8 * k)) & 0xff);
  return ply + std::string(12, '\0');
}

// Hostile and corrupt inputs, as data: each is bad input (exit 2), named in the message,
// with no output left behind.
TEST(CliFaults, HostileAndCorruptInputsAreBadInputNamingTheFile) {
  struct Fault {
    const CliRunner& tool;
    std::string file, contents, arguments, fragment, output;
  };
  const std::string deep(200000, '[');
  const std::vector<Fault> faults = {
      {kMeshprep, "deep.gltf", deep, "build deep.gltf -o deep.glb",
       "deep.gltf: byte 256: JSON nested deeper than 256 levels", "deep.glb"},
      {kMeshprep, "deep.glb",
       std::string("glTF\x02\0\0\0", 8) + std::string(8, '\xff') + "JSON" + deep,
       "build deep.glb -o deep_out.glb", "JSON nested deeper than 256", "deep_out.glb"},
      {kLutgen, "deep.json", deep, "compare deep.json --json deep_report.json",
       "deep.json: byte 256: JSON nested deeper", "deep_report.json"},
      {kLutgen, "huge.json",
       R"({"light": {"center": [0, 0, 1e999], "radius": 1}, "loops": [[[0,0,1],[1,0,1],[0,1,1]]]})",
       "compare huge.json --json huge_report.json", "huge.json: not valid JSON",
       "huge_report.json"},
      {kMeshprep, "nan.obj", "v nan 0 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 2 3 4\nf 2 4 5\n",
       "build nan.obj -o nan.glb", "nan.obj: line 1: expected a finite number", "nan.glb"},
      {kMeshprep, "noend.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\n0 0 0\n1 0 0\n0 1 0\n",
       "build noend.ply -o noend.glb", "noend.ply: no 'end_header'", "noend.glb"},
      {kMeshprep, "huge.ply",
       "ply\nformat ascii 1.0\nelement vertex 3000000000\nproperty float x\nend_header\n",
       "build huge.ply -o hugeply.glb", "huge.ply: header line 3: 3000000000 'vertex' elements",
       "hugeply.glb"},
      {kMeshprep, "huge.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "build huge.off -o hugeoff.glb", "huge.off: OFF counts: 2000000000 faces cannot fit",
       "hugeoff.glb"},
      {kMeshprep, "negative.off", "OFF\n-5 1 0\n0 0 0\n", "build negative.off -o negative.glb",
       "negative.off: OFF counts: vertices count '-5'", "negative.glb"},
      {kMeshprep, "short.stl", std::string(80, ' ') + std::string("\xff\xff\0\0", 4),
       "build short.stl -o short.glb", "short.stl: binary STL claims 65535 triangles", "short.glb"},
      {kMeshprep, "short.off", "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n",
       "build short.off -o shortoff.glb",
       "short.off: the header declares 4 vertices and 5 faces, but the file has 6 data lines",
       "shortoff.glb"},
      {kMeshprep, "index.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n3 0 1 300000\n",
       "build index.ply -o index.glb", "index.ply: the header declares 1 faces, but 0",
       "index.glb"},
      {kMeshprep, "list.ply", hostile_list_ply(), "build list.ply -o list.glb",
       "list.ply: face 0 has a list of 2000000000 entries, which the 12 bytes left", "list.glb"},
      {kMeshprep, "valence.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n",
       "build valence.off -o valence.glb", "valence.off: face 0 has '2000000000' vertices",
       "valence.glb"},
      {kMeshprep, "v7.ply",
       "ply\nformat ascii 7.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
       "build v7.ply -o v7.glb", "v7.ply: header line 2: PLY version '7.0' (only 1.0 exists)",
       "v7.glb"},
      {kMeshprep, "empty.gltf",
       R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"name":"nothing"}]})",
       "build empty.gltf -o empty.glb", "empty.gltf: no triangles to cast or receive shadows",
       "empty.glb"},
      {kMeshprep, "v3.gltf", R"({"asset":{"version":"3.0"}})", "build v3.gltf -o v3.glb",
       "v3.gltf: asset.version is '3.0'; expected 2.x", "v3.glb"},
      {kMeshprep, "inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", "build inf.obj -o inf.glb",
       "inf.obj: line 3: expected a finite number", "inf.glb"},
      {kMeshprep, "nan.stl", tetra_stl_with_a_nan_facet(), "build nan.stl -o nanstl.glb",
       "nan.stl: line 34: expected three finite coordinates, found 'vertex nan 0 0'", "nanstl.glb"},
  };
  for (const Fault& fault : faults) {
    std::ofstream(fault.tool.folder() / fault.file, std::ios::binary) << fault.contents;
    std::string output;
    EXPECT_EQ(fault.tool.run(fault.arguments, &output), 2) << fault.arguments << "\n" << output;
    EXPECT_NE(output.find(fault.fragment), std::string::npos) << output;
    EXPECT_FALSE(fs::exists(fault.tool.folder() / fault.output)) << fault.output;
  }
}

// --lenient opts in to dropping corrupt elements: each file is a closed tetrahedron plus
// one corrupt face, refused without the flag (above) and built from the four sound faces
// with it, with a warning that counts the drop and names the first.
TEST(CliFaults, LenientDropsCorruptElementsWithACountedWarning) {
  const std::string tetra =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 5\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
  const std::vector<std::array<std::string, 3>> cases = {
      {"lnan.obj", tetra + "v nan 0 0\nf 1 2 5\n", "vertex 4: expected finite coordinates"},
      {"lindex.obj", tetra + "f 1 2 99\n", "triangle 4 refers to vertex 98 of 4"},
      {"lindex.ply", ply_head + "3 0 1 300000\n", "the header declares 5 faces, but 4"},
      {"lnan.stl", tetra_stl_with_a_nan_facet(), "line 34: expected three finite"}};
  for (const auto& [file, contents, first] : cases) {
    std::ofstream(kMeshprep.folder() / file, std::ios::binary) << contents;
    const std::string asset = file + ".glb";
    std::string output;
    EXPECT_EQ(kMeshprep.run("build " + file + " -o " + asset, &output), 2) << output;
    EXPECT_FALSE(fs::exists(kMeshprep.folder() / asset));
    ASSERT_EQ(kMeshprep.run("build " + file + " --lenient -o " + asset, &output), 0) << output;
    EXPECT_NE(output.find(file + ": --lenient dropped 1 faces and 0 vertices (first: " + first),
              std::string::npos)
        << output;
    EXPECT_EQ(kMeshprep.run("info " + asset, &output), 0) << output;
    EXPECT_NE(output.find("4 triangles"), std::string::npos) << output;
    EXPECT_NE(output.find("closed"), std::string::npos) << output;
  }
}

TEST(CliConventions, QuietPrintsNothingButErrors) {
  std::string output;
  EXPECT_EQ(kLutgen.run("-q bake atan2cube -n 8 -o quiet.exr", &output), 0);
  EXPECT_EQ(output, "");
  EXPECT_TRUE(fs::exists(kLutgen.folder() / "quiet.exr"));
  // Warnings are silenced too (this scene has no lights), errors are not.
  std::ofstream(kMeshprep.folder() / "box.obj")
      << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  EXPECT_EQ(kMeshprep.run("build box.obj -o quiet -q", &output), 0);
  EXPECT_EQ(output, "");
  EXPECT_EQ(kMeshprep.run("build missing.obj -o quiet -q", &output), 2);
  EXPECT_NE(output.find("missing.obj"), std::string::npos);
  build_courtyard_for_wedgeview();
  EXPECT_EQ(kWedgeview.run("--headless courtyard.glb --size 8x6 -q", &output), 0);
  EXPECT_EQ(output, "");
}

TEST(CliConventions, VersionHelpAndDidYouMean) {
  std::string output;
  EXPECT_EQ(kLutgen.run("--version", &output), 0);
  EXPECT_EQ(output, "wedgebake lutgen " WEDGE_VERSION "\n");
  EXPECT_EQ(kMeshprep.run("--version", &output), 0);
  EXPECT_EQ(output, "wedgebake meshprep " WEDGE_VERSION "\n");
  EXPECT_EQ(kWedgeview.run("--version", &output), 0);
  EXPECT_EQ(output, "wedgebake wedgeview " WEDGE_VERSION "\n");
  EXPECT_EQ(kWedgeview.run("--help", &output), 0);
  EXPECT_NE(output.find("wedgeview bench SCENE.glb"), std::string::npos) << output;

  EXPECT_EQ(kLutgen.run("bak sphere3d", &output), 1);
  EXPECT_NE(output.find("unknown command 'bak'; did you mean 'bake'?"), std::string::npos)
      << output;
  EXPECT_EQ(kLutgen.run("bake sphere3 -o t.exr", &output), 1);
  EXPECT_NE(output.find("did you mean 'sphere3d'?"), std::string::npos) << output;
  EXPECT_EQ(kMeshprep.run("biuld x.obj", &output), 1);
  EXPECT_NE(output.find("did you mean 'build'?"), std::string::npos) << output;
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o out --jsn r.json", &output), 1);
  EXPECT_NE(output.find("unknown flag '--jsn'; did you mean '--json'?"), std::string::npos)
      << output;
  EXPECT_EQ(kWedgeview.run("bnech x.glb", &output), 1);
  EXPECT_NE(output.find("unknown command 'bnech'; did you mean 'bench'?"), std::string::npos)
      << output;
  EXPECT_EQ(kWedgeview.run("x.glb --headles", &output), 1);
  EXPECT_NE(output.find("did you mean '--headless'?"), std::string::npos) << output;

  // Mistyped values get the nearest valid one too.
  EXPECT_EQ(kLutgen.run("bake sphere3d --param angle-sortd -n 8 -o t.exr", &output), 1);
  EXPECT_NE(output.find("'angle-sortd' (did you mean 'angle-sorted'?)"), std::string::npos)
      << output;
  EXPECT_EQ(kLutgen.run("bake ama4d --light rct -n 4 -o t.exr", &output), 1);
  EXPECT_NE(output.find("(did you mean 'rect'?)"), std::string::npos) << output;
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o out --shadow-lod aut", &output), 1);
  EXPECT_NE(output.find("(did you mean 'auto'?)"), std::string::npos) << output;
  EXPECT_EQ(kWedgeview.run("--headless '" + kCourtyard + "' --method wedge-fusd", &output), 1);
  EXPECT_NE(output.find("(did you mean 'wedge-fused'?)"), std::string::npos) << output;
}

// A refused command line says which tool refused it and how that (sub)command is used.
TEST(CliConventions, ARefusedCommandLineIsPrefixedAndEndsWithItsUsage) {
  std::string output;
  EXPECT_EQ(kMeshprep.run("", &output), 1);
  EXPECT_EQ(output.rfind("meshprep: error: ", 0), 0u) << output;
  EXPECT_NE(output.find("usage: meshprep COMMAND [OPTIONS] (commands: build, info, check, plan)"),
            std::string::npos)
      << output;
  EXPECT_EQ(kLutgen.run("bake", &output), 1);
  EXPECT_EQ(output.rfind("lutgen: error: ", 0), 0u) << output;
  EXPECT_NE(output.find("usage: lutgen bake COMMAND"), std::string::npos) << output;
  EXPECT_EQ(kMeshprep.run("build", &output), 1);
  EXPECT_NE(output.find("usage: meshprep build [OPTIONS]"), std::string::npos) << output;
  EXPECT_EQ(kWedgeview.run("", &output), 1);
  EXPECT_EQ(output.rfind("wedgeview: error: ", 0), 0u) << output;
}

// Help shows each option as a user types it: no parser internals (a negated flag's
// "{false}", an enum's "ENUM:value in {fail->0,...}").
TEST(CliConventions, HelpTextShowsNoParserNoise) {
  const std::vector<std::pair<const CliRunner*, std::string>> commands = {
      {&kLutgen, ""},           {&kLutgen, "bake sphere3d"},
      {&kLutgen, "bake ama4d"}, {&kLutgen, "bake atan2cube"},
      {&kLutgen, "verify"},     {&kLutgen, "fit"},
      {&kLutgen, "compare"},    {&kLutgen, "chart"},
      {&kMeshprep, ""},         {&kMeshprep, "build"},
      {&kMeshprep, "check"},    {&kMeshprep, "info"},
      {&kMeshprep, "plan"},     {&kWedgeview, ""},
      {&kWedgeview, "bench"}};
  for (const auto& [tool, command] : commands) {
    std::string output;
    ASSERT_EQ(tool->run(command + " --help", &output), 0) << command;
    for (const char* noise : {"{false}", "{true}", "ENUM", "->"})
      EXPECT_EQ(output.find(noise), std::string::npos) << command << ": " << noise << "\n"
                                                       << output;
  }
  std::string build_help;
  ASSERT_EQ(kMeshprep.run("build --help", &build_help), 0);
  EXPECT_NE(build_help.find("--on-open TEXT:{slab,fail,skip,open}=slab"), std::string::npos)
      << build_help;
}

// The lines of a run's output, split at carriage returns (progress redraws) and newlines.
std::vector<std::string> progress_lines(const std::string& output) {
  std::vector<std::string> lines;
  std::string line;
  for (char c : output) {
    if (c == '\r' || c == '\n') {
      if (!line.empty()) lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// The percentages a progress line showed for `label`, in order.
std::vector<int> percentages(const std::vector<std::string>& lines, const std::string& label) {
  std::vector<int> shown;
  for (const std::string& line : lines) {
    if (line.rfind(label + ": [", 0) != 0) continue;
    shown.push_back(std::stoi(line.substr(line.find(']') + 1)));
  }
  return shown;
}

size_t count_containing(const std::vector<std::string>& lines, const std::string& text) {
  return static_cast<size_t>(std::count_if(lines.begin(), lines.end(), [&](const std::string& l) {
    return l.find(text) != std::string::npos;
  }));
}

// Progress (WEDGE_PROGRESS=always stands in for a terminal): one line per stage, ended once
// by "done in"; percentages that only rise; a nested task (a bake inside fit, a caster's
// stage inside a build) shown after its owner's figures, never with a line of its own.
TEST(CliConventions, ProgressShowsOneLinePerStageThatOnlyMovesForward) {
  const std::string force = "WEDGE_PROGRESS=always ";
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o progress_assets", &output, force), 0)
      << output;
  std::vector<std::string> lines = progress_lines(output);
  for (const char* stage : {"import", "casters", "loops", "encode", "write"}) {
    const std::string label = std::string("meshprep courtyard.gltf: ") + stage;
    EXPECT_EQ(count_containing(lines, label + ": done in "), 1u) << stage << "\n" << output;
  }
  EXPECT_EQ(count_containing(lines, "done in"), 5u) << output;
  EXPECT_GT(count_containing(lines, "casters: ["), 0u) << output;
  EXPECT_GT(count_containing(lines, " | mesh 'ring': adjacency: "), 0u) << output;
  const std::vector<int> casters = percentages(lines, "meshprep courtyard.gltf: casters");
  ASSERT_FALSE(casters.empty());
  EXPECT_TRUE(std::is_sorted(casters.begin(), casters.end())) << output;
  EXPECT_EQ(casters.back(), 100);

  ASSERT_EQ(kLutgen.run("fit --max-error 0.01 -o progress_fit", &output, force), 0) << output;
  lines = progress_lines(output);
  EXPECT_EQ(count_containing(lines, "done in"), 1u) << output;
  EXPECT_EQ(count_containing(lines, "fit: done in "), 1u) << output;
  EXPECT_GT(count_containing(lines, " | bake sphere3d thesis: ["), 0u) << output;
  const std::vector<int> fit = percentages(lines, "fit");
  EXPECT_TRUE(std::is_sorted(fit.begin(), fit.end())) << output;

  build_courtyard_for_wedgeview();
  ASSERT_EQ(kWedgeview.run("--headless courtyard.glb --method reference --samples 2 --size 32x24",
                           &output, force),
            0)
      << output;
  lines = progress_lines(output);
  EXPECT_EQ(count_containing(lines, "reference: light sun: done in "), 1u) << output;
  EXPECT_EQ(count_containing(lines, "reference: light lamp: done in "), 1u) << output;

  // Not a terminal, or -q: no progress at all.
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o progress_assets", &output), 0);
  EXPECT_EQ(output.find("done in"), std::string::npos) << output;
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o progress_assets -q", &output, force), 0);
  EXPECT_EQ(output, "");
}

// Without --method, wedgeview draws soft shadows (wedge-batched), and its help says why.
TEST(CliConventions, WedgeviewDrawsSoftShadowsByDefault) {
  build_courtyard_for_wedgeview();
  std::string output;
  ASSERT_EQ(kWedgeview.run("--headless courtyard.glb --size 16x12 --json default.json", &output), 0)
      << output;
  EXPECT_EQ(testing::read_json(kWedgeview.folder() / "default.json")["method"], "wedge-batched");
  EXPECT_NE(output.find("courtyard.glb: wedge-batched,"), std::string::npos) << output;
  ASSERT_EQ(kWedgeview.run("--help", &output), 0);
  EXPECT_NE(output.find("the default, wedge-batched, is soft"), std::string::npos) << output;
}

}  // namespace
}  // namespace wedge
