// The sector-triangle layout of ama4d (docs/tables.md section 3). For endpoints A, B in
// the light and sigma = +1 when B is counter-clockwise of A (or O lies on the segment),
// -1 otherwise:
//
//     E(A, B) = sigma (S(A, B) - T(A, B))
//
// S is the light's measure in the sector swept from ray OA to ray OB in the direction
// sigma, F(theta_B) - F(theta_A) modulo the whole light, from a 1D cumulative table F
// over the angle. T is the signed measure of the triangle (O, A, B). The parts of E that
// jump (where the line crosses O, and as an endpoint nears O) all live in S, which
// depends on the two angles alone and is looked up exactly up to F's interpolation; T is
// continuous, so its quadrilinear lookup converges as N grows. This follows the thesis's
// split of E into a sector and a triangle (thesis section 4.2.2's closed form is the same
// difference for the disk) and carries it to any light shape.
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

#include "lutgen/ama4d.h"
#include "lutgen/convex_polygon.h"
#include "lutgen/detail/texture_sampling.h"

namespace wedge {

namespace {

constexpr double kPi = std::numbers::pi;

// The texture coordinate of a node-aligned axis of n texels at s in [0, 1]: texel centres
// sit on the nodes s = k / (n - 1), so both ends of the range are stored exactly.
double node_coordinate(double s, int n) { return (0.5 + (n - 1) * std::clamp(s, 0.0, 1.0)) / n; }

glm::dvec2 sector_node_direction(int k) {
  const double theta = -kPi + 2 * kPi * k / (kAma4dSectorNodes - 1);
  return {std::cos(theta), std::sin(theta)};
}

}  // namespace

double ama4d_grid_node(int index, int n) { return -1.0 + 2.0 * index / (n - 1); }

std::vector<float> bake_sector_cumulative(const LightShape& shape) {
  const int m = kAma4dSectorNodes;
  std::vector<double> step(m - 1);
  tbb::parallel_for(0, m - 1, [&](int k) {
    step[k] = shape.sector_fraction(sector_node_direction(k), sector_node_direction(k + 1));
  });
  double total = 0;
  for (double s : step) total += s;
  // Normalized so that F(pi) = 1 exactly and a full turn wraps without a seam.
  std::vector<float> cumulative(m, 0.0f);
  double sum = 0;
  for (int k = 1; k < m; ++k) {
    sum += step[k - 1];
    cumulative[k] = static_cast<float>(k == m - 1 ? 1.0 : sum / total);
  }
  return cumulative;
}

double Ama4dTable::sector_cumulative(double theta) const {
  const int m = static_cast<int>(sector.size());
  const LinearTap tap = linear_tap(node_coordinate((theta + kPi) / (2 * kPi), m), m, subtexel_bits);
  return sector[tap.first] * (1 - tap.weight) + sector[tap.second] * tap.weight;
}

double Ama4dTable::sector_counter_clockwise(glm::dvec2 from, glm::dvec2 to) const {
  const double theta_from = std::atan2(from.y, from.x);
  const double theta_to = std::atan2(to.y, to.x);
  const double swept = sector_cumulative(theta_to) - sector_cumulative(theta_from);
  // The sweep's angle, in [0, 2 pi): past the cut at -pi when theta_to is below
  // theta_from. A counter-clockwise sweep between the endpoints of an edge is at most pi
  // (pi itself, give or take rounding, when O lies on the edge). Near 2 pi the two rays
  // are one: out of order by rounding, or one ray's -pi and +pi (atan2 of y = -0 and +0
  // on the negative x axis). That sector is empty.
  const bool crosses_cut = theta_to < theta_from;
  const double angle = theta_to - theta_from + (crosses_cut ? 2 * kPi : 0.0);
  if (angle > 1.5 * kPi) return 0.0;
  return crosses_cut ? swept + 1 : swept;
}

double Ama4dTable::triangle_term(glm::dvec2 a, glm::dvec2 b) const {
  const int side = n * n;
  const LinearTap ax = linear_tap(node_coordinate((a.x + 1) * 0.5, n), n, 0);
  const LinearTap ay = linear_tap(node_coordinate((a.y + 1) * 0.5, n), n, 0);
  const LinearTap bx = linear_tap(node_coordinate((b.x + 1) * 0.5, n), n, subtexel_bits);
  const LinearTap by = linear_tap(node_coordinate((b.y + 1) * 0.5, n), n, subtexel_bits);
  const auto tile = [&](int i1, int j1) {
    const auto at = [&](int i2, int j2) {
      return static_cast<double>(
          coverage[static_cast<size_t>(j1 * n + j2) * side + static_cast<size_t>(i1 * n + i2)]);
    };
    const double bottom =
        at(bx.first, by.first) * (1 - bx.weight) + at(bx.second, by.first) * bx.weight;
    const double top =
        at(bx.first, by.second) * (1 - bx.weight) + at(bx.second, by.second) * bx.weight;
    return bottom * (1 - by.weight) + top * by.weight;
  };
  const double bottom =
      tile(ax.first, ay.first) * (1 - ax.weight) + tile(ax.second, ay.first) * ax.weight;
  const double top =
      tile(ax.first, ay.second) * (1 - ax.weight) + tile(ax.second, ay.second) * ax.weight;
  return bottom * (1 - ay.weight) + top * ay.weight;
}

double Ama4dTable::lookup_sector_triangle(glm::dvec2 a, glm::dvec2 b) const {
  const glm::dvec2 origin(0.0, 0.0);
  if (a == origin || b == origin) return 0.0;  // docs/coverage.md section 1's limiting value
  // cross = 0 with O between A and B takes the counter-clockwise side, the half-plane
  // right of A->B, as the limiting values say.
  const bool counter_clockwise = cross(a, b) >= 0;
  const double swept =
      counter_clockwise ? sector_counter_clockwise(a, b) : -sector_counter_clockwise(b, a);
  const double difference = swept - triangle_term(a, b);
  return std::max(0.0, counter_clockwise ? difference : -difference);
}

}  // namespace wedge
