// E(A, B) and C(P) against independent references: exact clipping of fine polygons,
// closed-form areas, and the tiling identity of docs/coverage.md section 1.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <random>

#include "lutgen/cap_edge_term.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/loop_coverage.h"
#include "test_geometry.h"

namespace wedge {
namespace {

using testing::area_of;
using testing::clip_by_convex;
using testing::disk_polygon;

// mu(Q ∩ S ∩ H) by clipping a polygonal Q directly: the definition of E.
double edge_term_by_clipping(const Polygon2& q, glm::dvec2 a, glm::dvec2 b) {
  if (cross(a, b) < 0) std::swap(a, b);
  const glm::dvec2 d = b - a;
  Polygon2 region = clip(q, left_of_ray(a));
  region = clip(region, {{b.y, -b.x}, 0.0});
  region = clip(region, {{d.y, -d.x}, d.y * a.x - d.x * a.y});
  return area_of(region) / area_of(q);
}

glm::dvec2 random_point(std::mt19937_64& random, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  return {u(random), u(random)};
}

TEST(DiskEdgeTerm, MatchesClippedFinePolygon) {
  const Polygon2 disk = disk_polygon(4096);
  const DiskLight light;
  std::mt19937_64 random(1);
  for (int trial = 0; trial < 400; ++trial) {
    const glm::dvec2 a = random_point(random, 1.6);
    const glm::dvec2 b = random_point(random, 1.6);
    EXPECT_NEAR(light.edge_term(a, b), edge_term_by_clipping(disk, a, b), 2e-6)
        << "A=(" << a.x << "," << a.y << ") B=(" << b.x << "," << b.y << ")";
  }
}

TEST(DiskEdgeTerm, IsSymmetricAndRotationInvariant) {
  const DiskLight light;
  std::mt19937_64 random(2);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec2 a = random_point(random, 1.2);
    const glm::dvec2 b = random_point(random, 1.2);
    const double angle = 0.37 * trial;
    const auto rotate = [&](glm::dvec2 p) {
      return glm::dvec2(std::cos(angle) * p.x - std::sin(angle) * p.y,
                        std::sin(angle) * p.x + std::cos(angle) * p.y);
    };
    const double e = light.edge_term(a, b);
    EXPECT_NEAR(e, light.edge_term(b, a), 1e-14);
    EXPECT_NEAR(e, light.edge_term(rotate(a), rotate(b)), 1e-12);
    EXPECT_GE(e, 0.0);
    EXPECT_LE(e, 0.5);
  }
}

TEST(DiskEdgeTerm, LimitingValuesOfTheContract) {
  const DiskLight light;
  EXPECT_EQ(light.edge_term({0.3, 0.2}, {0.3, 0.2}), 0.0);           // A = B
  EXPECT_EQ(light.edge_term({0, 0}, {0.5, 0.2}), 0.0);               // A = O
  EXPECT_EQ(light.edge_term({0.5, 0.2}, {0, 0}), 0.0);               // B = O
  EXPECT_DOUBLE_EQ(light.edge_term({-0.5, -0.5}, {0.7, 0.7}), 0.5);  // O between A and B
  EXPECT_EQ(light.edge_term({0.2, 0.2}, {0.7, 0.7}), 0.0);           // O on L, outside
  EXPECT_EQ(light.edge_term({-2, 1.0}, {2, 1.0}), 0.0);              // d0 = 1: tangent line
  // The whole chord at d0 = 0.6: segment area = (acos(d0) - d0 sqrt(1-d0^2)) / pi.
  const double d0 = 0.6;
  EXPECT_NEAR(light.edge_term({-3, d0}, {3, d0}),
              (std::acos(d0) - d0 * std::sqrt(1 - d0 * d0)) / std::numbers::pi, 1e-15);
}

// The solid angle beyond the edge inside the cap, by Simpson quadrature over the azimuth
// of cos(theta_edge) - cos(theta_max): the integrand before the antiderivative was taken.
double cap_term_by_quadrature(double d0, double a, double b, double t) {
  const double h = std::sqrt(1 - d0 * d0);
  const double psi_a = std::atan2(std::clamp(std::min(a, b), -h, h), d0);
  const double psi_b = std::atan2(std::clamp(std::max(a, b), -h, h), d0);
  const double cos_max = 1 / std::sqrt(1 + t * t);
  const int n = 4000;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double psi = psi_a + (psi_b - psi_a) * i / n;
    const double tan_edge = d0 * t / std::cos(psi);
    const double f = 1 / std::sqrt(1 + tan_edge * tan_edge) - cos_max;
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * (psi_b - psi_a) / n / 3 / (2 * std::numbers::pi * (1 - cos_max));
}

TEST(CapEdgeTerm, MatchesQuadratureAndTendsToTheDisk) {
  for (double t : {0.01, 0.2, 0.6, 1.5, 4.0}) {
    for (double d0 : {0.0, 0.02, 0.3, 0.75, 0.98}) {
      for (const auto& [a, b] : {std::pair{-0.5, 0.7}, std::pair{0.1, 0.4}, std::pair{-3.0, 3.0},
                                 std::pair{0.9, -0.2}}) {
        const double closed = cap_edge_term(d0, a, b, t);
        EXPECT_NEAR(closed, cap_term_by_quadrature(d0, a, b, t), 1e-8)
            << t << " " << d0 << " " << a << " " << b;
        EXPECT_NEAR(cap_edge_term<float>(static_cast<float>(d0), static_cast<float>(a),
                                         static_cast<float>(b), static_cast<float>(t)),
                    closed, 2e-6);
        // Small cones are flat: the disk's closed form is the limit.
        EXPECT_NEAR(cap_edge_term(d0, a, b, 1e-5), disk_edge_term(d0, a, b), 1e-9);
      }
    }
  }
}

TEST(CapEdgeTerm, LoopCoverageOfTheCap) {
  const CapLight cap(0.8);
  EXPECT_NEAR(exact_loop_coverage({{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}, cap), 1.0, 1e-12);
  EXPECT_NEAR(exact_loop_coverage({{-3, 0}, {3, 0}, {3, 3}, {-3, 3}}, cap), 0.5, 1e-12);
  EXPECT_NEAR(exact_loop_coverage({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, cap), 0.25, 1e-12);
  // A strip |y| < 0.3 holds more of the cap than of the flat disk: the cap's measure
  // concentrates towards its axis (solid angle ~ cos^3 of the plane's area element).
  const Polygon2 strip = {{-3, -0.3}, {3, -0.3}, {3, 0.3}, {-3, 0.3}};
  EXPECT_GT(exact_loop_coverage(strip, cap), exact_loop_coverage(strip, DiskLight()) + 0.01);
}

TEST(RectEdgeTerm, ClosedFormCases) {
  const RectLight light;
  // Edge y = 0.5 across the whole square: the sector covers [-1,1] x [0.5,1]: area 1.
  EXPECT_NEAR(light.edge_term({-1, 0.5}, {1, 0.5}), 0.25, 1e-15);
  // Edge from (0,0.5) to (1,0.5): sector between x = 0 and the ray to (1, 0.5) beyond
  // y = 0.5: triangle-free region {0 <= x <= 2y, 0.5 <= y <= 1} ∩ square = area 0.5.
  EXPECT_NEAR(light.edge_term({0, 0.5}, {1, 0.5}), 0.5 / 4, 1e-15);
  EXPECT_NEAR(light.edge_term({-0.5, -0.5}, {0.5, 0.5}), 0.5, 1e-15);
}

TEST(RectEdgeTerm, MatchesDefinition) {
  const RectLight light;
  std::mt19937_64 random(3);
  for (int trial = 0; trial < 300; ++trial) {
    const glm::dvec2 a = random_point(random, 1.5);
    const glm::dvec2 b = random_point(random, 1.5);
    EXPECT_NEAR(light.edge_term(a, b), edge_term_by_clipping(unit_square(), a, b), 1e-13);
  }
}

LightTexture checker_texture(int width, int height) {
  LightTexture texture;
  texture.width = width;
  texture.height = height;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) texture.texels.push_back(((r * 7 + c * 3) % 5) + 0.25 * r);
  }
  return texture;
}

// Brute force: every texel clipped exactly against the region, no summed-area table.
double textured_fraction_brute(const LightTexture& texture, const Polygon2& region) {
  double measure = 0, total = 0;
  for (int r = 0; r < texture.height; ++r) {
    for (int c = 0; c < texture.width; ++c) {
      const double x0 = -1 + 2.0 * c / texture.width, x1 = -1 + 2.0 * (c + 1) / texture.width;
      const double y1 = 1 - 2.0 * r / texture.height, y0 = 1 - 2.0 * (r + 1) / texture.height;
      const Polygon2 texel = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      // The region is the subject (any simple polygon), the convex texel the window.
      measure += area_of(clip_by_convex(region, texel)) * texture.at(c, r);
      total += area_of(texel) * texture.at(c, r);
    }
  }
  return measure / total;
}

TEST(TexturedEdgeTerm, UniformTextureEqualsRect) {
  LightTexture flat;
  flat.width = 7;
  flat.height = 5;
  flat.texels.assign(35, 2.5);
  const TexturedLight textured(flat);
  const RectLight rect;
  std::mt19937_64 random(4);
  for (int trial = 0; trial < 300; ++trial) {
    const glm::dvec2 a = random_point(random, 1.3);
    const glm::dvec2 b = random_point(random, 1.3);
    EXPECT_NEAR(textured.edge_term(a, b), rect.edge_term(a, b), 1e-12);
  }
}

// The Green's-theorem measure (light_shape.cpp) against clipping the region to every
// texel: random convex regions, regions cut exactly along texel lines and through texel
// corners, both orientations, and a non-convex (L-shaped) region.
TEST(TexturedEdgeTerm, GreensTheoremMatchesPerTexelClipping) {
  const LightTexture texture = checker_texture(9, 6);
  const TexturedLight light(texture);
  std::mt19937_64 random(5);
  const auto check = [&](Polygon2 region) {
    if (region.size() < 3) return;
    EXPECT_NEAR(light.fraction_of(region), textured_fraction_brute(texture, region), 1e-12);
    std::reverse(region.begin(), region.end());
    EXPECT_NEAR(light.fraction_of(region), textured_fraction_brute(texture, region), 1e-12);
  };
  for (int trial = 0; trial < 200; ++trial) {
    Polygon2 region = unit_square();
    // A random convex region: the square cut by three random half-planes.
    for (int cut = 0; cut < 3; ++cut) {
      const glm::dvec2 n = glm::normalize(random_point(random, 1.0) + glm::dvec2(1e-9));
      region = clip(region, {n, std::uniform_real_distribution<double>(-0.8, 0.3)(random)});
    }
    check(region);
  }
  // Cuts along column and row lines (x = -1 + 2i/9, y = 1 - 2j/6), and diagonals through
  // texel corners: every boundary piece starts or ends exactly on a texel line.
  for (int i = 1; i < 9; ++i) check(clip(unit_square(), {{1.0, 0.0}, -1.0 + 2.0 * i / 9}));
  for (int j = 1; j < 6; ++j) check(clip(unit_square(), {{0.0, -1.0}, -(1.0 - 2.0 * j / 6)}));
  for (int i = 0; i <= 9; ++i) {
    const glm::dvec2 corner(-1.0 + 2.0 * i / 9, 1.0 - 2.0 * (i % 7) / 6);
    const glm::dvec2 n = glm::normalize(glm::dvec2(1.0, 1.5));
    check(clip(unit_square(), {n, -glm::dot(n, corner)}));
  }
  check({{-0.9, -0.8}, {0.8, -0.8}, {0.8, 0.1}, {0.2, 0.1}, {0.2, 0.9}, {-0.9, 0.9}});
}

// Loops: C(P) against the covered fraction of the light measured by clipping.
double covered_fraction_convex(const Polygon2& q, Polygon2 loop) {
  if (signed_area(loop) < 0) std::reverse(loop.begin(), loop.end());
  return area_of(clip_by_convex(q, loop)) / area_of(q);
}

TEST(LoopCoverage, ConvexLoopsEqualCoveredArea) {
  const Polygon2 disk = disk_polygon(4096);
  const DiskLight disk_light;
  const RectLight rect_light;
  std::mt19937_64 random(6);
  for (int trial = 0; trial < 300; ++trial) {
    // A random triangle or quad, then made convex via its hull order (a triangle is).
    Polygon2 loop = {random_point(random, 1.5), random_point(random, 1.5),
                     random_point(random, 1.5)};
    if (trial % 2) std::reverse(loop.begin(), loop.end());
    EXPECT_NEAR(exact_loop_coverage(loop, disk_light), covered_fraction_convex(disk, loop), 3e-6);
    EXPECT_NEAR(exact_loop_coverage(loop, rect_light), covered_fraction_convex(unit_square(), loop),
                1e-12);
  }
}

TEST(LoopCoverage, NonConvexLoopEqualsSumOfItsTriangles) {
  // An L-shaped hexagon (reflex vertex at (0.2, 0.1)) in both orientations.
  Polygon2 loop = {{-0.9, -0.8}, {0.8, -0.8}, {0.8, 0.1}, {0.2, 0.1}, {0.2, 0.9}, {-0.9, 0.9}};
  const RectLight light;
  // Exact area of the L inside the square: 1.7*0.9 + 1.1*0.8.
  const double expected = (1.7 * 0.9 + 1.1 * 0.8) / 4.0;
  for (double shift : {0.0, 0.13, -0.41}) {
    Polygon2 moved = loop;
    for (glm::dvec2& p : moved) p += glm::dvec2(shift, 0.5 * shift);
    const Polygon2 rect_l = {{-0.9, -0.8}, {0.8, -0.8}, {0.8, 0.1}, {-0.9, 0.1}};
    const Polygon2 rect_u = {{-0.9, 0.1}, {0.2, 0.1}, {0.2, 0.9}, {-0.9, 0.9}};
    Polygon2 lower = rect_l, upper = rect_u;
    for (glm::dvec2& p : lower) p += glm::dvec2(shift, 0.5 * shift);
    for (glm::dvec2& p : upper) p += glm::dvec2(shift, 0.5 * shift);
    const double covered = covered_fraction_convex(unit_square(), lower) +
                           covered_fraction_convex(unit_square(), upper);
    EXPECT_NEAR(exact_loop_coverage(moved, light), covered, 1e-12);
    std::reverse(moved.begin(), moved.end());
    EXPECT_NEAR(exact_loop_coverage(moved, light), covered, 1e-12);
    if (shift == 0.0) {
      EXPECT_NEAR(covered, expected, 1e-12);
    }
  }
}

// At exact ties the perturbed evaluation must equal the coverage just beside the tie.
void expect_continuous_at_tie(const Polygon2& loop, const LightShape& light) {
  const double at_tie = exact_loop_coverage(loop, light);
  for (const glm::dvec2 offset : {glm::dvec2(1e-9, 1e-18), glm::dvec2(1e-9, 0.0),
                                  glm::dvec2(0.0, 1e-9), glm::dvec2(-1e-9, -2e-9)}) {
    Polygon2 moved = loop;
    for (glm::dvec2& p : moved) p -= offset;  // moving the loop = moving O by +offset
    EXPECT_NEAR(at_tie, exact_loop_coverage(moved, light), 1e-7);
  }
}

TEST(LoopCoverage, ContinuousWhenAVertexProjectsOntoTheCentre) {
  const DiskLight disk;
  const RectLight rect;
  const Polygon2 square_corner_at_o = {{0, 0}, {1.5, 0}, {1.5, 1.5}, {0, 1.5}};
  const Polygon2 reflex_at_o = {{-1, -1}, {1, -1}, {1, 1}, {0, 0}, {-1, 1}};
  const Polygon2 triangle_corner_at_o = {{0, 0}, {0.4, -0.9}, {0.8, 0.3}};
  for (const Polygon2& loop : {square_corner_at_o, reflex_at_o, triangle_corner_at_o}) {
    expect_continuous_at_tie(loop, disk);
    expect_continuous_at_tie(loop, rect);
    Polygon2 reversed(loop.rbegin(), loop.rend());
    expect_continuous_at_tie(reversed, disk);
  }
  // The notch (0,0),(1,1),(-1,1) removes a quarter of the square and of the disk.
  EXPECT_NEAR(exact_loop_coverage(reflex_at_o, rect), 0.75, 1e-12);
  EXPECT_NEAR(exact_loop_coverage(reflex_at_o, disk), 0.75, 1e-12);
  // A square with its corner on O covers a quarter of the disk and of the square.
  EXPECT_NEAR(exact_loop_coverage({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, disk), 0.25, 1e-12);
  EXPECT_NEAR(exact_loop_coverage({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, rect), 0.25, 1e-12);
}

TEST(LoopCoverage, ContinuousWhenAnEdgeRunsThroughTheCentre) {
  const DiskLight disk;
  const Polygon2 half = {{-2, 0}, {2, 0}, {2, 2}, {-2, 2}};
  EXPECT_NEAR(exact_loop_coverage(half, disk), 0.5, 1e-12);
  expect_continuous_at_tie(half, disk);
  const Polygon2 diagonal = {{-1, -1}, {1, 1}, {-1, 1}};
  expect_continuous_at_tie(diagonal, disk);
  EXPECT_NEAR(exact_loop_coverage(diagonal, RectLight()), 0.5, 1e-12);
}

TEST(LoopCoverage, ClassificationAgreesWithSides) {
  // O inside a CCW triangle: winding 1; outside: 0; CW: -1.
  EXPECT_TRUE(classify_loop({{-1, -1}, {1, -1}, {0, 1}}).inside);
  EXPECT_EQ(classify_loop({{-1, -1}, {0, 1}, {1, -1}}).winding, -1);
  EXPECT_FALSE(classify_loop({{1, -1}, {2, -1}, {1.5, 1}}).inside);
  EXPECT_EQ(perturbed_side({1, 0}, {2, 0}), 1);  // O' = (eps, eps^2) above the x axis... left of +x
  EXPECT_EQ(perturbed_side({2, 0}, {1, 0}), -1);
  EXPECT_EQ(perturbed_side({0, 1}, {0, 2}), -1);  // O' right of an upward edge at x = 0
}

}  // namespace
}  // namespace wedge
