// The reference sampler that docs/tables.md gives for sector-triangle ama4d tables, run as
// written (tests/tools/tables_reference_sampler.py), against lutgen's own sampler: on
// random endpoints, and on the cases a natural reading of the rules gets wrong (A, B and
// O collinear, endpoints on the negative x axis with y = +0 and -0, endpoints at O).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "lutgen/ama4d.h"
#include "lutgen/light_shape.h"
#include "scratch_folder.h"

namespace wedge {
namespace {

// Endpoint pairs (ax, ay, bx, by): random ones in the light, then the degenerate ones.
std::vector<std::array<double, 4>> probe_points(const LightShape& shape) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<std::array<double, 4>> points;
  while (points.size() < 400) {
    const std::array<double, 4> p{unit(random), unit(random), unit(random), unit(random)};
    const bool inside = shape.name() != "disk" ||
                        (p[0] * p[0] + p[1] * p[1] <= 1 && p[2] * p[2] + p[3] * p[3] <= 1);
    if (inside) points.push_back(p);
  }
  const std::vector<std::array<double, 4>> degenerate = {
      {-0.5, 0.0, -0.7, -0.0},      // one ray, on the negative x axis: +pi and -pi
      {-0.7, -0.0, -0.5, 0.0},      // the same, the other way round
      {-0.6, 0.0, -0.2, 0.0},       // one ray at +pi
      {0.2, 0.3, 0.4, 0.6},         // one ray: A, B and O collinear on one side
      {0.4, 0.6, 0.2, 0.3},         // the same, B nearer O
      {0.3, 0.2, -0.6, -0.4},       // collinear with O between: the half-turn
      {-0.6, -0.4, 0.3, 0.2},       // the same, from the other side
      {-0.5, 0.0, 0.5, -0.0},       // across O on the x axis
      {0.0, 0.0, 0.4, 0.1},         // A at O
      {0.4, 0.1, 0.0, 0.0},         // B at O
      {-0.5, 1e-12, -0.5, -1e-12},  // either side of the cut, a hair apart
  };
  points.insert(points.end(), degenerate.begin(), degenerate.end());
  return points;
}

// E at `points` by the documentation's sampler, on `table`.
std::vector<double> documented_sampler(const Ama4dTable& table,
                                       const std::vector<std::array<double, 4>>& points) {
  const int side = table.n * table.n;
  nlohmann::json rows = nlohmann::json::array();
  for (int y = 0; y < side; ++y)
    rows.push_back(std::vector<float>(table.coverage.begin() + y * side,
                                      table.coverage.begin() + (y + 1) * side));
  const nlohmann::json input = {
      {"n", table.n}, {"coverage", rows}, {"sector", table.sector}, {"points", points}};
  const std::filesystem::path file = testing::scratch_folder("wedge_tables_doc") / "table.json";
  std::ofstream(file) << input.dump();
  const std::string command = "python3 '" WEDGE_TOOLS_DIR "/tables_reference_sampler.py' '" +
                              std::string(WEDGE_DOCS_DIR) + "/tables.md' '" + file.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::string output;
  char buffer[4096];
  while (size_t got = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, got);
  if (pclose(pipe) != 0) return {};
  return nlohmann::json::parse(output).get<std::vector<double>>();
}

TEST(TablesDoc, TheReferenceSamplerMatchesLutgensOnEveryLightAndEveryDegenerateCase) {
  for (const char* name : {"disk", "rect"}) {
    const std::unique_ptr<LightShape> shape = make_light_shape(name, nullptr);
    for (int n : {2, 5}) {
      SCOPED_TRACE(std::string(name) + " at N = " + std::to_string(n));
      const Ama4dTable table =
          bake_ama4d(*shape, n, PixelStorage::half, Ama4dLayout::sector_triangle);
      const std::vector<std::array<double, 4>> points = probe_points(*shape);
      const std::vector<double> documented = documented_sampler(table, points);
      ASSERT_EQ(documented.size(), points.size()) << "the documented sampler did not run";
      for (size_t i = 0; i < points.size(); ++i) {
        const auto& p = points[i];
        const double lutgen = table.lookup({p[0], p[1]}, {p[2], p[3]});
        EXPECT_NEAR(documented[i], lutgen, 1e-9)
            << "A = (" << p[0] << ", " << p[1] << "), B = (" << p[2] << ", " << p[3] << ")";
        // On the degenerate pairs, against the closed form: the readings that count the
        // cut at -pi wrongly give 1 there, where E is 0 or a half-turn's share.
        if (i >= 400) {
          EXPECT_NEAR(lutgen, shape->edge_term({p[0], p[1]}, {p[2], p[3]}), 1.0 / 256);
        }
      }
    }
  }
}

}  // namespace
}  // namespace wedge
