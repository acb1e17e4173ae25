#include "lutgen/sphere3d.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/progress.h"
#include "lutgen/detail/texture_sampling.h"
#include "lutgen/light_shape.h"
#include "lutgen/version.h"

namespace wedge {

std::string Sphere3dDims::text() const {
  return std::to_string(n0) + "x" + std::to_string(n1) + "x" + std::to_string(n2);
}

double Sphere3dTable::lookup(double d0, double d1, double d2, bool same_side) const {
  const glm::dvec3 t = param->texcoord(d0, d1, d2, dims);
  const std::vector<float>& data = same_side ? same : diff;
  const LinearTap x = linear_tap(t.x, dims.n0, subtexel_bits);
  const LinearTap y = linear_tap(t.y, dims.n1, subtexel_bits);
  const LinearTap z = linear_tap(t.z, dims.n2, subtexel_bits);
  const auto at = [&](int i, int j, int k) {
    return static_cast<double>(data[(static_cast<size_t>(k) * dims.n1 + j) * dims.n0 + i]);
  };
  const auto along_x = [&](int j, int k) {
    return at(x.first, j, k) * (1 - x.weight) + at(x.second, j, k) * x.weight;
  };
  const auto along_xy = [&](int k) {
    return along_x(y.first, k) * (1 - y.weight) + along_x(y.second, k) * y.weight;
  };
  return along_xy(z.first) * (1 - z.weight) + along_xy(z.second) * z.weight;
}

Sphere3dTable bake_sphere3d(const Sphere3dParameterization& param, Sphere3dDims dims,
                            PixelStorage storage) {
  Sphere3dTable table;
  table.dims = dims;
  table.param = &param;
  table.storage = storage;
  table.same.resize(dims.texels());
  table.diff.resize(dims.texels());
  Progress progress("bake sphere3d " + param.name(), static_cast<size_t>(dims.n2));
  tbb::parallel_for(0, dims.n2, [&](int k) {
    for (int j = 0; j < dims.n1; ++j) {
      for (int i = 0; i < dims.n0; ++i) {
        const size_t index = (static_cast<size_t>(k) * dims.n1 + j) * dims.n0 + i;
        table.same[index] =
            round_to_storage(static_cast<float>(param.texel_value(i, j, k, true, dims)), storage);
        table.diff[index] =
            round_to_storage(static_cast<float>(param.texel_value(i, j, k, false, dims)), storage);
      }
    }
    progress.advance();
  });
  return table;
}

double sphere3d_exact(double d0, double d1, double d2, bool same_side) {
  static const DiskLight disk;
  const double height = std::abs(d0);
  return disk.edge_term({same_side ? d1 : -d1, height}, {d2, height});
}

ExrTable sphere3d_to_exr(const Sphere3dTable& table) {
  ExrTable image;
  image.width = table.dims.n0;
  image.height = table.dims.n1 * table.dims.n2;
  image.channel_names = {"same", "diff"};
  image.channels = {table.same, table.diff};
  image.storage = table.storage;
  TableAttributes& a = image.attributes;
  a.kind = "sphere3d";
  a.dims = table.dims.text();
  a.param = table.param->name();
  a.param_mapping = table.param->mapping();
  a.light = "disk";
  a.sampling =
      "trilinear, clamp-to-edge, texel centres at (i+0.5)/N, 8-bit sub-texel weights; channel same "
      "when "
      "both endpoints lie on the same side of F, else diff; only |d0| < 1";
  a.generator = generator_string();
  return image;
}

Sphere3dTable sphere3d_from_exr(const ExrTable& image, const std::string& source) {
  Sphere3dTable table;
  Sphere3dDims& dims = table.dims;
  const std::vector<int> n = parse_dims(image.attributes.dims);
  if (n.size() != 3 || *std::min_element(n.begin(), n.end()) < 2) {
    throw InputError(source +
                     ": attribute wedge.dims: expected N0xN1xN2 with each N >= 2, found '" +
                     image.attributes.dims + "'");
  }
  dims = {n[0], n[1], n[2]};
  if (image.width != dims.n0 || image.height != dims.n1 * dims.n2) {
    throw InputError(source + ": image is " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " but attribute wedge.dims " + dims.text() +
                     " needs " + std::to_string(dims.n0) + "x" + std::to_string(dims.n1 * dims.n2));
  }
  try {
    table.param = &sphere3d_parameterization(image.attributes.param);
  } catch (const UsageError&) {
    throw InputError(source +
                     ": attribute wedge.param: expected thesis, angle or angle-sorted, found '" +
                     image.attributes.param + "'");
  }
  table.storage = image.storage;
  table.same = image.channel("same", source);
  table.diff = image.channel("diff", source);
  return table;
}

}  // namespace wedge
