#include "meshprep/detail/solid_orientation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/disjoint_sets.h"
#include "formats/aabb.h"
#include "meshprep/detail/box_tree.h"

namespace wedge::meshprep {

namespace {

using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double length(const Vec& a) { return std::sqrt(dot(a, a)); }

// Components in order of their first face, so the analysis is the same on every run.
std::vector<SolidComponent> split_components(const TriangleMesh& mesh) {
  DisjointSets sets(mesh.positions.size());  // faces that share a vertex: one component
  for (const auto& t : mesh.triangles) sets.join(t[0], t[1]), sets.join(t[1], t[2]);
  std::vector<std::uint32_t> component_of_root(mesh.positions.size(), UINT32_MAX);
  std::vector<SolidComponent> components;
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    std::uint32_t& index = component_of_root[sets.find(mesh.triangles[f][0])];
    if (index == UINT32_MAX) {
      index = static_cast<std::uint32_t>(components.size());
      components.emplace_back();
    }
    components[index].faces.push_back(f);
  }
  return components;
}

// The signed volume of the tetrahedron (origin, a, b, c) times 6, taken about `origin`
// (the mesh's first vertex) so that far-from-origin meshes keep their precision.
double six_volume(const TriangleMesh& mesh, std::uint32_t face, const Vec& origin) {
  const auto& t = mesh.triangles[face];
  const Vec a = sub(mesh.positions[t[0]], origin), b = sub(mesh.positions[t[1]], origin),
            c = sub(mesh.positions[t[2]], origin);
  return dot(a, cross(b, c));
}

Aabb component_bounds(const TriangleMesh& mesh, const SolidComponent& component) {
  Aabb box;
  for (std::uint32_t f : component.faces)
    for (std::uint32_t v : mesh.triangles[f]) box.add(mesh.positions[v]);
  return box;
}

// Points on the component: the centroids of up to kSamplePoints of its faces, spread
// evenly over its face list.
constexpr size_t kSamplePoints = 9;

std::vector<Vec> sample_points(const TriangleMesh& mesh, const SolidComponent& component) {
  std::vector<Vec> points;
  const size_t n = component.faces.size();
  const size_t count = std::min(n, kSamplePoints);
  for (size_t k = 0; k < count; ++k) {
    const auto& t = mesh.triangles[component.faces[k * n / count]];
    const Vec& a = mesh.positions[t[0]];
    const Vec& b = mesh.positions[t[1]];
    const Vec& c = mesh.positions[t[2]];
    points.push_back(
        {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3});
  }
  return points;
}

}  // namespace

bool SolidOrientation::outward() const {
  return std::all_of(components.begin(), components.end(),
                     [](const SolidComponent& c) { return c.outward(); });
}

double winding_number(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces,
                      const Vec& point) {
  // Each triangle subtends the solid angle 2 atan2(a . (b x c), |a||b||c| + (a.b)|c| +
  // (b.c)|a| + (c.a)|b|) at the point (van Oosterom and Strackee 1983).
  double solid_angle = 0;
  for (std::uint32_t f : faces) {
    const auto& t = mesh.triangles[f];
    const Vec a = sub(mesh.positions[t[0]], point), b = sub(mesh.positions[t[1]], point),
              c = sub(mesh.positions[t[2]], point);
    const double la = length(a), lb = length(b), lc = length(c);
    const double denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    solid_angle += 2 * std::atan2(dot(a, cross(b, c)), denominator);
  }
  return solid_angle / (4 * M_PI);
}

SolidOrientation analyze_orientation(const TriangleMesh& mesh) {
  SolidOrientation result;
  result.components = split_components(mesh);
  const Vec origin = mesh.positions.empty() ? Vec{0, 0, 0} : mesh.positions[0];
  std::vector<Aabb> boxes;
  for (SolidComponent& component : result.components) {
    double six = 0;
    for (std::uint32_t f : component.faces) {
      six += six_volume(mesh, f, origin);
      const auto& t = mesh.triangles[f];
      component.area += 0.5 * length(cross(sub(mesh.positions[t[1]], mesh.positions[t[0]]),
                                           sub(mesh.positions[t[2]], mesh.positions[t[0]])));
    }
    component.signed_volume = six / 6;
    result.area += component.area;
    boxes.push_back(component_bounds(mesh, component));
    const Vec extent = sub(boxes.back().max, boxes.back().min);
    double magnitude = 0;
    for (int a = 0; a < 3; ++a)
      magnitude =
          std::max({magnitude, std::abs(boxes.back().min[a]), std::abs(boxes.back().max[a])});
    // Thinner than its own size allows, or than the float coordinates the asset stores
    // can resolve: storing a small part far from the origin moves each vertex by up to
    // half an ulp, which can turn the sign of a sliver's volume.
    const double noise =
        std::max(kFlatThickness * length(extent),
                 kFlatFloatUlps * std::numeric_limits<float>::epsilon() * magnitude);
    component.flat = 3 * std::abs(component.signed_volume) <= noise * component.area;
  }
  // Nesting only needs testing where one component's box holds another's, and only in
  // components that enclose volume (a flat one has winding number 0 off its surface). A
  // component is nested in another only when every one of its sample points is inside:
  // a part that merely crosses another (the self-intersecting case) has points outside.
  std::vector<std::uint32_t> containers;
  std::vector<Aabb> container_boxes;
  for (std::uint32_t j = 0; j < result.components.size(); ++j) {
    if (result.components[j].flat) continue;
    containers.push_back(j);
    container_boxes.push_back(boxes[j]);
  }
  const BoxTree tree(std::move(container_boxes));
  const double budget = std::max(
      kNestingBudgetFloor, kNestingBudgetPerTriangle * static_cast<double>(mesh.triangles.size()));
  double spent = 0;
  for (size_t i = 0; i < result.components.size() && !containers.empty(); ++i) {
    const std::vector<std::uint32_t> candidates = tree.containing(boxes[i]);
    if (candidates.empty()) continue;
    const std::vector<Vec> points = sample_points(mesh, result.components[i]);
    for (std::uint32_t candidate : candidates) {
      const std::uint32_t j = containers[candidate];
      if (j == i) continue;
      const bool inside = std::all_of(points.begin(), points.end(), [&](const Vec& p) {
        spent += static_cast<double>(result.components[j].faces.size());
        return std::abs(winding_number(mesh, result.components[j].faces, p)) >= 0.5;
      });
      if (inside) ++result.components[i].nesting;
    }
    if (spent > budget) {
      // Partial nesting would orient some cavities and not others: take none.
      result.nesting_tested = false;
      for (SolidComponent& component : result.components) component.nesting = 0;
      break;
    }
  }
  for (const SolidComponent& c : result.components)
    if (!c.flat)
      result.volume += c.nesting % 2 == 0 ? std::abs(c.signed_volume) : -std::abs(c.signed_volume);
  return result;
}

size_t orient_outward(TriangleMesh& mesh) {
  size_t reversed = 0;
  for (const SolidComponent& component : analyze_orientation(mesh).components) {
    if (component.outward()) continue;
    for (std::uint32_t f : component.faces) std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
    reversed += component.faces.size();
  }
  return reversed;
}

}  // namespace wedge::meshprep
