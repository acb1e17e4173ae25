// A sphere3d coverage table (LUT-CONVENTIONS section 2) on the GPU: the EXR atlas
// uploaded as it is into a 3D texture (same, diff) with trilinear filtering and
// clamp-to-edge, and the parameterization's lookup as GLSL.
#pragma once

#include <epoxy/gl.h>

#include <filesystem>
#include <string>

#include "lutgen/sphere3d.h"

namespace wedge::viewer {

/// A sphere3d table read from an EXR, with its GPU texture.
class CoverageTable {
 public:
  /// Reads `file`. Throws InputError naming it when it is not a sphere3d table.
  explicit CoverageTable(const std::filesystem::path& file);
  ~CoverageTable();
  CoverageTable(const CoverageTable&) = delete;
  CoverageTable& operator=(const CoverageTable&) = delete;

  /// Uploads the texture (needs a current context; once).
  void upload();
  GLuint texture() const { return texture_; }
  /// 0 thesis, 1 angle, 2 angle-sorted: the `param` uniform of kCoverageLookupGlsl.
  int param_id() const { return param_id_; }
  const Sphere3dDims& dims() const { return table_.dims; }
  const std::string& name() const { return name_; }

 private:
  Sphere3dTable table_;
  std::string name_;
  int param_id_ = 0;
  GLuint texture_ = 0;
};

/// How a wedge method evaluates the per-edge term E.
struct CoverageMode {
  enum class Kind {
    disk,         ///< the analytic disk term of LUT-CONVENTIONS 1 (area in the common plane)
    solid_angle,  ///< beyond the thesis: the cap the light subtends, in solid angle
    table,        ///< a sphere3d table
  };
  Kind kind = Kind::disk;
  CoverageTable* table = nullptr;  ///< for Kind::table
  /// "analytic", "solid" or the table's file name.
  std::string name() const;
};

/// GLSL: `float table_edge_term(float d0, float a, float b)` for signed endpoint positions
/// a, b along the edge line (from its foot F), with uniforms `table` (sampler3D, RG =
/// same, diff), `param` and `dims`; the same mapping as lutgen's parameterizations.
extern const char* const kCoverageLookupGlsl;

}  // namespace wedge::viewer
