// The on-disk form of every coverage table: a scan-line EXR image whose channels hold the
// table and whose header carries the `wedge.*` attributes of docs/tables.md section 5.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wedge {

/// Current `wedge.formatVersion`. Readers refuse any other.
inline constexpr int kTableFormatVersion = 1;

/// How texel values are stored in the file.
enum class PixelStorage { half, full_float };

/// The `wedge.*` header attributes (docs/tables.md section 5).
struct TableAttributes {
  std::string kind;  ///< `sphere3d`, `ama4d` or `atan2cube`
  int format_version = kTableFormatVersion;
  std::string dims;                          ///< e.g. "32x32x32" (sphere3d), "32x32x32x32" (ama4d)
  std::string param;                         ///< parameterization name
  std::string param_mapping;                 ///< exact mapping, for anything but `thesis`
  std::string light;                         ///< light shape
  std::string sampling;                      ///< the sampling the table expects
  std::string generator;                     ///< tool and version
  double max_abs_error = 0;                  ///< measured under `sampling` against the closed form
  double rms_error = 0;                      ///< measured under the same sampling
  std::map<std::string, std::string> extra;  ///< further string attributes, e.g. texture SHA
  /// Further `wedge.*` attributes of EXR type floatvector, e.g. a 1D side table.
  std::map<std::string, std::vector<float>> float_vectors;
};

/// A table image in memory: named float channels, row-major (index y*width + x). Values
/// of a HALF table are already rounded to half, so they are exactly what a GPU reads.
struct ExrTable {
  int width = 0;
  int height = 0;
  std::vector<std::string> channel_names;
  std::vector<std::vector<float>> channels;
  PixelStorage storage = PixelStorage::half;
  bool cube_envmap = false;  ///< writes the standard `envmap` attribute as ENVMAP_CUBE
  TableAttributes attributes;

  /// The channel called `name`; throws InputError naming `source` when it is absent.
  const std::vector<float>& channel(const std::string& name, const std::string& source) const;
};

/// Parses a `wedge.dims` value such as "32x32x32": positive integers joined by 'x'.
/// Returns an empty vector when the text is not of that form.
std::vector<int> parse_dims(const std::string& text);

/// Rounds `value` to what `storage` keeps (identity for FLOAT).
float round_to_storage(float value, PixelStorage storage);

/// Writes the table atomically with ZIP compression. Throws OutputError naming `file`.
void write_exr_table(const std::filesystem::path& file, const ExrTable& table);

/// Reads a table and its attributes. Throws InputError naming the file and the attribute
/// when the file is not an EXR, is truncated, or its `wedge.kind` or
/// `wedge.formatVersion` is missing or not understood.
ExrTable read_exr_table(const std::filesystem::path& file);

/// Decodes a table from the `size` bytes at `data`, as read_exr_table does from a file's
/// bytes; `name` names the source in errors. Throws InputError.
ExrTable decode_exr_table(const std::uint8_t* data, size_t size, const std::string& name);

}  // namespace wedge
