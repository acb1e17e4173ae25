#include "formats/detail/gltf_wedge_light.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "formats/detail/gltf_load.h"
#include "formats/light_texture.h"

namespace wedge {

ImportedLight place_wedge_light(const WedgeLightExtra& extra, const Imath::M44d& world,
                                const std::filesystem::path& folder, const std::string& where,
                                const std::string& name) {
  ImportedLight light;
  light.name = name;
  light.shape = extra.shape;
  light.range = extra.range;
  Imath::V3d origin(0, 0, 0);
  world.multVecMatrix(origin, origin);
  light.position = {origin.x, origin.y, origin.z};
  if (extra.shape == AssetLightShape::sphere) {
    light.radius = extra.radius;
    light.radius_source = "extras.wedgeLight";
    return light;
  }
  Imath::V3d x, y, z;
  world.multDirMatrix(Imath::V3d(1, 0, 0), x);
  world.multDirMatrix(Imath::V3d(0, 1, 0), y);
  world.multDirMatrix(Imath::V3d(0, 0, 1), z);
  if (!(x.length() > 0) || !(y.length() > 0) || !std::isfinite(x.length()) ||
      !std::isfinite(y.length()))
    throw InputError(where +
                     ": extras.wedgeLight: the world matrix collapses the light's X or Y axis");
  // Orthogonal to within what float exports keep.
  if (std::abs(x.dot(y)) > 1e-6 * x.length() * y.length())
    throw InputError(where +
                     ": extras.wedgeLight: the world matrix maps the light's X and Y axes to "
                     "directions that are not orthogonal (a rectangle light must stay a "
                     "rectangle)");
  // Emission is local -Z; the contract's -(u x v) is that only without a mirror.
  if (x.cross(y).dot(z) <= 0)
    throw InputError(where +
                     ": extras.wedgeLight: the world matrix mirrors the light, so its local -Z "
                     "is not -(X x Y); remove the negative scale");
  const Imath::V3d u = x.normalized(), v = y.normalized();
  light.axis_u = {u.x, u.y, u.z};
  light.axis_v = {v.x, v.y, v.z};
  light.half_size = {0.5 * extra.width * x.length(), 0.5 * extra.height * y.length()};
  light.radius = std::hypot(light.half_size[0], light.half_size[1]);
  light.radius_source = "extras.wedgeLight.size";
  if (!extra.texture.empty()) {
    const std::filesystem::path file = folder / extra.texture;
    if (!regular_file_inside(file, folder))
      throw InputError(where + ": extras.wedgeLight.texture '" + extra.texture +
                       "' is missing or outside the glTF's folder");
    if (!has_png_signature(file))
      throw InputError(where + ": extras.wedgeLight.texture '" + extra.texture +
                       "' is not a PNG (glTF images are PNG or JPEG, and a light's weights "
                       "must be lossless)");
    light.texture = std::filesystem::weakly_canonical(file);
  }
  return light;
}

namespace {

bool within_bounds(double value) {
  return std::isfinite(value) && std::abs(value) <= kMaxLightExtent;
}

std::string triple(const std::array<double, 3>& v) {
  std::ostringstream text;
  text << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return text.str();
}

}  // namespace

void require_light_within_bounds(const ImportedLight& light, const std::string& where) {
  const std::string limit = " (at most 1e12 m)";
  if (!std::all_of(light.position.begin(), light.position.end(), within_bounds))
    throw InputError(where + ": the light's world position " + triple(light.position) +
                     " is not a finite point within reach" + limit +
                     "; check the node's matrix (its w, its translation)");
  if (!within_bounds(light.radius) ||
      !std::all_of(light.half_size.begin(), light.half_size.end(), within_bounds)) {
    std::ostringstream size;
    size << (light.shape == AssetLightShape::rect ? "half size " : "radius ");
    if (light.shape == AssetLightShape::rect)
      size << light.half_size[0] << " x " << light.half_size[1];
    else
      size << light.radius;
    throw InputError(where + ": the light's world " + size.str() + " m is too large" + limit);
  }
}

}  // namespace wedge
