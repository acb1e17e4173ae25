#include "formats/detail/draco_codec.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace wedge {

namespace {

const draco::PointAttribute* find_attribute(const draco::Mesh& mesh, int unique_id,
                                            const std::string& where, const char* what) {
  const draco::PointAttribute* attribute =
      unique_id < 0 ? mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION)
                    : mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(unique_id));
  if (attribute == nullptr) {
    throw InputError(where + ": the Draco mesh has no " + what + " attribute" +
                     (unique_id >= 0 ? " with id " + std::to_string(unique_id) : ""));
  }
  if (attribute->num_components() != 3) {
    throw InputError(where + ": Draco " + what + " attribute: expected 3 components, found " +
                     std::to_string(attribute->num_components()));
  }
  return attribute;
}

std::vector<std::array<float, 3>> read_float3(const draco::Mesh& mesh,
                                              const draco::PointAttribute& attribute) {
  std::vector<std::array<float, 3>> values(mesh.num_points());
  for (std::uint32_t p = 0; p < mesh.num_points(); ++p)
    attribute.ConvertValue<float, 3>(attribute.mapped_index(draco::PointIndex(p)),
                                     values[p].data());
  return values;
}

// The extent Draco's quantizer uses for all three axes: the largest one.
double quantization_range(const std::vector<std::array<float, 3>>& positions) {
  if (positions.empty()) return 1;
  std::array<float, 3> lo = positions[0], hi = positions[0];
  for (const auto& p : positions) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30f});
}

// Number of distinct grid cells the positions fall in at `bits` bits per axis, with the
// grid Draco's quantizer uses.
size_t distinct_cells(const std::vector<std::array<float, 3>>& positions, int bits) {
  std::array<float, 3> lo = positions[0];
  for (const auto& p : positions)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]);
  const double scale = (std::ldexp(1.0, bits) - 1.0) / quantization_range(positions);
  std::vector<std::array<std::int64_t, 3>> cells(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    for (int a = 0; a < 3; ++a)
      cells[i][a] = static_cast<std::int64_t>(std::floor((positions[i][a] - lo[a]) * scale + 0.5));
  }
  std::sort(cells.begin(), cells.end());
  return static_cast<size_t>(std::unique(cells.begin(), cells.end()) - cells.begin());
}

// The fewest bits in [14, 30] that keep distinct positions apart (Draco's limit is 30).
int position_bits_for(const std::vector<std::array<float, 3>>& positions) {
  if (positions.empty()) return 14;
  std::vector<std::array<float, 3>> unique_positions = positions;
  std::sort(unique_positions.begin(), unique_positions.end());
  unique_positions.erase(std::unique(unique_positions.begin(), unique_positions.end()),
                         unique_positions.end());
  for (int bits = 14; bits < 30; ++bits) {
    if (distinct_cells(unique_positions, bits) == unique_positions.size()) return bits;
  }
  return 30;
}

int add_float3_attribute(draco::Mesh& mesh, draco::GeometryAttribute::Type type,
                         const std::vector<std::array<float, 3>>& values) {
  draco::GeometryAttribute attribute;
  attribute.Init(type, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  const int id = mesh.AddAttribute(attribute, true, static_cast<std::uint32_t>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) {
    mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)),
                                          values[i].data());
  }
  return id;
}

}  // namespace

DracoMesh decode_draco_mesh(const std::uint8_t* data, size_t size, int position_id, int extra_id,
                            const std::string& where) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  auto geometry_type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!geometry_type.ok() || geometry_type.value() != draco::TRIANGULAR_MESH) {
    throw InputError(where + ": expected a Draco triangle mesh, found " +
                     (geometry_type.ok()
                          ? std::string("a point cloud")
                          : "no Draco header (" + geometry_type.status().error_msg_string() + ")"));
  }
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok())
    throw InputError(where + ": corrupt Draco data: " + decoded.status().error_msg_string());
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  DracoMesh result;
  result.positions = read_float3(*mesh, *find_attribute(*mesh, position_id, where, "POSITION"));
  if (extra_id >= 0)
    result.extra = read_float3(*mesh, *find_attribute(*mesh, extra_id, where, "extra"));
  result.triangles.resize(mesh->num_faces());
  for (std::uint32_t f = 0; f < mesh->num_faces(); ++f) {
    const auto& face = mesh->face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t point = face[k].value();
      if (point >= mesh->num_points()) {
        throw InputError(where + ": Draco face " + std::to_string(f) + " refers to point " +
                         std::to_string(point) + " of " + std::to_string(mesh->num_points()));
      }
      result.triangles[f][k] = point;
    }
  }
  return result;
}

DracoEncoded encode_draco_mesh(const std::vector<std::array<float, 3>>& positions,
                               const std::vector<std::array<float, 3>>& extra,
                               const std::vector<std::uint32_t>& indices) {
  draco::Mesh mesh;
  mesh.set_num_points(static_cast<std::uint32_t>(positions.size()));
  DracoEncoded result;
  const int position_attribute =
      add_float3_attribute(mesh, draco::GeometryAttribute::POSITION, positions);
  result.position_id = static_cast<int>(mesh.attribute(position_attribute)->unique_id());
  if (!extra.empty()) {
    const int extra_attribute =
        add_float3_attribute(mesh, draco::GeometryAttribute::GENERIC, extra);
    result.extra_id = static_cast<int>(mesh.attribute(extra_attribute)->unique_id());
  }
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    mesh.AddFace({draco::PointIndex(indices[i]), draco::PointIndex(indices[i + 1]),
                  draco::PointIndex(indices[i + 2])});
  }
  result.position_bits = position_bits_for(positions);
  result.position_step =
      quantization_range(positions) / (std::ldexp(1.0, result.position_bits) - 1.0);
  draco::Encoder encoder;
  encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, result.position_bits);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!status.ok()) throw OutputError("Draco encoding failed: " + status.error_msg_string());
  result.bytes.assign(buffer.data(), buffer.data() + buffer.size());
  return result;
}

}  // namespace wedge
