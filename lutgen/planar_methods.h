// The planar-light methods of `lutgen compare` (docs/scenes.md section 9): silhouettes
// projected centrally from the receiver onto the light's plane, in its square frame, with
// the exact rect or textured E (`common-exact`) or an ama4d table baked for the light's
// shape (`common-<file stem>`). The thesis's lightPlane projection has no planar form.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lutgen/scene.h"
#include "lutgen/table_file.h"

namespace wedge {

/// One column of `lutgen compare`: its name and the visible fraction it estimates.
struct ComparedMethod {
  std::string name;
  std::function<double(const Scene& scene, glm::dvec3 receiver)> visible_fraction;
};

/// `common-exact`, then `common-<stem>` for each table. A table must be an ama4d table
/// whose `wedge.light` is the light's shape (rect or textured) and, for a textured light,
/// whose texture SHA-256 is the scene texture's; anything else is refused with an
/// InputError naming both shapes (or both hashes).
std::vector<ComparedMethod> build_planar_methods(const PlanarLight& light,
                                                 const std::vector<std::filesystem::path>& tables);

}  // namespace wedge
