#include "viewer/geometry/split_wedges.h"

#include <array>
#include <cmath>
#include <glm/glm.hpp>
#include <vector>

namespace wedge::viewer {

namespace {

using Polygon = std::vector<glm::dvec3>;

// Sutherland-Hodgman against the half-space side * (n . x + d) >= 0; collects the points
// where edges cross the plane into `cut`.
Polygon clip(const Polygon& polygon, const glm::dvec3& n, double d, double side,
             std::vector<glm::dvec3>& cut) {
  Polygon out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3& p = polygon[i];
    const glm::dvec3& q = polygon[(i + 1) % polygon.size()];
    const double dp = side * (glm::dot(n, p) + d), dq = side * (glm::dot(n, q) + d);
    if (dp >= 0) out.push_back(p);
    if ((dp >= 0) != (dq >= 0)) {
      const glm::dvec3 x = p + (q - p) * (dp / (dp - dq));
      out.push_back(x);
      cut.push_back(x);
    }
  }
  return out;
}

void append_fan(const Polygon& polygon, std::vector<std::array<float, 3>>& triangles) {
  for (size_t k = 1; k + 1 < polygon.size(); ++k) {
    for (const glm::dvec3* v : {&polygon[0], &polygon[k], &polygon[k + 1]})
      triangles.push_back({float(v->x), float(v->y), float(v->z)});
  }
}

// One half: every clipped face, then the cap in the plane, wound to face out of the half
// (its outward normal is -side * n).
std::vector<std::array<float, 3>> half(const std::array<glm::dvec3, 8>& corners,
                                       const glm::dvec3& n, double d, double side) {
  std::vector<std::array<float, 3>> triangles;
  std::vector<glm::dvec3> cut;
  for (const auto& face : kHullFaces) {
    Polygon polygon;
    for (int corner : face) polygon.push_back(corners[size_t(corner)]);
    const Polygon clipped = clip(polygon, n, d, side, cut);
    if (clipped.size() >= 3) append_fan(clipped, triangles);
  }
  if (cut.size() >= 3) {
    glm::dvec3 centre(0);
    for (const auto& p : cut) centre += p;
    centre /= double(cut.size());
    const glm::dvec3 outward = -side * n;
    const glm::dvec3 u = glm::normalize(cut[0] - centre), v = glm::cross(outward, u);
    std::sort(cut.begin(), cut.end(), [&](const glm::dvec3& a, const glm::dvec3& b) {
      return std::atan2(glm::dot(a - centre, v), glm::dot(a - centre, u)) <
             std::atan2(glm::dot(b - centre, v), glm::dot(b - centre, u));
    });
    append_fan(cut, triangles);
  }
  return triangles;
}

}  // namespace

SplitWedge split_wedge(const Wedge& wedge, const std::array<double, 3>& center) {
  std::array<glm::dvec3, 8> corners;
  for (size_t c = 0; c < 8; ++c)
    corners[c] = {wedge.hull[c][0], wedge.hull[c][1], wedge.hull[c][2]};
  const glm::dvec3 a(wedge.a[0], wedge.a[1], wedge.a[2]), b(wedge.b[0], wedge.b[1], wedge.b[2]);
  const glm::dvec3 c(center[0], center[1], center[2]),
      w(wedge.witness[0], wedge.witness[1], wedge.witness[2]);
  glm::dvec3 n = glm::cross(b - a, c - a);
  const double length = glm::length(n);
  if (length > 0) n /= length;
  const double d = -glm::dot(n, a);
  const double caster_side = glm::dot(n, w) + d >= 0 ? 1.0 : -1.0;
  return {half(corners, n, d, caster_side), half(corners, n, d, -caster_side)};
}

}  // namespace wedge::viewer
