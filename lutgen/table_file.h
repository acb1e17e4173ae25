// Whole-file operations on tables: bake-then-measure-then-write, and read-then-verify.
// The measured errors go into the header (`wedge.maxAbsError`, `wedge.rmsError`), so a
// table always carries its own verified accuracy.
#pragma once

#include <filesystem>
#include <optional>
#include <variant>

#include "lutgen/verify.h"

namespace wedge {

/// Any table kind, as read from a file.
using AnyTable = std::variant<Sphere3dTable, Ama4dTable, Atan2Cube>;

/// A table read from disk.
struct LoadedTable {
  std::filesystem::path file;
  ExrTable image;
  AnyTable table;
};

/// Decodes a table image of any kind (read_exr_table already refused unknown kinds);
/// throws InputError naming `source` and the attribute.
AnyTable decode_any_table(const ExrTable& image, const std::string& source);

/// Reads and decodes a table; throws InputError naming the file and the attribute.
LoadedTable load_table(const std::filesystem::path& file);

/// The light shape a loaded ama4d table was baked for. A textured table needs its
/// texture: `texture_override` if given, else the recorded file name next to the table or
/// in the working folder,
/// and its SHA-256 must match the header. Throws InputError otherwise.
std::unique_ptr<LightShape> light_shape_for(
    const LoadedTable& loaded, const std::optional<std::filesystem::path>& texture_override);

/// Verifies any loaded table.
VerifyReport verify_loaded(const LoadedTable& loaded, const VerifyOptions& options,
                           const std::optional<std::filesystem::path>& texture_override);

/// Verifies `table`, records the measured errors in `image`'s header and writes it
/// atomically. Returns the report.
VerifyReport measure_and_write(const std::filesystem::path& file, ExrTable image,
                               const AnyTable& table, const LightShape* shape,
                               const VerifyOptions& options);

}  // namespace wedge
