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
)";

std::string CoverageMode::name() const {
  if (kind == Kind::table && table != nullptr) return table->name();
  return kind == Kind::solid_angle ? "solid" : "analytic";
}

CoverageTable::CoverageTable(const std::filesystem::path& file) : name_(file.filename().string()) {
  LoadedTable loaded = load_table(file);
  if (!std::holds_alternative<Sphere3dTable>(loaded.table))
    throw InputError(file.string() + ": expected a sphere3d table, found wedge.kind '" +
                     loaded.image.attributes.kind + "'");
  table_ = std::get<Sphere3dTable>(std::move(loaded.table));
  const std::string param = table_.param->name();
  param_id_ = param == "thesis" ? 0 : param == "angle" ? 1 : 2;
}

CoverageTable::~CoverageTable() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
}

void CoverageTable::upload() {
  if (texture_ != 0) return;
  const Sphere3dDims& d = table_.dims;
  std::vector<float> interleaved(2 * table_.same.size());
  for (size_t t = 0; t < table_.same.size(); ++t) {
    interleaved[2 * t] = table_.same[t];
    interleaved[2 * t + 1] = table_.diff[t];
  }
  glCreateTextures(GL_TEXTURE_3D, 1, &texture_);
  glTextureStorage3D(texture_, 1, GL_RG32F, d.n0, d.n1, d.n2);
  // The atlas (i, k*N1 + j) is texel (i, j, k) of the 3D texture, in memory order.
  glTextureSubImage3D(texture_, 0, 0, 0, 0, d.n0, d.n1, d.n2, GL_RG, GL_FLOAT, interleaved.data());
  glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(texture_, wrap, GL_CLAMP_TO_EDGE);
}

}  // namespace wedge::viewer
