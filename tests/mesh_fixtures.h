// Closed test meshes built from their parametric definitions (outward, counter-clockwise),
// and independent geometric references: solid-angle winding numbers and segment tests.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "formats/mesh_import.h"

namespace wedge::testing {

using Vec3 = std::array<double, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm3(const Vec3& a) { return std::sqrt(dot3(a, a)); }

/// The axis-aligned box [lo, hi] as 12 outward triangles.
inline TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.positions.push_back({i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    mesh.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return mesh;
}

/// A torus about the z axis with tube radius `r` around the circle of radius `R`.
inline TriangleMesh torus_mesh(double R, double r, int nu, int nv) {
  TriangleMesh mesh;
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * std::numbers::pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = 2 * std::numbers::pi * j / nv;
      mesh.positions.push_back({(R + r * std::cos(v)) * std::cos(u),
                                (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  }
  auto at = [&](int i, int j) { return std::uint32_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return mesh;
}

/// A UV sphere of radius `radius` about `center` with poles on z.
inline TriangleMesh sphere_mesh(const Vec3& center, double radius, int rings, int segments) {
  TriangleMesh mesh;
  mesh.positions.push_back({center[0], center[1], center[2] - radius});
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings - std::numbers::pi / 2;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      mesh.positions.push_back({center[0] + radius * std::cos(theta) * std::cos(phi),
                                center[1] + radius * std::cos(theta) * std::sin(phi),
                                center[2] + radius * std::sin(theta)});
    }
  }
  mesh.positions.push_back({center[0], center[1], center[2] + radius});
  const auto top = std::uint32_t(mesh.positions.size() - 1);
  auto ring = [&](int i, int j) {
    return std::uint32_t(1 + (i - 1) * segments + (j + segments) % segments);
  };
  for (int j = 0; j < segments; ++j) mesh.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  }
  for (int j = 0; j < segments; ++j)
    mesh.triangles.push_back({top, ring(rings - 1, j), ring(rings - 1, j + 1)});
  return mesh;
}

/// `count` unconnected triangles, each within 0.05 of a point of the unit cube: the
/// unstructured soup on which repair used to take minutes. Deterministic in `seed`.
inline TriangleMesh random_soup(size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  TriangleMesh soup;
  for (std::uint32_t t = 0; t < count; ++t) {
    const Vec3 centre{unit(random), unit(random), unit(random)};
    for (int corner = 0; corner < 3; ++corner) {
      soup.positions.push_back({centre[0] + 0.05 * (unit(random) - 0.5),
                                centre[1] + 0.05 * (unit(random) - 0.5),
                                centre[2] + 0.05 * (unit(random) - 0.5)});
    }
    soup.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  return soup;
}

/// The winding number of the closed triangle soup (`positions`, `indices`) about `p`:
/// the sum of signed solid angles over 4 pi (Van Oosterom and Strackee 1983). It is an
/// integer only for a closed surface; zero-area triangles add nothing.
inline double winding_number(const std::vector<Vec3>& positions,
                             const std::vector<std::uint32_t>& indices, const Vec3& p) {
  double total = 0;
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const Vec3 a = sub(positions[indices[i]], p), b = sub(positions[indices[i + 1]], p),
               c = sub(positions[indices[i + 2]], p);
    const double la = norm3(a), lb = norm3(b), lc = norm3(c);
    const double numerator = dot3(a, cross3(b, c));
    const double denominator = la * lb * lc + dot3(a, b) * lc + dot3(a, c) * lb + dot3(b, c) * la;
    total += 2 * std::atan2(numerator, denominator);
  }
  return total / (4 * std::numbers::pi);
}

/// +1 / -1 when the open segment (from, to) crosses triangle (a, b, c) from its front
/// (the side its normal points to) or from its back, 0 when it misses (Moller-Trumbore).
inline int segment_crossing(const Vec3& from, const Vec3& to, const Vec3& a, const Vec3& b,
                            const Vec3& c) {
  const Vec3 d = sub(to, from), e1 = sub(b, a), e2 = sub(c, a);
  const Vec3 h = cross3(d, e2);
  const double det = dot3(e1, h);
  if (std::abs(det) < 1e-14) return 0;
  const Vec3 s = sub(from, a);
  const double u = dot3(s, h) / det;
  if (u < 0 || u > 1) return 0;
  const Vec3 q = cross3(s, e1);
  const double v = dot3(d, q) / det;
  if (v < 0 || u + v > 1) return 0;
  const double t = dot3(e2, q) / det;
  if (t <= 0 || t >= 1) return 0;
  return dot3(d, cross3(e1, e2)) < 0 ? 1 : -1;
}

}  // namespace wedge::testing
