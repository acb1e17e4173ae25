#include "viewer/scene/coverage_table.h"

#include <algorithm>

#include "core/errors.h"
#include "lutgen/asset_planar_light.h"
#include "lutgen/light_shape.h"
#include "lutgen/table_file.h"
#include "shader_interface.h"

namespace wedge::viewer {

std::string CoverageMode::name() const {
  if (kind == Kind::table && !tables.empty()) {
    std::string names;
    for (const CoverageTable* table : tables) names += (names.empty() ? "" : " + ") + table->name();
    return names;
  }
  return kind == Kind::solid_angle ? "solid" : "analytic";
}

CoverageMode::ForLight CoverageMode::for_light(const AssetLight& light,
                                               CoverageTable* textured_table) const {
  if (kind == Kind::table)
    for (CoverageTable* table : tables)
      if (table->serves(light)) return {table->shader_mode(), table};
  if (light.shape == AssetLightShape::rect) {
    if (!light.texture.png.empty() && textured_table != nullptr)
      return {textured_table->shader_mode(), textured_table};
    return {gpu::coverage::rect, nullptr};
  }
  return {kind == Kind::solid_angle ? gpu::coverage::solid_angle : gpu::coverage::disk, nullptr};
}

namespace {

// The `wedge.light` of the tables that serve `light`.
std::string table_shape_of(const AssetLight& light) {
  if (light.shape != AssetLightShape::rect) return "disk";
  return light.texture.png.empty() ? "rect" : "textured";
}

}  // namespace

LightTexels light_texels_of(const AssetLight& light) {
  const TexturedLight shape(*planar_light_of(light).texture);
  return {shape.width(), shape.height(), shape.normalized_texels(), light.texture.sha256};
}

namespace {

std::unique_ptr<CoverageTable> exact_coverage(const AssetLight& light, LightTexels texels) {
  return std::make_unique<CoverageTable>(std::move(texels), light.name + " (its texels, exact)");
}

}  // namespace

std::unique_ptr<CoverageTable> exact_coverage_of(const AssetLight& light) {
  return exact_coverage(light, light_texels_of(light));
}

std::unique_ptr<CoverageTable> own_coverage_of(const AssetLight& light) {
  LightTexels texels = light_texels_of(light);
  if (std::max(texels.width, texels.height) <= kExactLightTexelsMaxSide)
    return exact_coverage(light, std::move(texels));
  return std::make_unique<CoverageTable>(textured_light_table(light),
                                         light.name + " (its texture, sector-triangle " +
                                             std::to_string(kTexturedLightTableSize) + "^4)");
}

std::string CoverageTable::light_shape() const {
  if (const auto* ama = std::get_if<Ama4dTable>(&table_)) return ama->light;
  if (std::holds_alternative<LightTexels>(table_)) return "textured";
  return "disk";
}

bool CoverageTable::serves(const AssetLight& light) const {
  const std::string shape = light_shape();
  if (shape != table_shape_of(light)) return false;
  if (shape != "textured") return true;
  if (const auto* texels = std::get_if<LightTexels>(&table_))
    return texels->texture_sha256 == light.texture.sha256;
  return std::get<Ama4dTable>(table_).texture_sha256 == light.texture.sha256;
}

std::string light_shapes_of(const ShadowAsset& asset) {
  std::string shapes;
  for (const AssetLight& light : asset.lights) {
    shapes += (shapes.empty() ? "'" : ", '") + table_shape_of(light) + "' (" + light.name + ")";
  }
  return shapes.empty() ? "none" : shapes;
}

void require_table_serves_a_light(const CoverageTable& table, const ShadowAsset& asset) {
  for (const AssetLight& light : asset.lights)
    if (table.serves(light)) return;
  throw InputError(
      table.name() + ": a table for a '" + table.light_shape() +
      "' light (wedge.light), but the scene's lights are " + light_shapes_of(asset) +
      (table.light_shape() == "textured"
           ? " (a textured table serves only the light whose texture SHA-256 it records)"
           : ""));
}

CoverageTable::CoverageTable(const std::filesystem::path& file) : name_(file.filename().string()) {
  LoadedTable loaded = load_table(file);
  if (auto* sphere = std::get_if<Sphere3dTable>(&loaded.table)) {
    table_ = std::move(*sphere);
  } else if (auto* ama = std::get_if<Ama4dTable>(&loaded.table)) {
    table_ = std::move(*ama);
  } else {
    throw InputError(file.string() + ": expected a sphere3d or ama4d table, found wedge.kind '" +
                     loaded.image.attributes.kind + "'");
  }
}

CoverageTable::CoverageTable(std::variant<Sphere3dTable, Ama4dTable, LightTexels> table,
                             std::string name)
    : table_(std::move(table)), name_(std::move(name)) {}

CoverageTable::~CoverageTable() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  if (sector_texture_ != 0) glDeleteTextures(1, &sector_texture_);
}

int CoverageTable::shader_mode() const {
  if (std::holds_alternative<Sphere3dTable>(table_)) return gpu::coverage::sphere3d;
  if (std::holds_alternative<LightTexels>(table_)) return gpu::coverage::textured;
  return std::get<Ama4dTable>(table_).layout == Ama4dLayout::endpoints
             ? gpu::coverage::ama4d
             : gpu::coverage::ama4d_sector;
}

void CoverageTable::upload() {
  if (texture_ != 0) return;
  if (const auto* sphere = std::get_if<Sphere3dTable>(&table_)) {
    const Sphere3dDims& d = sphere->dims;
    std::vector<float> interleaved(2 * sphere->same.size());
    for (size_t t = 0; t < sphere->same.size(); ++t) {
      interleaved[2 * t] = sphere->same[t];
      interleaved[2 * t + 1] = sphere->diff[t];
    }
    glCreateTextures(GL_TEXTURE_3D, 1, &texture_);
    glTextureStorage3D(texture_, 1, GL_RG32F, d.n0, d.n1, d.n2);
    // The atlas (i, k*N1 + j) is texel (i, j, k) of the 3D texture, in memory order.
    glTextureSubImage3D(texture_, 0, 0, 0, 0, d.n0, d.n1, d.n2, GL_RG, GL_FLOAT,
                        interleaved.data());
  } else if (const auto* light = std::get_if<LightTexels>(&table_)) {
    // Read with texelFetch only: the filter never applies.
    std::vector<float> interleaved;
    for (const glm::dvec2& texel : light->texels) {
      interleaved.push_back(float(texel.x));
      interleaved.push_back(float(texel.y));
    }
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_RG32F, light->width, light->height);
    glTextureSubImage2D(texture_, 0, 0, 0, light->width, light->height, GL_RG, GL_FLOAT,
                        interleaved.data());
  } else {
    const Ama4dTable& ama = std::get<Ama4dTable>(table_);
    const int side = ama.n * ama.n;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_R32F, side, side);
    // Row y of the atlas is texture row y, so t = (y + 0.5) / side as the lookup assumes.
    glTextureSubImage2D(texture_, 0, 0, 0, side, side, GL_RED, GL_FLOAT, ama.coverage.data());
    if (!ama.sector.empty()) {
      const auto nodes = static_cast<GLsizei>(ama.sector.size());
      glCreateTextures(GL_TEXTURE_1D, 1, &sector_texture_);
      glTextureStorage1D(sector_texture_, 1, GL_R32F, nodes);
      glTextureSubImage1D(sector_texture_, 0, 0, nodes, GL_RED, GL_FLOAT, ama.sector.data());
      glTextureParameteri(sector_texture_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(sector_texture_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(sector_texture_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    }
  }
  glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(texture_, wrap, GL_CLAMP_TO_EDGE);
}

void CoverageTable::bind(const Program& program) {
  upload();
  if (const auto* sphere = std::get_if<Sphere3dTable>(&table_)) {
    const std::string param = sphere->param->name();
    glBindTextureUnit(gpu::texture_unit::sphere3d_table, texture_);
    glUniform1i(program.uniform("param"), param == "thesis"  ? gpu::param::thesis
                                          : param == "angle" ? gpu::param::angle
                                                             : gpu::param::angle_sorted);
    glUniform3f(program.uniform("dims"), float(sphere->dims.n0), float(sphere->dims.n1),
                float(sphere->dims.n2));
  } else if (std::holds_alternative<LightTexels>(table_)) {
    glBindTextureUnit(gpu::texture_unit::light_texels, texture_);
  } else {
    glBindTextureUnit(gpu::texture_unit::ama4d_table, texture_);
    if (sector_texture_ != 0) glBindTextureUnit(gpu::texture_unit::ama4d_sector, sector_texture_);
    glUniform1i(program.uniform("ama4d_n"), std::get<Ama4dTable>(table_).n);
  }
}

}  // namespace wedge::viewer
