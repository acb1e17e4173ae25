// A coverage table on the GPU, as viewer/shaders/coverage_lookup.glsl samples it:
//  - sphere3d (docs/tables.md section 2): the EXR atlas uploaded as it is into a 3D texture
//    (same, diff) with trilinear filtering and clamp-to-edge, in any parameterization;
//  - ama4d (docs/tables.md section 3), for a disk light: the (N*N) x (N*N) atlas as a 2D
//    texture, sampled as its layout says (`endpoints`: nearest tile for A and bilinear
//    inside the tile for B; `sector-triangle`: four bilinear fetches blended in A, and
//    the sector table as a 1D texture);
//  - a textured light's own texels, for its exact term with no table
//    (textured_light_term.glsl): weight and row prefix per texel as an RG32F texture.
#pragma once

#include <epoxy/gl.h>

#include <filesystem>
#include <glm/vec2.hpp>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "formats/shadow_asset.h"
#include "lutgen/ama4d.h"
#include "lutgen/sphere3d.h"
#include "shader_interface.h"
#include "viewer/gl/program.h"

namespace wedge::viewer {

/// A textured rectangle light's texels as its exact shader term reads them.
struct LightTexels {
  int width = 0, height = 0;
  std::vector<glm::dvec2> texels;  ///< TexturedLight::normalized_texels
  std::string texture_sha256;      ///< of the texture they come from
};

/// The texels of `light`, a textured rectangle, for its exact term. Throws InputError
/// naming the light when its PNG does not decode.
LightTexels light_texels_of(const AssetLight& light);

/// A sphere3d or ama4d table read from an EXR, with its GPU texture.
class CoverageTable {
 public:
  /// Reads `file`. Throws InputError naming it when it is neither a sphere3d nor an ama4d
  /// table.
  explicit CoverageTable(const std::filesystem::path& file);
  /// A table already in memory (an ama4d table, any sphere3d table, or a textured light's
  /// texels), called `name`.
  CoverageTable(std::variant<Sphere3dTable, Ama4dTable, LightTexels> table, std::string name);
  ~CoverageTable();
  CoverageTable(const CoverageTable&) = delete;
  CoverageTable& operator=(const CoverageTable&) = delete;

  /// Uploads the texture on first use (needs a current context), binds it and sets the
  /// lookup's uniforms in `program`, which must be in use and include
  /// coverage_lookup.glsl.
  void bind(const Program& program);
  /// The `coverage_mode` of the wedge shaders: gpu::coverage::sphere3d, ama4d,
  /// ama4d_sector or textured.
  int shader_mode() const;
  const std::string& name() const { return name_; }
  /// The `wedge.light` it was baked for: `disk` (sphere3d tables too), `rect` or
  /// `textured`.
  std::string light_shape() const;
  /// True when it serves `light`: a disk table a sphere light, a rect table a uniform
  /// rectangle, a textured table the rectangle whose texture has its SHA-256.
  bool serves(const AssetLight& light) const;

 private:
  void upload();

  std::variant<Sphere3dTable, Ama4dTable, LightTexels> table_;
  std::string name_;
  GLuint texture_ = 0;
  GLuint sector_texture_ = 0;  ///< sector-triangle tables' 1D sector table
};

/// The most texels on a side of a textured light's texture for which the viewer evaluates
/// its E exactly by default. The exact term walks the texel lines its region's boundary
/// crosses, so its cost grows with the texture's size: on llvmpipe, wedge-batched's
/// shadow pass at 1280x720 costs 1.1x the 31^4 table's with 16^2 texels, 1.7x with 128^2
/// and 3.2x with 512^2 (docs/tables.md section 3).
inline constexpr int kExactLightTexelsMaxSide = 128;

/// `light`'s exact texels (light_texels_of) as the coverage that serves it, named
/// "LIGHT (its texels, exact)". Throws InputError naming the light when its PNG does not
/// decode.
std::unique_ptr<CoverageTable> exact_coverage_of(const AssetLight& light);

/// The coverage a textured rectangle light gets where no table given to the viewer serves
/// it: its exact texels when neither side of its texture exceeds
/// kExactLightTexelsMaxSide, else its own sector-triangle table (textured_light_table).
/// Throws InputError naming the light when its PNG does not decode.
std::unique_ptr<CoverageTable> own_coverage_of(const AssetLight& light);

/// How a wedge method evaluates the per-edge term E.
struct CoverageMode {
  enum class Kind {
    disk,  ///< the analytic disk term of docs/coverage.md section 1 (area in the common plane)
    solid_angle,  ///< beyond the thesis: the cap the light subtends, in solid angle
    table,        ///< a sphere3d or ama4d table
  };
  Kind kind = Kind::disk;
  /// For Kind::table: the tables, each light taking the first that serves it (one
  /// --coverage table, or a `lutgen fit --for` manifest's).
  std::vector<CoverageTable*> tables;
  /// "analytic", "solid", or the tables' file names joined by " + ".
  std::string name() const;

  /// How one light's E is evaluated: the shader's `coverage_mode` and the table it reads.
  struct ForLight {
    int shader_mode = 0;             ///< gpu::coverage
    CoverageTable* table = nullptr;  ///< the table to bind, if any
  };
  /// The mode for `light`: the first table that serves the light; otherwise analytic (the
  /// disk term, or `solid`, for a sphere; the exact rect term for a uniform rectangle;
  /// `textured_table`, the light's own baked table, for a textured one).
  ForLight for_light(const AssetLight& light, CoverageTable* textured_table) const;
};

/// The shapes of `asset`'s lights as tables name them, e.g. "'disk' (sun), 'textured'
/// (softbox)".
std::string light_shapes_of(const ShadowAsset& asset);

/// Throws InputError (exit 2) naming the table's shape and the scene's when `table`
/// serves none of `asset`'s lights.
void require_table_serves_a_light(const CoverageTable& table, const ShadowAsset& asset);

}  // namespace wedge::viewer
