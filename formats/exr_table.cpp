#include "formats/exr_table.h"

#include <ImfChannelList.h>
#include <ImfEnvmapAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFloatVectorAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <half.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "formats/detail/exr_channels.h"
#include "formats/detail/exr_header_check.h"
#include "formats/detail/exr_memory.h"

namespace wedge {

namespace {

const char* const kKnownKinds[] = {"sphere3d", "ama4d", "atan2cube"};

// The largest table the tools bake (ama4d at N = 128) has 2^28 texels; a header that
// claims more is refused before anything is allocated.
constexpr size_t kMaxTablePixels = size_t(1) << 28;

void put_string(Imf::Header& header, const std::string& name, const std::string& value) {
  if (!value.empty()) header.insert(name, Imf::StringAttribute(value));
}

Imf::Header make_header(const ExrTable& table) {
  Imf::Header header(table.width, table.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  const TableAttributes& a = table.attributes;
  put_string(header, "wedge.kind", a.kind);
  header.insert("wedge.formatVersion", Imf::IntAttribute(a.format_version));
  put_string(header, "wedge.dims", a.dims);
  put_string(header, "wedge.param", a.param);
  put_string(header, "wedge.paramMapping", a.param_mapping);
  put_string(header, "wedge.light", a.light);
  put_string(header, "wedge.sampling", a.sampling);
  put_string(header, "wedge.generator", a.generator);
  header.insert("wedge.maxAbsError", Imf::FloatAttribute(static_cast<float>(a.max_abs_error)));
  header.insert("wedge.rmsError", Imf::FloatAttribute(static_cast<float>(a.rms_error)));
  for (const auto& [name, value] : a.extra) put_string(header, name, value);
  for (const auto& [name, values] : a.float_vectors)
    header.insert(name, Imf::FloatVectorAttribute(values));
  if (table.cube_envmap) Imf::addEnvmap(header, Imf::ENVMAP_CUBE);
  const Imf::PixelType type = table.storage == PixelStorage::half ? Imf::HALF : Imf::FLOAT;
  for (const std::string& name : table.channel_names)
    header.channels().insert(name, Imf::Channel(type));
  return header;
}

std::string string_attribute(const Imf::Header& header, const char* name) {
  const auto* attribute = header.findTypedAttribute<Imf::StringAttribute>(name);
  return attribute ? attribute->value() : std::string();
}

float float_attribute(const Imf::Header& header, const char* name) {
  const auto* attribute = header.findTypedAttribute<Imf::FloatAttribute>(name);
  return attribute ? attribute->value() : 0.0f;
}

// Every table holds coverages or angles, which are finite; a NaN or an infinity is
// corruption that interpolation would spread into every lookup near it.
void refuse_non_finite_texels(const ExrTable& table, const std::string& file) {
  for (size_t c = 0; c < table.channels.size(); ++c) {
    const std::vector<float>& values = table.channels[c];
    const auto bad = std::find_if(values.begin(), values.end(),
                                  [](float value) { return !std::isfinite(value); });
    if (bad == values.end()) continue;
    const size_t index = static_cast<size_t>(bad - values.begin());
    const size_t width = static_cast<size_t>(table.width);
    throw InputError(file + ": channel '" + table.channel_names[c] + "' texel (" +
                     std::to_string(index % width) + ", " + std::to_string(index / width) +
                     ") is " + std::to_string(*bad) + "; table texels are finite");
  }
}

TableAttributes read_attributes(const Imf::Header& header, const std::string& file) {
  TableAttributes a;
  a.kind = string_attribute(header, "wedge.kind");
  if (a.kind.empty()) {
    throw InputError(file +
                     ": attribute wedge.kind: expected one of sphere3d, ama4d, "
                     "atan2cube, found none (not a wedgebake table)");
  }
  if (std::find(std::begin(kKnownKinds), std::end(kKnownKinds), a.kind) == std::end(kKnownKinds)) {
    throw InputError(file +
                     ": attribute wedge.kind: expected sphere3d, ama4d or atan2cube, found '" +
                     a.kind + "'");
  }
  const auto* version = header.findTypedAttribute<Imf::IntAttribute>("wedge.formatVersion");
  if (!version || version->value() != kTableFormatVersion) {
    throw InputError(file + ": attribute wedge.formatVersion: expected " +
                     std::to_string(kTableFormatVersion) + ", found " +
                     (version ? std::to_string(version->value()) : std::string("none")));
  }
  a.format_version = version->value();
  a.dims = string_attribute(header, "wedge.dims");
  a.param = string_attribute(header, "wedge.param");
  a.param_mapping = string_attribute(header, "wedge.paramMapping");
  a.light = string_attribute(header, "wedge.light");
  a.sampling = string_attribute(header, "wedge.sampling");
  a.generator = string_attribute(header, "wedge.generator");
  a.max_abs_error = float_attribute(header, "wedge.maxAbsError");
  a.rms_error = float_attribute(header, "wedge.rmsError");
  for (auto it = header.begin(); it != header.end(); ++it) {
    const std::string name = it.name();
    const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
    if (text != nullptr && name.rfind("wedge.texture", 0) == 0) a.extra[name] = text->value();
    const auto* vector = dynamic_cast<const Imf::FloatVectorAttribute*>(&it.attribute());
    if (vector == nullptr || name.rfind("wedge.", 0) != 0) continue;
    for (const float value : vector->value()) {
      if (!std::isfinite(value))
        throw InputError(file + ": attribute " + name + " holds " + std::to_string(value) +
                         "; table values are finite");
    }
    a.float_vectors[name] = vector->value();
  }
  return a;
}

}  // namespace

const std::vector<float>& ExrTable::channel(const std::string& name,
                                            const std::string& source) const {
  for (size_t i = 0; i < channel_names.size(); ++i) {
    if (channel_names[i] == name) return channels[i];
  }
  throw InputError(source + ": expected a channel named '" + name + "', found none");
}

std::vector<int> parse_dims(const std::string& text) {
  std::vector<int> dims;
  size_t at = 0;
  while (true) {
    size_t end = at;
    long long value = 0;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end])) &&
           value < 1'000'000'000) {
      value = value * 10 + (text[end] - '0');
      ++end;
    }
    if (end == at || value <= 0 || value >= 1'000'000'000) return {};
    dims.push_back(static_cast<int>(value));
    if (end == text.size()) return dims;
    if (text[end] != 'x') return {};
    at = end + 1;
  }
}

float round_to_storage(float value, PixelStorage storage) {
  return storage == PixelStorage::half ? static_cast<float>(half(value)) : value;
}

void write_exr_table(const std::filesystem::path& file, const ExrTable& table) {
  write_atomically(file, [&](const std::filesystem::path& temporary) {
    try {
      Imf::Header header = make_header(table);
      std::vector<std::vector<half>> halves;
      Imf::FrameBuffer frame;
      for (size_t c = 0; c < table.channel_names.size(); ++c) {
        if (table.storage == PixelStorage::half) {
          halves.emplace_back(table.channels[c].begin(), table.channels[c].end());
          frame.insert(table.channel_names[c],
                       Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves.back().data()),
                                  sizeof(half), sizeof(half) * static_cast<size_t>(table.width)));
        } else {
          frame.insert(
              table.channel_names[c],
              Imf::Slice(Imf::FLOAT,
                         reinterpret_cast<char*>(const_cast<float*>(table.channels[c].data())),
                         sizeof(float), sizeof(float) * static_cast<size_t>(table.width)));
        }
      }
      write_exr_durably(temporary, header, frame, table.height, file.string());
    } catch (const WedgeError&) {
      throw;
    } catch (const std::exception& error) {
      throw OutputError(file.string() + ": cannot write EXR: " + error.what());
    }
  });
}

namespace {

ExrTable decode_exr_stream(Imf::IStream& stream, const std::string& name) {
  try {
    Imf::InputFile in(stream);
    const Imf::Header& header = in.header();
    ExrTable table;
    table.attributes = read_attributes(header, name);
    table.cube_envmap = Imf::hasEnvmap(header) && Imf::envmap(header) == Imf::ENVMAP_CUBE;
    bool all_half = true;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
      // A UINT channel read as float gives integers up to 4e9, not coverages.
      if (it.channel().type != Imf::HALF && it.channel().type != Imf::FLOAT)
        throw InputError(name + ": channel '" + it.name() +
                         "' holds UINT texels; a table's channels are HALF or FLOAT");
      all_half = all_half && it.channel().type == Imf::HALF;
    }
    table.storage = all_half ? PixelStorage::half : PixelStorage::full_float;
    ExrChannels read = read_exr_channels(in, name, kMaxTablePixels);
    table.width = read.width;
    table.height = read.height;
    table.channel_names = std::move(read.names);
    table.channels = std::move(read.planes);
    refuse_non_finite_texels(table, name);
    return table;
  } catch (const WedgeError&) {
    throw;
  } catch (const std::exception& error) {
    throw InputError(name + ": not a readable EXR table: " + error.what());
  }
}

}  // namespace

ExrTable read_exr_table(const std::filesystem::path& file) {
  ExrFileInput input(file);
  return decode_exr_stream(input.stream(), file.string());
}

ExrTable decode_exr_table(const std::uint8_t* data, size_t size, const std::string& name) {
  check_exr_header(data, size, name);
  ExrBytesInput stream(data, size, name);
  return decode_exr_stream(stream, name);
}

}  // namespace wedge
