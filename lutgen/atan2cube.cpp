#include "lutgen/atan2cube.h"

#include <ImfEnvmap.h>

#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "lutgen/detail/texture_sampling.h"
#include "lutgen/version.h"

namespace wedge {

namespace {

Imath::Box2i data_window(int n) {
  return Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(n - 1, 6 * n - 1));
}

}  // namespace

double atan2cube_exact(glm::dvec3 direction) {
  return std::atan2(direction.y, direction.x) / (2 * std::numbers::pi) + 0.5;
}

double Atan2Cube::lookup(glm::dvec3 direction) const {
  Imf::CubeMapFace face;
  Imath::V2f position;
  Imf::CubeMap::faceAndPixelPosition(
      Imath::V3f(static_cast<float>(direction.x), static_cast<float>(direction.y),
                 static_cast<float>(direction.z)),
      data_window(n), face, position);
  // position is in face pixels with texel centres at integers; convert to a normalized
  // coordinate so the shared GPU tap applies.
  const LinearTap x = linear_tap((position.x + 0.5) / n, n, subtexel_bits);
  const LinearTap y = linear_tap((position.y + 0.5) / n, n, subtexel_bits);
  const auto at = [&](int px, int py) {
    const Imath::V2f pixel = Imf::CubeMap::pixelPosition(
        face, data_window(n), Imath::V2f(static_cast<float>(px), static_cast<float>(py)));
    return static_cast<double>(
        values[static_cast<size_t>(pixel.y) * n + static_cast<size_t>(pixel.x)]);
  };
  const double bottom = at(x.first, y.first) * (1 - x.weight) + at(x.second, y.first) * x.weight;
  const double top = at(x.first, y.second) * (1 - x.weight) + at(x.second, y.second) * x.weight;
  return bottom * (1 - y.weight) + top * y.weight;
}

Atan2Cube bake_atan2cube(int n, PixelStorage storage) {
  Atan2Cube cube;
  cube.n = n;
  cube.storage = storage;
  cube.values.resize(static_cast<size_t>(n) * 6 * n);
  const Imath::Box2i window = data_window(n);
  for (int f = 0; f < 6; ++f) {
    const auto face = static_cast<Imf::CubeMapFace>(f);
    for (int py = 0; py < n; ++py) {
      for (int px = 0; px < n; ++px) {
        const Imath::V2f in_face(static_cast<float>(px), static_cast<float>(py));
        const Imath::V3f d = Imf::CubeMap::direction(face, window, in_face);
        const Imath::V2f pixel = Imf::CubeMap::pixelPosition(face, window, in_face);
        cube.values[static_cast<size_t>(pixel.y) * n + static_cast<size_t>(pixel.x)] =
            round_to_storage(static_cast<float>(atan2cube_exact({d.x, d.y, d.z})), storage);
      }
    }
  }
  return cube;
}

ExrTable atan2cube_to_exr(const Atan2Cube& cube) {
  ExrTable image;
  image.width = cube.n;
  image.height = 6 * cube.n;
  image.channel_names = {"Y"};
  image.channels = {cube.values};
  image.storage = cube.storage;
  image.cube_envmap = true;
  TableAttributes& a = image.attributes;
  a.kind = "atan2cube";
  a.dims = std::to_string(cube.n) + "x" + std::to_string(cube.n) + "x6";
  a.param = "direction";
  a.param_mapping =
      "value = atan2(y, x)/(2 pi) + 1/2 for the direction through the texel "
      "centre (OpenEXR CubeMap convention, faces +X,-X,+Y,-Y,+Z,-Z)";
  a.light = "none";
  a.sampling = "cube map: bilinear within the face, clamp-to-edge, 8-bit sub-texel weights";
  a.generator = generator_string();
  return image;
}

Atan2Cube atan2cube_from_exr(const ExrTable& image, const std::string& source) {
  Atan2Cube cube;
  const std::vector<int> n = parse_dims(image.attributes.dims);
  if (n.size() != 3 || n[0] != n[1] || n[2] != 6 || n[0] < 2) {
    throw InputError(source + ": attribute wedge.dims: expected NxNx6, found '" +
                     image.attributes.dims + "'");
  }
  if (!image.cube_envmap) {
    throw InputError(source + ": attribute envmap: expected ENVMAP_CUBE, found none or latlong");
  }
  if (image.width != n[0] || image.height != 6 * n[0]) {
    throw InputError(source + ": image is " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " but wedge.dims needs " +
                     std::to_string(n[0]) + "x" + std::to_string(6 * n[0]));
  }
  cube.n = n[0];
  cube.storage = image.storage;
  cube.values = image.channel("Y", source);
  return cube;
}

}  // namespace wedge
