#include "lutgen/ama4d.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "core/errors.h"
#include "core/progress.h"
#include "core/suggest.h"
#include "lutgen/detail/texture_sampling.h"
#include "lutgen/version.h"

namespace wedge {

double ama4d_texel_centre(int index, int n) { return -1.0 + 2.0 * (index + 0.5) / n; }

std::string ama4d_layout_name(Ama4dLayout layout) {
  return layout == Ama4dLayout::endpoints ? "endpoints" : "sector-triangle";
}

Ama4dLayout ama4d_layout(const std::string& name) {
  if (name == "endpoints") return Ama4dLayout::endpoints;
  if (name == "sector-triangle") return Ama4dLayout::sector_triangle;
  throw UsageError("unknown ama4d parameterization '" + name + "'" +
                   did_you_mean(name, {"endpoints", "sector-triangle"}) +
                   ": expected endpoints or sector-triangle");
}

std::vector<std::string> ama4d_layout_names() { return {"endpoints", "sector-triangle"}; }

double Ama4dTable::lookup(glm::dvec2 a, glm::dvec2 b) const {
  return layout == Ama4dLayout::endpoints ? lookup_endpoints(a, b) : lookup_sector_triangle(a, b);
}

size_t Ama4dTable::bytes() const {
  return coverage.size() * (storage == PixelStorage::half ? 2 : 4) + sector.size() * 4;
}

double Ama4dTable::lookup_endpoints(glm::dvec2 a, glm::dvec2 b) const {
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

Ama4dTable bake_ama4d(const LightShape& shape, int n, PixelStorage storage, Ama4dLayout layout) {
  Ama4dTable table;
  table.n = n;
  table.light = shape.name();
  table.layout = layout;
  table.storage = storage;
  const int side = n * n;
  table.coverage.resize(static_cast<size_t>(side) * side);
  const bool endpoints = layout == Ama4dLayout::endpoints;
  const auto coordinate = endpoints ? ama4d_texel_centre : ama4d_grid_node;
  Progress progress("bake ama4d " + ama4d_layout_name(layout), static_cast<size_t>(side));
  tbb::parallel_for(0, side, [&](int y) {
    const int j1 = y / n;
    const int j2 = y % n;
    for (int x = 0; x < side; ++x) {
      const glm::dvec2 a(coordinate(x / n, n), coordinate(j1, n));
      const glm::dvec2 b(coordinate(x % n, n), coordinate(j2, n));
      const double value = endpoints ? shape.edge_term(shape.clamp_into(a), shape.clamp_into(b))
                                     : shape.triangle_fraction(a, b);
      table.coverage[static_cast<size_t>(y) * side + x] =
          round_to_storage(static_cast<float>(value), storage);
    }
    progress.advance();
  });
  if (!endpoints) table.sector = bake_sector_cumulative(shape);
  return table;
}

namespace {

constexpr const char* kSectorTableAttribute = "wedge.sectorTable";

void describe_layout(const Ama4dTable& table, TableAttributes& a) {
  a.param = ama4d_layout_name(table.layout);
  if (table.layout == Ama4dLayout::endpoints) {
    a.param_mapping =
        "pixel (x, y) = (i1*N + i2, j1*N + j2); texel centre coordinate -1 + "
        "2(idx+0.5)/N; A = (x1, y1) picks tile (i1, j1), B = (x2, y2) texel (i2, j2)";
    a.sampling =
        "nearest in A (tile), bilinear in B clamped inside the tile (8-bit sub-texel weights); "
        "A and B clipped to the light along the edge's line first";
    return;
  }
  a.param_mapping =
      "in words: E = sigma (S - T), the sector's measure minus the signed triangle's; "
      "formula: pixel (x, y) = (i1*N + i2, j1*N + j2) holds T(A, B) at grid nodes A = (x_i1, "
      "y_j1), B = (x_i2, y_j2), x_k = y_k = -1 + 2k/(N-1), T = signed measure of triangle (O, A, "
      "B) over the light's, > 0 when cross(A, B) > 0 (disk: cross(A, B)/(2 pi) at every node); "
      "attribute wedge.sectorTable holds F_k = measure of the sector from angle -pi to theta_k "
      "= -pi + 2 pi k/(M-1) over the whole, M = 1025; sigma = +1 when cross(A, B) >= 0, else "
      "-1; S = F(atan2(B)) - F(atan2(A)) (+1 when the sweep crosses -pi) for sigma = +1, "
      "-(F(atan2(A)) - F(atan2(B)) (+1 likewise)) for sigma = -1; E = 0 when A or B is O";
  a.sampling =
      "T: bilinear in A over the four tiles around it with full-precision weights, each tile "
      "bilinear in B (8-bit sub-texel weights), texture coordinate per axis (0.5 + (N-1) s)/N, "
      "s = (x + 1)/2, inside the tile; F: linear (8-bit weights) at coordinate (0.5 + (M-1) "
      "s)/M, s = (theta + pi)/(2 pi); E = max(0, sigma (S - T)); A and B clipped to the light "
      "along the edge's line first";
}

}  // namespace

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
  describe_layout(table, a);
  a.light = table.light;
  a.generator = generator_string();
  if (table.layout == Ama4dLayout::sector_triangle)
    a.float_vectors[kSectorTableAttribute] = table.sector;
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
  const std::string& param = image.attributes.param;
  if (param != "endpoints" && param != "sector-triangle") {
    throw InputError(source +
                     ": attribute wedge.param: expected endpoints or sector-triangle, found '" +
                     param + "'");
  }
  table.layout = ama4d_layout(param);
  if (table.layout == Ama4dLayout::sector_triangle) {
    const auto sector = image.attributes.float_vectors.find(kSectorTableAttribute);
    if (sector == image.attributes.float_vectors.end() ||
        sector->second.size() != static_cast<size_t>(kAma4dSectorNodes)) {
      throw InputError(
          source + ": attribute " + kSectorTableAttribute + ": expected " +
          std::to_string(kAma4dSectorNodes) + " floats on a sector-triangle table, found " +
          (sector == image.attributes.float_vectors.end() ? std::string("none")
                                                          : std::to_string(sector->second.size())));
    }
    table.sector = sector->second;
    if (table.sector.front() != 0.0f || table.sector.back() != 1.0f ||
        !std::is_sorted(table.sector.begin(), table.sector.end())) {
      throw InputError(source + ": attribute " + kSectorTableAttribute +
                       ": expected a cumulative table rising from 0 to 1");
    }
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
