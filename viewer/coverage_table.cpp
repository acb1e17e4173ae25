#include "viewer/coverage_table.h"

#include "formats/errors.h"
#include "lutgen/table_file.h"

namespace wedge::viewer {

const char* const kCoverageLookupGlsl = R"(
layout(binding = 1) uniform sampler3D table;
uniform int param;   // 0 thesis, 1 angle, 2 angle-sorted
uniform vec3 dims;   // N0, N1, N2
float angle_fraction(float d0, float d) {
  float alpha = acos(min(d0, 1.0));
  return alpha > 0.0 ? min(1.0, atan(d, d0) / alpha) : 0.0;
}
float node(float s, float n) { return (0.5 + (n - 1.0) * s) / n; }
float table_edge_term(float d0, float a, float b) {
  bool same = a * b >= 0.0;
  float d1 = min(abs(a), 1.0), d2 = min(abs(b), 1.0);
  vec3 t;
  if (param == 0) {
    t = vec3(d0, d1, d2);
  } else if (param == 1) {
    t = vec3(clamp(d0, 0.0, 1.0), angle_fraction(d0, d1), angle_fraction(d0, d2));
  } else {
    float u1 = angle_fraction(d0, d1), u2 = angle_fraction(d0, d2);
    t = vec3(node(acos(clamp(d0, 0.0, 1.0)) / 1.57079632679, dims.x), node(min(u1, u2), dims.y),
             node(max(u1, u2), dims.z));
  }
  vec2 stored = texture(table, t).rg;
  return same ? stored.r : stored.g;
}
layout(binding = 2) uniform sampler2D ama4d;
uniform int ama4d_n;
float ama4d_edge_term(vec2 A, vec2 B) {
  float n = float(ama4d_n);
  // The nearest tile for A: texel centres at -1 + 2 (i + 0.5) / n.
  vec2 tile = clamp(floor((A + 1.0) * 0.5 * n), 0.0, n - 1.0);
  // Bilinear for B, clamped to the tile's own texel centres so no neighbour bleeds in.
  vec2 inside = clamp((B + 1.0) * 0.5 * n - 0.5, 0.0, n - 1.0);
  return texture(ama4d, (tile * n + inside + 0.5) / (n * n)).r;
}
)";

std::string CoverageMode::name() const {
  if (kind == Kind::table && table != nullptr) return table->name();
  return kind == Kind::solid_angle ? "solid" : "analytic";
}

int CoverageMode::shader_mode() const {
  if (kind == Kind::table && table != nullptr) return table->shader_mode();
  return kind == Kind::solid_angle ? 1 : 0;
}

CoverageTable::CoverageTable(const std::filesystem::path& file) : name_(file.filename().string()) {
  LoadedTable loaded = load_table(file);
  if (auto* sphere = std::get_if<Sphere3dTable>(&loaded.table)) {
    table_ = std::move(*sphere);
  } else if (auto* ama = std::get_if<Ama4dTable>(&loaded.table)) {
    if (ama->light != "disk")
      throw InputError(file.string() + ": an ama4d table for a '" + ama->light +
                       "' light, but the viewer's lights are spheres (wedge.light 'disk')");
    table_ = std::move(*ama);
  } else {
    throw InputError(file.string() + ": expected a sphere3d or ama4d table, found wedge.kind '" +
                     loaded.image.attributes.kind + "'");
  }
}

CoverageTable::~CoverageTable() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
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
  } else {
    const Ama4dTable& ama = std::get<Ama4dTable>(table_);
    const int side = ama.n * ama.n;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_R32F, side, side);
    // Row y of the atlas is texture row y, so t = (y + 0.5) / side as the lookup assumes.
    glTextureSubImage2D(texture_, 0, 0, 0, side, side, GL_RED, GL_FLOAT, ama.coverage.data());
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
    glBindTextureUnit(1, texture_);
    glUniform1i(program.uniform("param"), param == "thesis" ? 0 : param == "angle" ? 1 : 2);
    glUniform3f(program.uniform("dims"), float(sphere->dims.n0), float(sphere->dims.n1),
                float(sphere->dims.n2));
  } else {
    glBindTextureUnit(2, texture_);
    glUniform1i(program.uniform("ama4d_n"), std::get<Ama4dTable>(table_).n);
  }
}

}  // namespace wedge::viewer
