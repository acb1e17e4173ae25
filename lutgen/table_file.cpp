#include "lutgen/table_file.h"

#include "core/errors.h"
#include "core/file_io.h"
#include "core/sha256.h"

namespace wedge {

namespace {

VerifyReport verify_any(const AnyTable& table, const LightShape* shape,
                        const VerifyOptions& options) {
  if (const auto* sphere = std::get_if<Sphere3dTable>(&table))
    return verify_sphere3d(*sphere, options);
  if (const auto* ama = std::get_if<Ama4dTable>(&table)) return verify_ama4d(*ama, *shape, options);
  return verify_atan2cube(std::get<Atan2Cube>(table), options);
}

}  // namespace

AnyTable decode_any_table(const ExrTable& image, const std::string& source) {
  const std::string& kind = image.attributes.kind;
  if (kind == "sphere3d") return sphere3d_from_exr(image, source);
  if (kind == "ama4d") return ama4d_from_exr(image, source);
  return atan2cube_from_exr(image, source);
}

LoadedTable load_table(const std::filesystem::path& file) {
  ExrTable image = read_exr_table(file);
  AnyTable table = decode_any_table(image, file.string());
  return LoadedTable{file, std::move(image), std::move(table)};
}

std::unique_ptr<LightShape> light_shape_for(
    const LoadedTable& loaded, const std::optional<std::filesystem::path>& texture_override) {
  const auto& ama = std::get<Ama4dTable>(loaded.table);
  if (ama.light != "textured") return make_light_shape(ama.light, nullptr);
  std::filesystem::path texture_file;
  if (texture_override) {
    texture_file = *texture_override;
  } else {
    // The recorded file name, next to the table first, then in the working folder.
    texture_file = loaded.file.parent_path() / ama.texture_file;
    if (!file_exists(texture_file)) texture_file = ama.texture_file;
  }
  if (!file_exists(texture_file)) {
    throw InputError(loaded.file.string() + ": textured table needs its texture '" +
                     ama.texture_file +
                     "' (looked next to the table and in the working folder; "
                     "pass --texture IMG)");
  }
  const std::string sha = sha256_of_file(texture_file);
  if (sha != ama.texture_sha256) {
    throw InputError(texture_file.string() + ": SHA-256 " + sha + " does not match " +
                     loaded.file.string() + "'s wedge.textureSha256 " + ama.texture_sha256);
  }
  const LightTexture texture = load_light_texture(texture_file);
  return make_light_shape("textured", &texture);
}

VerifyReport verify_loaded(const LoadedTable& loaded, const VerifyOptions& options,
                           const std::optional<std::filesystem::path>& texture_override) {
  std::unique_ptr<LightShape> shape;
  if (std::holds_alternative<Ama4dTable>(loaded.table))
    shape = light_shape_for(loaded, texture_override);
  return verify_any(loaded.table, shape.get(), options);
}

VerifyReport measure_and_write(const std::filesystem::path& file, ExrTable image,
                               const AnyTable& table, const LightShape* shape,
                               const VerifyOptions& options) {
  const VerifyReport report = verify_any(table, shape, options);
  image.attributes.max_abs_error = report.max_error();
  image.attributes.rms_error = report.random.rms;
  write_exr_table(file, image);
  return report;
}

}  // namespace wedge
