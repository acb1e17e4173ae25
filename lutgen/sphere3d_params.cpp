// The sphere3d parameterizations. Each says where a lookup reads and what a texel holds.
#include <cmath>
#include <glm/common.hpp>
#include <numbers>

#include "core/errors.h"
#include "core/suggest.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/sphere3d.h"

namespace wedge {

namespace {

constexpr double kPi = std::numbers::pi;

double centre(int index, int n) { return (index + 0.5) / n; }

// g for an endpoint seen at angle phi from the edge's foot, with alpha = acos(d0):
// g = (phi - d0^2 tan(phi)) / (2 pi), written so it stays finite as alpha -> pi/2.
double half_term_at_angle(double alpha, double phi) {
  const double c = std::cos(alpha);
  const double cos_phi = std::cos(phi);
  const double tangent_part = cos_phi > 0 ? c * std::sin(phi) * (c / cos_phi) : c * std::sin(phi);
  return (phi - tangent_part) / (2 * kPi);
}

// u = min(1, atan2(d, d0) / acos(d0)): the endpoint's angle as a fraction of the half
// chord's angle (docs/tables.md section 2).
double angle_fraction(double d0, double d) {
  const double alpha = std::acos(std::min(d0, 1.0));
  return alpha > 0 ? std::min(1.0, std::atan2(d, d0) / alpha) : 0.0;
}

double combine(double g1, double g2, bool same) { return same ? std::abs(g2 - g1) : g1 + g2; }

class ThesisParameterization final : public Sphere3dParameterization {
 public:
  std::string name() const override { return "thesis"; }
  std::string mapping() const override {
    return "texture coordinate = (d0, d1, d2) clamped to [0,1] (thesis section 4.2.2); "
           "same = |g(d0,d2) - g(d0,d1)|, diff = g(d0,d1) + g(d0,d2) at texel centres, "
           "g(d0,d) = E of the segment from F to d";
  }
  glm::dvec3 texcoord(double d0, double d1, double d2, const Sphere3dDims&) const override {
    return glm::clamp(glm::dvec3(d0, d1, d2), glm::dvec3(0.0), glm::dvec3(1.0));
  }
  double texel_value(int i, int j, int k, bool same, const Sphere3dDims& dims) const override {
    const double d0 = centre(i, dims.n0);
    return combine(disk_half_term(d0, centre(j, dims.n1)), disk_half_term(d0, centre(k, dims.n2)),
                   same);
  }
};

class AngleParameterization final : public Sphere3dParameterization {
 public:
  std::string name() const override { return "angle"; }
  std::string mapping() const override {
    return "in words: d0 as is, each endpoint by its angle from F as a fraction of the half "
           "chord's angle; formula: texture coordinate = (d0, u1, u2), u = min(1, atan2(d, d0) "
           "/ acos(d0)) for d = d1 and d = d2; same = |g2 - g1|, diff = g1 + g2 at texel centres";
  }
  glm::dvec3 texcoord(double d0, double d1, double d2, const Sphere3dDims&) const override {
    return {std::clamp(d0, 0.0, 1.0), angle_fraction(d0, d1), angle_fraction(d0, d2)};
  }
  double texel_value(int i, int j, int k, bool same, const Sphere3dDims& dims) const override {
    const double d0 = centre(i, dims.n0);
    const double alpha = std::acos(d0);
    return combine(half_term_at_angle(alpha, centre(j, dims.n1) * alpha),
                   half_term_at_angle(alpha, centre(k, dims.n2) * alpha), same);
  }
};

// This project's design. Three changes over `angle`, each removing one error source:
// 1. s0 = acos(d0)/(pi/2): g is analytic in the chord angle, while acos(d0) has a
//    square-root singularity at d0 = 1.
// 2. The endpoints are sorted, so `same` is the smooth g(hi) - g(lo) instead of |g2 - g1|,
//    whose kink along d1 = d2 trilinear filtering cannot follow.
// 3. Texel centres sit on the nodes s = i/(N-1), so both ends of every range are stored
//    exactly instead of being clamped half a texel in.
class SortedAngleParameterization final : public Sphere3dParameterization {
 public:
  std::string name() const override { return "angle-sorted"; }
  std::string mapping() const override {
    return "in words: chord angle, then the two endpoint angle fractions sorted, with texel "
           "centres on the grid nodes; formula: per axis t = (0.5 + (N-1) s)/N with s0 = "
           "acos(d0)/(pi/2), s1 = min(u1,u2), s2 = max(u1,u2), u = min(1, atan2(d,d0)/acos(d0)); "
           "texel (i,j,k) at s = (i,j,k)/(N-1), alpha = s0 pi/2 stores same = g(s2 alpha) - "
           "g(s1 alpha) (signed, so smooth across s1 = s2; lookups have s2 >= s1) and diff = "
           "g(s1 alpha) + g(s2 alpha), g(phi) = (phi - cos(alpha)^2 tan(phi))/(2 pi)";
  }
  glm::dvec3 texcoord(double d0, double d1, double d2, const Sphere3dDims& dims) const override {
    const double s0 = std::acos(std::clamp(d0, 0.0, 1.0)) / (kPi / 2);
    const double u1 = angle_fraction(d0, d1);
    const double u2 = angle_fraction(d0, d2);
    return {node(s0, dims.n0), node(std::min(u1, u2), dims.n1), node(std::max(u1, u2), dims.n2)};
  }
  double texel_value(int i, int j, int k, bool same, const Sphere3dDims& dims) const override {
    const double alpha = node_value(i, dims.n0) * (kPi / 2);
    const double g_low = half_term_at_angle(alpha, node_value(j, dims.n1) * alpha);
    const double g_high = half_term_at_angle(alpha, node_value(k, dims.n2) * alpha);
    return same ? g_high - g_low : g_low + g_high;
  }

 private:
  static double node(double s, int n) { return (0.5 + (n - 1) * s) / n; }
  static double node_value(int index, int n) {
    return n > 1 ? static_cast<double>(index) / (n - 1) : 0.0;
  }
};

const ThesisParameterization kThesis;
const AngleParameterization kAngle;
const SortedAngleParameterization kSortedAngle;
const Sphere3dParameterization* const kAll[] = {&kThesis, &kAngle, &kSortedAngle};

}  // namespace

const Sphere3dParameterization& sphere3d_parameterization(const std::string& name) {
  for (const Sphere3dParameterization* param : kAll) {
    if (param->name() == name) return *param;
  }
  throw UsageError("unknown sphere3d parameterization '" + name + "'" +
                   did_you_mean(name, {"thesis", "angle", "angle-sorted"}) +
                   ": expected thesis, angle or angle-sorted");
}

std::vector<std::string> sphere3d_parameterization_names() {
  std::vector<std::string> names;
  for (const Sphere3dParameterization* param : kAll) names.push_back(param->name());
  return names;
}

}  // namespace wedge
