// The sector-triangle ama4d layout (docs/tables.md section 3): its triangle term against
// the identity E = sigma (S - T), its sector table against exact sector measures, its
// lookups against exact E, and its convergence against the endpoints layout, for the
// disk, the rectangle and the bundled softbox texture.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>

#include "core/errors.h"
#include "formats/exr_table.h"
#include "lutgen/ama4d.h"
#include "lutgen/light_shape.h"
#include "lutgen/verify.h"
#include "scratch_folder.h"

namespace wedge {
namespace {

VerifyOptions points(size_t count) {
  VerifyOptions options;
  options.random_points = count;
  return options;
}

std::unique_ptr<LightShape> softbox() {
  const LightTexture texture = load_light_texture(WEDGE_DATA_DIR "/textures/softbox.png");
  return make_light_shape("textured", &texture);
}

glm::dvec2 random_in(std::mt19937_64& random, const LightShape& shape) {
  std::uniform_real_distribution<double> unit(-1, 1);
  while (true) {
    const glm::dvec2 p(unit(random), unit(random));
    if (shape.name() != "disk" || glm::length(p) <= 1) return p;
  }
}

// The direct triangle measures (the disk's closed form, the square's polygon measure)
// equal the base identity sigma (S - E) inside the light, and are antisymmetric.
TEST(SectorTriangle, TriangleTermsMatchTheSectorMinusEIdentity) {
  std::vector<std::unique_ptr<LightShape>> shapes;
  shapes.push_back(make_light_shape("disk", nullptr));
  shapes.push_back(make_light_shape("rect", nullptr));
  shapes.push_back(softbox());
  std::mt19937_64 random(3);
  for (const auto& shape : shapes) {
    for (int trial = 0; trial < 2000; ++trial) {
      const glm::dvec2 a = random_in(random, *shape), b = random_in(random, *shape);
      EXPECT_NEAR(shape->triangle_fraction(a, b), shape->LightShape::triangle_fraction(a, b), 1e-12)
          << shape->name();
      EXPECT_EQ(shape->triangle_fraction(a, b), -shape->triangle_fraction(b, a));
    }
    // Continuous at the singular places of E: an endpoint at O, O on the line.
    EXPECT_EQ(shape->triangle_fraction({0, 0}, {0.5, 0.2}), 0.0);
    EXPECT_NEAR(shape->triangle_fraction({0.5, 0.2}, {-0.5, -0.2 + 1e-9}), 0.0, 1e-9);
  }
  // The disk's is the triangle's area over pi.
  EXPECT_NEAR(shapes[0]->triangle_fraction({1, 0}, {0, 1}), 0.5 / std::numbers::pi, 1e-15);
  EXPECT_NEAR(shapes[1]->triangle_fraction({1, 0}, {0, 1}), 0.5 / 4, 1e-15);
}

TEST(SectorTriangle, SectorTableIsTheCumulativeSectorMeasure) {
  const std::unique_ptr<LightShape> light = softbox();
  const std::vector<float> f = bake_sector_cumulative(*light);
  ASSERT_EQ(f.size(), static_cast<size_t>(kAma4dSectorNodes));
  EXPECT_EQ(f.front(), 0.0f);
  EXPECT_EQ(f.back(), 1.0f);
  const auto direction = [](int k) {
    const double t = -std::numbers::pi + 2 * std::numbers::pi * k / (kAma4dSectorNodes - 1);
    return glm::dvec2(std::cos(t), std::sin(t));
  };
  // F between nodes 256 apart (a quarter turn) is the exact sector measure between them.
  for (int k = 0; k + 256 < kAma4dSectorNodes; k += 64) {
    EXPECT_NEAR(f[k + 256] - f[k], light->sector_fraction(direction(k), direction(k + 256)), 1e-6);
  }
  // The rectangle's quarter turns from a corner hold a quarter each.
  const std::vector<float> rect = bake_sector_cumulative(RectLight());
  for (int k = 128; k < kAma4dSectorNodes; k += 256)
    EXPECT_NEAR(rect[k], (k / 256 + 0.5) / 4, 1e-6);
}

TEST(SectorTriangle, NodeTexelsHoldTheTriangleTermAndLookupsAreExactThere) {
  const RectLight rect;
  const int n = 5;
  const Ama4dTable table =
      bake_ama4d(rect, n, PixelStorage::full_float, Ama4dLayout::sector_triangle);
  for (int i1 = 0; i1 < n; ++i1)
    for (int j1 = 0; j1 < n; ++j1)
      for (int i2 = 0; i2 < n; ++i2)
        for (int j2 = 0; j2 < n; ++j2) {
          const glm::dvec2 a(ama4d_grid_node(i1, n), ama4d_grid_node(j1, n));
          const glm::dvec2 b(ama4d_grid_node(i2, n), ama4d_grid_node(j2, n));
          const size_t pixel = static_cast<size_t>(j1 * n + j2) * n * n + (i1 * n + i2);
          EXPECT_NEAR(table.coverage[pixel], rect.triangle_fraction(a, b), 1e-7);
          EXPECT_NEAR(table.lookup(a, b), rect.edge_term(a, b), 2e-6);
        }
  EXPECT_EQ(ama4d_grid_node(0, n), -1.0);
  EXPECT_EQ(ama4d_grid_node(n - 1, n), 1.0);
}

// The target: max error (random and adversarial points) at most 1/256 within
// 2 MiB for disk, rect and the softbox; the endpoints layout stays near 0.2 at any size.
TEST(SectorTriangle, MeetsOneIn256WithinTwoMebibytes) {
  const DiskLight disk;
  const RectLight rect;
  for (const LightShape* shape :
       {static_cast<const LightShape*>(&disk), static_cast<const LightShape*>(&rect)}) {
    const VerifyReport small =
        verify_ama4d(bake_ama4d(*shape, 4, PixelStorage::half, Ama4dLayout::sector_triangle),
                     *shape, points(100000));
    EXPECT_LE(small.max_error(), 1.0 / 256) << shape->name();
    // The uniform lights' T is multilinear in the four coordinates, so what remains is
    // storage rounding and the 8-bit filter weights.
    EXPECT_LE(small.max_error(), 5e-4) << shape->name();
    const VerifyReport baseline =
        verify_ama4d(bake_ama4d(*shape, 32, PixelStorage::half), *shape, points(100000));
    EXPECT_GT(baseline.max_error(), 0.15) << shape->name();
  }
  const std::unique_ptr<LightShape> light = softbox();
  const Ama4dTable table = bake_ama4d(*light, 31, PixelStorage::half, Ama4dLayout::sector_triangle);
  const VerifyReport report = verify_ama4d(table, *light, points(400000));
  EXPECT_LE(report.bytes, size_t(2) << 20);
  EXPECT_LE(report.max_error(), 1.0 / 256);
  // It converges: a coarser table is several times worse.
  const VerifyReport coarse =
      verify_ama4d(bake_ama4d(*light, 12, PixelStorage::half, Ama4dLayout::sector_triangle), *light,
                   points(100000));
  EXPECT_GT(coarse.max_error(), 3 * report.max_error());
}

// Exact ties, which the symbolic rule of docs/coverage.md section 1 decides: O on the
// segment takes the half-plane right of A->B, for either order of the endpoints. The
// texture is lopsided, so the two half-planes differ.
TEST(SectorTriangle, TiesTakeTheLimitingValues) {
  const LightTexture lopsided{4, 3, {1, 2, 3, 4, 0.5, 6, 1, 2, 9, 1, 0.2, 3}};
  const std::unique_ptr<LightShape> light = make_light_shape("textured", &lopsided);
  const Ama4dTable table =
      bake_ama4d(*light, 9, PixelStorage::full_float, Ama4dLayout::sector_triangle);
  for (const glm::dvec2 a :
       {glm::dvec2(0.7, 0), glm::dvec2(0, -0.4), glm::dvec2(-0.5, -0.5), glm::dvec2(-1, 0)}) {
    EXPECT_GT(std::abs(light->edge_term(a, -a) - light->edge_term(-a, a)), 0.05);
    EXPECT_NEAR(table.lookup(a, -a), light->edge_term(a, -a), 2e-4);
    EXPECT_NEAR(table.lookup(-a, a), light->edge_term(-a, a), 2e-4);
    EXPECT_EQ(table.lookup(a, 0.5 * a), 0.0);
    EXPECT_EQ(table.lookup({0, 0}, a), 0.0);
  }
}

TEST(SectorTriangle, RoundTripsThroughExrAndRefusesABrokenSectorTable) {
  const std::filesystem::path folder = testing::scratch_folder("wedge_sector_triangle_test");
  const Ama4dTable table =
      bake_ama4d(DiskLight(), 6, PixelStorage::half, Ama4dLayout::sector_triangle);
  const auto file = folder / "disk.exr";
  ExrTable image = ama4d_to_exr(table);
  EXPECT_EQ(image.attributes.param, "sector-triangle");
  write_exr_table(file, image);
  const Ama4dTable back = ama4d_from_exr(read_exr_table(file), file.string());
  EXPECT_EQ(back.layout, Ama4dLayout::sector_triangle);
  EXPECT_EQ(back.sector, table.sector);
  EXPECT_EQ(back.coverage, table.coverage);
  EXPECT_EQ(back.lookup({0.3, -0.2}, {-0.1, 0.8}), table.lookup({0.3, -0.2}, {-0.1, 0.8}));

  ExrTable missing = image;
  missing.attributes.float_vectors.clear();
  EXPECT_THROW(ama4d_from_exr(missing, "m.exr"), InputError);
  ExrTable short_table = image;
  short_table.attributes.float_vectors.begin()->second.resize(100);
  EXPECT_THROW(ama4d_from_exr(short_table, "s.exr"), InputError);
  ExrTable falling = image;
  std::vector<float>& values = falling.attributes.float_vectors.begin()->second;
  std::swap(values[10], values[20]);
  EXPECT_THROW(ama4d_from_exr(falling, "f.exr"), InputError);
  ExrTable unknown = image;
  unknown.attributes.param = "polar";
  try {
    ama4d_from_exr(unknown, "u.exr");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("wedge.param"), std::string::npos);
  }
  // A NaN in the header's table is refused by the reader itself.
  ExrTable nan = image;
  nan.attributes.float_vectors.begin()->second[5] = std::nanf("");
  write_exr_table(folder / "nan.exr", nan);
  EXPECT_THROW(read_exr_table(folder / "nan.exr"), InputError);
}

}  // namespace
}  // namespace wedge
