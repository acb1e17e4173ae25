// The baked tables: texel values against the closed forms, the GPU sampler against exact
// interpolation, and the measured accuracy against docs/accuracy.md.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "lutgen/ama4d.h"
#include "lutgen/atan2cube.h"
#include "lutgen/detail/texture_sampling.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/gnuplot.h"
#include "lutgen/sphere3d.h"
#include "lutgen/verify.h"
#include "scratch_folder.h"

namespace wedge {
namespace {

VerifyOptions quick(size_t points = 100000) {
  VerifyOptions options;
  options.random_points = points;
  return options;
}

TEST(Sphere3d, ThesisTexelsHoldTheClosedFormAtTheirCentres) {
  const Sphere3dDims dims{8, 6, 5};
  const Sphere3dTable table =
      bake_sphere3d(sphere3d_parameterization("thesis"), dims, PixelStorage::full_float);
  for (int i = 0; i < dims.n0; ++i) {
    for (int j = 0; j < dims.n1; ++j) {
      for (int k = 0; k < dims.n2; ++k) {
        const double d0 = (i + 0.5) / dims.n0, d1 = (j + 0.5) / dims.n1, d2 = (k + 0.5) / dims.n2;
        for (bool same : {true, false}) {
          // A lookup at the texel centre reads exactly that texel.
          EXPECT_NEAR(table.lookup(d0, d1, d2, same), sphere3d_exact(d0, d1, d2, same), 1e-7);
        }
      }
    }
  }
}

TEST(Sphere3d, AngleSortedNodesHoldTheClosedForm) {
  const Sphere3dDims dims{9, 9, 9};
  const Sphere3dTable table =
      bake_sphere3d(sphere3d_parameterization("angle-sorted"), dims, PixelStorage::full_float);
  for (int i = 0; i < dims.n0; ++i) {
    const double alpha = i / 8.0 * std::numbers::pi / 2;
    const double d0 = std::cos(alpha);
    if (d0 <= 1e-12 || d0 >= 1 - 1e-12) continue;
    for (int j = 0; j < 9; ++j) {
      for (int k = j; k < 9; ++k) {
        // Node (i, j, k) is the edge whose endpoints sit at angles j/8 and k/8 of alpha.
        const double d1 = d0 * std::tan(j / 8.0 * alpha);
        const double d2 = k == 8 ? 1.0 : d0 * std::tan(k / 8.0 * alpha);
        for (bool same : {true, false}) {
          EXPECT_NEAR(table.lookup(d0, d1, d2, same), sphere3d_exact(d0, d1, d2, same), 2e-6)
              << i << " " << j << " " << k << " " << same;
        }
      }
    }
  }
}

TEST(Sphere3d, SamplerInterpolatesTrilinearlyWithClampToEdge) {
  // Fill the table with a linear function of the texel index: trilinear filtering must
  // reproduce it exactly inside, and clamp-to-edge must hold it flat beyond the centres.
  Sphere3dDims dims{4, 5, 6};
  Sphere3dTable table =
      bake_sphere3d(sphere3d_parameterization("thesis"), dims, PixelStorage::full_float);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 4; ++i)
        table.diff[(k * 5 + j) * 4 + i] = static_cast<float>(i + 10 * j + 100 * k);
  table.subtexel_bits = 0;  // exact weights; the GPU's 8-bit snapping is tested below
  const auto linear = [](double t, int n) { return std::clamp(t * n - 0.5, 0.0, n - 1.0); };
  for (double t0 : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) {
    for (double t1 : {0.0, 0.21, 0.6, 1.0}) {
      for (double t2 : {0.05, 0.44, 0.99}) {
        const double expected = linear(t0, 4) + 10 * linear(t1, 5) + 100 * linear(t2, 6);
        EXPECT_NEAR(table.lookup(t0, t1, t2, false), expected, 1e-9);
      }
    }
  }
}

TEST(TextureSampling, GpuWeightsComeInStepsOf256th) {
  for (double t = 0; t <= 1; t += 0.0173) {
    // The position the two taps interpolate to, in texels.
    const auto position = [](const LinearTap& tap) {
      return (1 - tap.weight) * tap.first + tap.weight * tap.second;
    };
    const double expected = std::clamp(t * 7 - 0.5, 0.0, 6.0);
    const LinearTap tap = linear_tap(t, 7);
    EXPECT_EQ(tap.weight * 256, std::round(tap.weight * 256)) << t;
    EXPECT_NEAR(position(tap), expected, 1.0 / 512 + 1e-12) << t;
    EXPECT_NEAR(position(linear_tap(t, 7, 0)), expected, 1e-12) << t;
  }
  // Clamp-to-edge: both taps on the edge texel beyond the outer centres.
  EXPECT_EQ(linear_tap(0.0, 7).first, 0);
  EXPECT_EQ(linear_tap(0.0, 7).second, 0);
  EXPECT_EQ(linear_tap(1.0, 7).first, 6);
  EXPECT_EQ(linear_tap(1.0, 7).second, 6);
}

TEST(Sphere3d, AccuracyMatchesTheBaselinesAndTheGoal) {
  // docs/accuracy.md, 2 x 32^3 HALF: thesis RMS 0.0034, angle max 0.0147 / RMS 0.0008;
  // the goal at this budget is a max error of 1/256.
  const Sphere3dDims dims{32, 32, 32};
  const VerifyReport thesis = verify_sphere3d(
      bake_sphere3d(sphere3d_parameterization("thesis"), dims, PixelStorage::half), quick());
  const VerifyReport angle = verify_sphere3d(
      bake_sphere3d(sphere3d_parameterization("angle"), dims, PixelStorage::half), quick());
  const VerifyReport sorted = verify_sphere3d(
      bake_sphere3d(sphere3d_parameterization("angle-sorted"), dims, PixelStorage::half), quick());
  EXPECT_NEAR(thesis.random.rms, 0.0034, 0.0006);
  EXPECT_GT(thesis.max_error(), 0.19);  // the singular corner region no grid resolves
  EXPECT_NEAR(angle.max_error(), 0.0147, 0.0015);
  EXPECT_NEAR(angle.random.rms, 0.0008, 0.0002);
  EXPECT_LE(sorted.max_error(), 1.0 / 256);
  EXPECT_LE(sorted.max_error() * 16, thesis.max_error());
  EXPECT_EQ(sorted.bytes, 2u * 32 * 32 * 32 * 2);
}

TEST(Ama4d, TexelsHoldEOfTheClampedCentres) {
  const DiskLight disk;
  const int n = 6;
  const Ama4dTable table = bake_ama4d(disk, n, PixelStorage::full_float);
  const auto centre = [&](int i) { return ama4d_texel_centre(i, n); };
  for (int i1 = 0; i1 < n; ++i1)
    for (int j1 = 0; j1 < n; ++j1)
      for (int i2 = 0; i2 < n; ++i2)
        for (int j2 = 0; j2 < n; ++j2) {
          glm::dvec2 a(centre(i1), centre(j1)), b(centre(i2), centre(j2));
          if (glm::length(a) > 1) a /= glm::length(a);
          if (glm::length(b) > 1) b /= glm::length(b);
          const size_t pixel = static_cast<size_t>(j1 * n + j2) * n * n + (i1 * n + i2);
          EXPECT_NEAR(table.coverage[pixel], disk.edge_term(a, b), 1e-7);
          // The sampler at the centres reads that texel.
          EXPECT_NEAR(table.lookup({centre(i1), centre(j1)}, {centre(i2), centre(j2)}),
                      table.coverage[pixel], 1e-12);
        }
}

TEST(Ama4d, AccuracyMatchesTheBaseline) {
  // docs/accuracy.md: disk 32^4 nearest A / bilinear B: max 0.228, RMS 0.0088.
  const VerifyReport report =
      verify_ama4d(bake_ama4d(DiskLight(), 32, PixelStorage::half), DiskLight(), quick());
  EXPECT_NEAR(report.random.rms, 0.0088, 0.0015);
  EXPECT_GT(report.random.max, 0.1);
  EXPECT_LT(report.random.max, 0.3);
}

TEST(Atan2Cube, TexelCentresAndFiltering) {
  const Atan2Cube cube = bake_atan2cube(32, PixelStorage::full_float);
  const VerifyReport report = verify_atan2cube(cube, quick(50000));
  // Away from the cut and the poles bilinear error is second order in the texel size.
  EXPECT_LT(report.random.max, 0.02);
  EXPECT_LT(report.adversarial.max, 0.01);
  // Directions along the axes (texel corners for even N) still interpolate sensibly.
  EXPECT_NEAR(cube.lookup({1, 0.0001, 0.0001}), 0.5, 0.01);
  EXPECT_NEAR(cube.lookup({0, 1, 0.0001}), 0.75, 0.01);
  EXPECT_NEAR(cube.lookup({0.0001, -1, 0}), 0.25, 0.01);
}

TEST(VerifyReport, CountsAndStatisticsAreConsistent) {
  const VerifyReport report = verify_sphere3d(
      bake_sphere3d(sphere3d_parameterization("angle"), {16, 16, 16}, PixelStorage::half),
      quick(20000));
  EXPECT_EQ(report.random.count, 20000u);
  EXPECT_GT(report.adversarial.count, 1000u);
  EXPECT_LE(report.random.rms, report.random.max);
  EXPECT_LE(report.random.p999, report.random.max);
  EXPECT_NEAR(std::abs(report.random.worst_table - report.random.worst_exact), report.random.max,
              1e-12);
  const nlohmann::json json = report.to_json();
  EXPECT_EQ(json["kind"], "sphere3d");
  EXPECT_DOUBLE_EQ(json["maxAbsError"].get<double>(), report.max_error());
}

}  // namespace
}  // namespace wedge

namespace wedge {
namespace {

// Charts get their inputs through gnuplot -e: a variable reaches the script, a quote in a
// path survives gnuplot_string, and a script that fails (an undefined variable) is an
// OutputError with no PNG left behind.
TEST(Gnuplot, ScriptsReadTheirVariablesFromTheCommandLine) {
  EXPECT_EQ(gnuplot_string("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_words({"a", "b-c"}), "'a b-c'");
  const std::filesystem::path folder = testing::scratch_folder("gnuplot");
  const std::filesystem::path data = folder / "data 'quoted'.csv";
  write_text_atomically(data, "x,y\n1,2\n2,4\n");
  const std::filesystem::path png = folder / "chart.png";
  render_gnuplot(
      png,
      "set datafile separator ','\nif (scale != 2) exit status 7\nplot csv u 1:($2*scale) w lp",
      {{"csv", gnuplot_string(data.string())}, {"scale", "2"}});
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  const std::filesystem::path failed = folder / "failed.png";
  EXPECT_THROW(render_gnuplot(failed, "plot undefined_variable", {}), OutputError);
  EXPECT_THROW(render_gnuplot(failed, "if (scale != 2) exit status 7\nplot x", {{"scale", "3"}}),
               OutputError);
  EXPECT_FALSE(std::filesystem::exists(failed));
}

}  // namespace
}  // namespace wedge
