#include "lutgen/ama4d.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "core/errors.h"
#include "core/progress.h"
#include "lutgen/detail/texture_sampling.h"
#include "lutgen/version.h"

namespace wedge {

double ama4d_texel_centre(int index, int n) { return -1.0 + 2.0 * (index + 0.5) / n; }

double Ama4dTable::lookup(glm::dvec2 a, glm::dvec2 b) const {
  const int side = n * n;
  const int i1 = nearest_texel((a.x + 1) * 0.5, n);
  const int j1 = nearest_texel((a.y + 1) * 0.5, n);
  const LinearTap x = linear_tap((b.x + 1) * 0.5, n, subtexel_bits);
  const LinearTap y = linear_tap((b.y + 1) * 0.5, n, subtexel_bits);
  const auto at = [&](int i2, int j2) {
    return static_cast<double>(
        coverage[static_cast<size_t>(j1 * n + j2) * side + static_cast<size_t>(i1 * n + i2)]);
  };
  const double bottom = at(x.first, y.first) * (1 - x.weight) + at(x.second, y.first) * x.weight;
  const double top = at(x.first, y.second) * (1 - x.weight) + at(x.second, y.second) * x.weight;
  return bottom * (1 - y.weight) + top * y.weight;
}

Ama4dTable bake_ama4d(const LightShape& shape, int n, PixelStorage storage) {
  Ama4dTable table;
  table.n = n;
  table.light = shape.name();
  table.storage = storage;
  const int side = n * n;
  table.coverage.resize(static_cast<size_t>(side) * side);
  Progress progress("bake ama4d", static_cast<size_t>(side));
  tbb::parallel_for(0, side, [&](int y) {
    const int j1 = y / n;
    const int j2 = y % n;
    for (int x = 0; x < side; ++x) {
      const int i1 = x / n;
      const int i2 = x % n;
      const glm::dvec2 a = shape.clamp_into({ama4d_texel_centre(i1, n), ama4d_texel_centre(j1, n)});
      const glm::dvec2 b = shape.clamp_into({ama4d_texel_centre(i2, n), ama4d_texel_centre(j2, n)});
      table.coverage[static_cast<size_t>(y) * side + x] =
          round_to_storage(static_cast<float>(shape.edge_term(a, b)), storage);
    }
    progress.advance();
  });
  return table;
}

ExrTable ama4d_to_exr(const Ama4dTable& table) {
  ExrTable image;
  image.width = image.height = table.n * table.n;
  image.channel_names = {"coverage"};
  image.channels = {table.coverage};
  image.storage = table.storage;
  TableAttributes& a = image.attributes;
  a.kind = "ama4d";
  a.dims = std::to_string(table.n) + "x" + std::to_string(table.n) + "x" + std::to_string(table.n) +
           "x" + std::to_string(table.n);
  a.param = "endpoints";
  a.param_mapping =
      "pixel (x, y) = (i1*N + i2, j1*N + j2); texel centre coordinate -1 + "
      "2(idx+0.5)/N; A = (x1, y1) picks tile (i1, j1), B = (x2, y2) texel (i2, j2)";
  a.light = table.light;
  a.sampling =
      "nearest in A (tile), bilinear in B clamped inside the tile (8-bit sub-texel weights); A and "
      "B clipped "
      "to the light along the edge's line first";
  a.generator = generator_string();
  if (table.light == "textured") {
    a.extra["wedge.textureFile"] = table.texture_file;
    a.extra["wedge.textureSha256"] = table.texture_sha256;
  }
  return image;
}

Ama4dTable ama4d_from_exr(const ExrTable& image, const std::string& source) {
  Ama4dTable table;
  const std::vector<int> n = parse_dims(image.attributes.dims);
  if (n.size() != 4 || n[0] < 2 || std::count(n.begin(), n.end(), n[0]) != 4) {
    throw InputError(source + ": attribute wedge.dims: expected NxNxNxN with N >= 2, found '" +
                     image.attributes.dims + "'");
  }
  table.n = n[0];
  if (image.width != table.n * table.n || image.height != table.n * table.n) {
    throw InputError(source + ": image is " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " but attribute wedge.dims " +
                     image.attributes.dims + " needs " + std::to_string(table.n * table.n) +
                     " square");
  }
  table.light = image.attributes.light;
  if (table.light != "disk" && table.light != "rect" && table.light != "textured") {
    throw InputError(source + ": attribute wedge.light: expected disk, rect or textured, found '" +
                     table.light + "'");
  }
  table.storage = image.storage;
  table.coverage = image.channel("coverage", source);
  if (table.light == "textured") {
    const auto file = image.attributes.extra.find("wedge.textureFile");
    const auto sha = image.attributes.extra.find("wedge.textureSha256");
    if (file == image.attributes.extra.end() || sha == image.attributes.extra.end()) {
      throw InputError(source +
                       ": attributes wedge.textureFile and wedge.textureSha256: "
                       "expected on a textured table, found none");
    }
    table.texture_file = file->second;
    table.texture_sha256 = sha->second;
  }
  return table;
}

}  // namespace wedge
