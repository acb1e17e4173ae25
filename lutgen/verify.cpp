#include "lutgen/verify.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>
#include <sstream>

namespace wedge {

namespace {

std::string storage_name(PixelStorage storage) {
  return storage == PixelStorage::half ? "half" : "float";
}

size_t bytes_per_texel(PixelStorage storage) { return storage == PixelStorage::half ? 2 : 4; }

std::string format(const char* pattern, double a, double b, double c, double d = 0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c, d);
  return text;
}

// ---- sphere3d -----------------------------------------------------------------------

ErrorStats measure_sphere(const Sphere3dTable& table, const std::vector<SphereProbe>& probes) {
  return measure_errors(
      probes.size(),
      [&](size_t i) {
        const SphereProbe& p = probes[i];
        return ProbeResult{table.lookup(p.d0, p.d1, p.d2, p.same),
                           sphere3d_exact(p.d0, p.d1, p.d2, p.same)};
      },
      [&](size_t i) {
        const SphereProbe& p = probes[i];
        return format("d0=%.9g d1=%.9g d2=%.9g ", p.d0, p.d1, p.d2) + (p.same ? "same" : "diff");
      });
}

std::vector<SphereProbe> sphere_random_probes(const VerifyOptions& options) {
  std::mt19937_64 random(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<SphereProbe> probes(options.random_points);
  for (SphereProbe& p : probes) {
    p.d0 = unit(random);
    p.d1 = unit(random);
    p.d2 = unit(random);
    p.same = unit(random) < 0.5;
  }
  return probes;
}

std::vector<SphereProbe> sphere_singular_probes() {
  std::vector<SphereProbe> probes;
  for (double d : {0.0, 0.1, 0.5, 1.0}) {
    for (bool same : {true, false}) {
      probes.push_back({0.0, 0.0, d, same});
      probes.push_back({0.0, d, 0.0, same});
    }
  }
  return probes;
}

// ---- ama4d ----------------------------------------------------------------------------

ErrorStats measure_edges(const Ama4dTable& table, const LightShape& shape,
                         const std::vector<EdgeProbe>& probes) {
  return measure_errors(
      probes.size(),
      [&](size_t i) {
        return ProbeResult{table.lookup(probes[i].a, probes[i].b),
                           shape.edge_term(probes[i].a, probes[i].b)};
      },
      [&](size_t i) {
        const EdgeProbe& p = probes[i];
        return format("A=(%.9g, %.9g) ", p.a.x, p.a.y, 0) +
               format("B=(%.9g, %.9g)", p.b.x, p.b.y, 0);
      });
}

glm::dvec2 random_in_shape(std::mt19937_64& random, const LightShape& shape) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (shape.name() == "disk") {
    const double r = std::sqrt(unit(random));
    const double t = 2 * std::numbers::pi * unit(random);
    return {r * std::cos(t), r * std::sin(t)};
  }
  return {2 * unit(random) - 1, 2 * unit(random) - 1};
}

std::vector<EdgeProbe> edge_singular_probes(const LightShape& shape) {
  std::vector<EdgeProbe> probes;
  for (int k = 0; k < 16; ++k) {
    const double t = 2 * std::numbers::pi * (k + 0.5) / 16;
    const glm::dvec2 b = shape.clamp_into({std::cos(t), std::sin(t)});
    probes.push_back({{0, 0}, b});
    probes.push_back({b * 0.5, {0, 0}});
  }
  return probes;
}

// ---- atan2cube -------------------------------------------------------------------------

ErrorStats measure_directions(const Atan2Cube& cube, const std::vector<glm::dvec3>& directions) {
  return measure_errors(
      directions.size(),
      [&](size_t i) {
        return ProbeResult{cube.lookup(directions[i]), atan2cube_exact(directions[i])};
      },
      [&](size_t i) {
        return format("direction=(%.9g, %.9g, %.9g)", directions[i].x, directions[i].y,
                      directions[i].z);
      });
}

// Within two texels of the branch cut (y = 0, x < 0) or of the poles (x = y = 0),
// filtering mixes values near 0 with values near 1, or of every azimuth.
bool near_cube_singularity(glm::dvec3 d, int n) {
  const double margin = 4.0 / n * std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  const double radial = std::hypot(d.x, d.y);
  return radial < margin || (d.x < 0 && std::abs(d.y) < margin);
}

}  // namespace

std::vector<SphereProbe> sphere3d_adversarial_probes() {
  std::vector<SphereProbe> probes;
  const double d0s[] = {0.0,  1e-12, 1e-9, 1e-6, 1e-3,     0.01,
                        0.25, 0.5,   0.9,  0.99, 1 - 1e-6, 1 - 1e-12};
  for (double d0 : d0s) {
    const double h = std::sqrt(1 - d0 * d0);
    // Endpoint at F (0), on the light's boundary (h, just inside, just outside), at the
    // clamp (1), and at d1/d0 ratios of 0.1, 1, 10: in line with O as d0 -> 0.
    const double ds[] = {0.0,
                         1e-9,
                         h * (1 - 1e-9),
                         h,
                         std::min(1.0, h * (1 + 1e-9)),
                         1.0,
                         0.1 * d0,
                         d0,
                         std::min(1.0, 10 * d0),
                         0.37,
                         0.77};
    for (double d1 : ds) {
      for (double d2 : ds) {
        for (bool same : {true, false}) {
          if (d0 == 0 && (d1 == 0 || d2 == 0)) continue;  // endpoint at O: singular
          probes.push_back({d0, d1, d2, same});
        }
      }
    }
  }
  return probes;
}

std::vector<EdgeProbe> ama4d_adversarial_probes(const LightShape& shape, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<EdgeProbe> probes;
  const bool disk = shape.name() == "disk";
  for (int k = 0; k < 64; ++k) {
    const glm::dvec2 a = random_in_shape(random, shape);
    const double t = 2 * std::numbers::pi * k / 64;
    const glm::dvec2 direction(std::cos(t), std::sin(t));
    // On the boundary: the unit circle, or the square's edge along that direction.
    const glm::dvec2 boundary =
        disk ? direction : direction / std::max(std::abs(direction.x), std::abs(direction.y));
    probes.push_back({a, a});                 // A = B
    probes.push_back({boundary, a});          // an endpoint on the boundary
    probes.push_back({boundary, -boundary});  // through O, both on the boundary
    probes.push_back({a, -0.5 * a});          // through O
    probes.push_back({a * 1e-9, boundary});   // an endpoint next to O
    const glm::dvec2 normal(-direction.y, direction.x);
    for (double d0 : {1e-12, 1e-6, 0.5, 1 - 1e-6, 1 - 1e-12}) {
      // A chord at distance d0 (d0 near 0 and near 1), endpoints where it meets the
      // boundary or inside it.
      const double h = std::sqrt(1 - d0 * d0);
      const glm::dvec2 foot = d0 * normal;
      probes.push_back(
          {shape.clamp_into(foot - h * direction), shape.clamp_into(foot + h * direction)});
      probes.push_back({foot, shape.clamp_into(foot + 0.5 * h * direction)});  // endpoint at F
    }
  }
  return probes;
}

double VerifyReport::max_error() const { return std::max(random.max, adversarial.max); }

nlohmann::json VerifyReport::to_json() const {
  return {{"kind", kind},
          {"dims", dims},
          {"param", param},
          {"light", light},
          {"storage", storage},
          {"bytes", bytes},
          {"maxAbsError", max_error()},
          {"rmsError", random.rms},
          {"categories",
           {{"random", random.to_json()},
            {"adversarial", adversarial.to_json()},
            {"singular", singular.to_json()}}}};
}

std::string VerifyReport::to_text() const {
  std::ostringstream out;
  out << kind << " " << dims << " param=" << param << " light=" << light << " storage=" << storage
      << " bytes=" << bytes << "\n";
  const auto line = [&](const char* name, const ErrorStats& s) {
    char text[400];
    std::snprintf(
        text, sizeof text,
        "  %-12s n=%-8zu max=%.3e rms=%.3e p99.9=%.3e  worst at %s (table %.6g, exact %.6g)\n",
        name, s.count, s.max, s.rms, s.p999, s.worst_at.c_str(), s.worst_table, s.worst_exact);
    out << text;
  };
  line("random", random);
  line("adversarial", adversarial);
  line("singular", singular);
  return out.str();
}

VerifyReport verify_sphere3d(const Sphere3dTable& table, const VerifyOptions& options) {
  VerifyReport report;
  report.kind = "sphere3d";
  report.dims = table.dims.text();
  report.param = table.param->name();
  report.light = "disk";
  report.storage = storage_name(table.storage);
  report.bytes = 2 * table.dims.texels() * bytes_per_texel(table.storage);
  report.random = measure_sphere(table, sphere_random_probes(options));
  report.adversarial = measure_sphere(table, sphere3d_adversarial_probes());
  report.singular = measure_sphere(table, sphere_singular_probes());
  return report;
}

VerifyReport verify_ama4d(const Ama4dTable& table, const LightShape& shape,
                          const VerifyOptions& options) {
  VerifyReport report;
  report.kind = "ama4d";
  const std::string n = std::to_string(table.n);
  report.dims = n + "x" + n + "x" + n + "x" + n;
  report.param = ama4d_layout_name(table.layout);
  report.light = table.light;
  report.storage = storage_name(table.storage);
  report.bytes = table.bytes();
  std::mt19937_64 random(options.seed);
  std::vector<EdgeProbe> probes(options.random_points);
  for (EdgeProbe& p : probes) {
    p.a = random_in_shape(random, shape);
    p.b = random_in_shape(random, shape);
  }
  report.random = measure_edges(table, shape, probes);
  report.adversarial =
      measure_edges(table, shape, ama4d_adversarial_probes(shape, options.seed + 1));
  report.singular = measure_edges(table, shape, edge_singular_probes(shape));
  return report;
}

VerifyReport verify_atan2cube(const Atan2Cube& cube, const VerifyOptions& options) {
  VerifyReport report;
  report.kind = "atan2cube";
  report.dims = std::to_string(cube.n) + "x" + std::to_string(cube.n) + "x6";
  report.param = "direction";
  report.light = "none";
  report.storage = storage_name(cube.storage);
  report.bytes = cube.values.size() * bytes_per_texel(cube.storage);
  std::mt19937_64 random(options.seed);
  std::normal_distribution<double> normal;
  std::vector<glm::dvec3> regular, singular;
  while (regular.size() < options.random_points) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
    (near_cube_singularity(d, cube.n) ? singular : regular).push_back(d);
  }
  // Face borders and corners, where the lookup changes face.
  std::vector<glm::dvec3> borders;
  for (int k = 0; k < 200; ++k) {
    const double t = -1 + 2.0 * (k + 0.5) / 200;
    for (const glm::dvec3 d : {glm::dvec3(1, 1, t), glm::dvec3(1, -1, t), glm::dvec3(1, t, 1),
                               glm::dvec3(-1, t, -1), glm::dvec3(t, 1, 1), glm::dvec3(t, -1, -1)}) {
      if (!near_cube_singularity(glm::normalize(d), cube.n)) borders.push_back(glm::normalize(d));
    }
  }
  report.random = measure_directions(cube, regular);
  report.adversarial = measure_directions(cube, borders);
  report.singular = measure_directions(cube, singular);
  return report;
}

}  // namespace wedge
