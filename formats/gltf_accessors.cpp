#include "formats/detail/gltf_accessors.h"

#include <algorithm>
#include <cstring>

#include "core/errors.h"

namespace wedge {

namespace {

const tinygltf::Accessor& accessor_at(const tinygltf::Model& model, int index,
                                      const std::string& where) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    throw InputError(where + ": accessor " + std::to_string(index) + " does not exist (" +
                     std::to_string(model.accessors.size()) + " accessors)");
  }
  return model.accessors[static_cast<size_t>(index)];
}

struct ByteRange {
  const std::uint8_t* data;
  size_t length;
};

ByteRange buffer_view_range(const tinygltf::Model& model, int index, const std::string& where) {
  if (index < 0 || static_cast<size_t>(index) >= model.bufferViews.size()) {
    throw InputError(where + ": buffer view " + std::to_string(index) + " does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(index)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
    throw InputError(where + ": buffer view " + std::to_string(index) + " names a missing buffer");
  const auto& bytes = model.buffers[static_cast<size_t>(view.buffer)].data;
  if (view.byteOffset > bytes.size() || view.byteLength > bytes.size() - view.byteOffset) {
    throw InputError(where + ": buffer view " + std::to_string(index) + " spans bytes " +
                     std::to_string(view.byteOffset) + "+" + std::to_string(view.byteLength) +
                     " of a " + std::to_string(bytes.size()) + "-byte buffer");
  }
  return {bytes.data() + view.byteOffset, view.byteLength};
}

// Checks that `count` elements of `element_size` bytes at `stride` fit the view, then
// returns a pointer to the first element.
const std::uint8_t* element_base(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                                 size_t element_size, size_t& stride, const std::string& where) {
  if (accessor.sparse.isSparse) throw InputError(where + ": sparse accessors are not supported");
  if (accessor.bufferView < 0) throw InputError(where + ": the accessor has no buffer view");
  const ByteRange range = buffer_view_range(model, accessor.bufferView, where);
  const auto& view = model.bufferViews[static_cast<size_t>(accessor.bufferView)];
  stride = view.byteStride != 0 ? view.byteStride : element_size;
  if (stride < element_size) throw InputError(where + ": byte stride smaller than an element");
  const size_t count = accessor.count;
  if (count == 0) return range.data;
  // offset + (count - 1) * stride + element_size <= length, without overflow.
  if (accessor.byteOffset > range.length || range.length - accessor.byteOffset < element_size ||
      count - 1 > (range.length - accessor.byteOffset - element_size) / stride) {
    throw InputError(where + ": accessor of " + std::to_string(count) + " elements overruns its " +
                     std::to_string(range.length) + "-byte buffer view");
  }
  return range.data + accessor.byteOffset;
}

// One component as a float; normalized integers map to [-1, 1] or [0, 1] as glTF 2.0
// section 3.11 says (KHR_mesh_quantization positions are often unnormalized integers).
float component_value(const std::uint8_t* at, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, at, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(at[0]);
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? at[0] / 255.0f : at[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, at, 2);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    default: {
      std::uint16_t v;
      std::memcpy(&v, at, 2);
      return normalized ? v / 65535.0f : v;
    }
  }
}

}  // namespace

size_t accessor_count(const tinygltf::Model& model, int index, const std::string& where) {
  return accessor_at(model, index, where).count;
}

std::vector<std::array<float, 3>> read_vec3_accessor(const tinygltf::Model& model, int index,
                                                     const std::string& where) {
  const tinygltf::Accessor& accessor = accessor_at(model, index, where);
  if (accessor.type != TINYGLTF_TYPE_VEC3) throw InputError(where + ": expected a VEC3 accessor");
  const int type = accessor.componentType;
  const size_t component =
      type == TINYGLTF_COMPONENT_TYPE_FLOAT                                                     ? 4
      : (type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) ? 1
      : (type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
          ? 2
          : 0;
  if (component == 0) throw InputError(where + ": expected float, byte or short VEC3 components");
  size_t stride = 0;
  const std::uint8_t* base = element_base(model, accessor, 3 * component, stride, where);
  std::vector<std::array<float, 3>> values(accessor.count);
  for (size_t i = 0; i < values.size(); ++i) {
    for (size_t c = 0; c < 3; ++c)
      values[i][c] = component_value(base + i * stride + c * component, type, accessor.normalized);
  }
  return values;
}

std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int index,
                                               const std::string& where) {
  const tinygltf::Accessor& accessor = accessor_at(model, index, where);
  size_t size = 0;
  switch (accessor.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      size = 1;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      size = 2;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      size = 4;
      break;
    default:
      throw InputError(where + ": expected unsigned integer indices");
  }
  if (accessor.type != TINYGLTF_TYPE_SCALAR) throw InputError(where + ": expected SCALAR indices");
  size_t stride = 0;
  const std::uint8_t* base = element_base(model, accessor, size, stride, where);
  std::vector<std::uint32_t> values(accessor.count);
  for (size_t i = 0; i < values.size(); ++i) {
    const std::uint8_t* element = base + i * stride;
    if (size == 1) {
      values[i] = element[0];
    } else if (size == 2) {
      std::uint16_t v;
      std::memcpy(&v, element, 2);
      values[i] = v;
    } else {
      std::memcpy(&values[i], element, 4);
    }
  }
  return values;
}

std::vector<std::uint8_t> read_buffer_view(const tinygltf::Model& model, int index,
                                           const std::string& where) {
  const ByteRange range = buffer_view_range(model, index, where);
  return {range.data, range.data + range.length};
}

}  // namespace wedge
