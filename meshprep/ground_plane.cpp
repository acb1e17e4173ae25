#include "meshprep/ground_plane.h"

#include <algorithm>
#include <cmath>

#include "formats/aabb.h"

namespace wedge::meshprep {

namespace {

// How far below the lowest point the plane lies, and how far out it may reach, in box
// diagonals; the margin is a share of the plane's side.
constexpr double kDropDiagonals = 1e-4;
constexpr double kReachDiagonals = 10;
constexpr double kMargin = 0.25;

// The footprint on the plane, in X and Z.
struct Footprint {
  double min_x = INFINITY, max_x = -INFINITY, min_z = INFINITY, max_z = -INFINITY;
  void add(double x, double z, double grow) {
    min_x = std::min(min_x, x - grow);
    max_x = std::max(max_x, x + grow);
    min_z = std::min(min_z, z - grow);
    max_z = std::max(max_z, z + grow);
  }
};

}  // namespace

ImportedMesh ground_plane(const std::vector<ImportedMesh>& meshes,
                          const std::vector<ImportedLight>& lights, const std::string& name) {
  Aabb box;
  for (const ImportedMesh& mesh : meshes)
    for (const auto& p : mesh.mesh.positions) box.add(p);
  const double diagonal = std::max(
      std::hypot(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]), 1e-3);
  const double height = box.min[1] - kDropDiagonals * diagonal;
  const double centre_x = 0.5 * (box.min[0] + box.max[0]);
  const double centre_z = 0.5 * (box.min[2] + box.max[2]);
  const double reach = kReachDiagonals * diagonal;

  Footprint footprint;
  footprint.add(box.min[0], box.min[2], 0);
  footprint.add(box.max[0], box.max[2], 0);
  for (const ImportedLight& light : lights) {
    const auto& p = light.position;
    // Shadows beyond a light's range are not drawn, so they need no plane.
    const double limit = light.range > 0 ? std::min(reach, light.range) : reach;
    if (p[1] <= box.max[1]) {
      // Part of the box is level with or above the light: its shadow runs to the horizon.
      footprint.add(p[0], p[2], limit);
      continue;
    }
    for (int corner = 0; corner < 8; ++corner) {
      const double c[3] = {corner & 1 ? box.max[0] : box.min[0],
                           corner & 2 ? box.max[1] : box.min[1],
                           corner & 4 ? box.max[2] : box.min[2]};
      // The ray from the light through the corner meets the plane at t (t >= 1).
      const double t = (p[1] - height) / (p[1] - c[1]);
      const double x = p[0] + t * (c[0] - p[0]), z = p[2] + t * (c[2] - p[2]);
      // Rays from the rim of a light of radius r spread the shadow by r (t - 1).
      footprint.add(x, z, std::min(light.radius * (t - 1), limit));
    }
  }
  const double margin =
      kMargin * std::max(footprint.max_x - footprint.min_x, footprint.max_z - footprint.min_z);
  const double x0 = std::max(footprint.min_x - margin, centre_x - reach);
  const double x1 = std::min(footprint.max_x + margin, centre_x + reach);
  const double z0 = std::max(footprint.min_z - margin, centre_z - reach);
  const double z1 = std::min(footprint.max_z + margin, centre_z + reach);

  ImportedMesh ground;
  ground.name = name;
  ground.casts_shadows = false;
  ground.mesh.positions = {{x0, height, z0}, {x1, height, z0}, {x1, height, z1}, {x0, height, z1}};
  // Counter-clockwise seen from above (+Y): (x0,z0) -> (x0,z1) -> (x1,z1) faces up.
  ground.mesh.triangles = {{0, 3, 2}, {0, 2, 1}};
  return ground;
}

}  // namespace wedge::meshprep
