#include "formats/detail/glb_builder.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"

namespace wedge {

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

size_t padded(size_t size) { return (size + 3) & ~size_t{3}; }

void put_word(const GlbBuilder::Sink& out, std::uint32_t word) {
  const unsigned char bytes[4] = {
      static_cast<unsigned char>(word), static_cast<unsigned char>(word >> 8),
      static_cast<unsigned char>(word >> 16), static_cast<unsigned char>(word >> 24)};
  out(bytes, 4);
}

}  // namespace

int GlbBuilder::add_view(const void* bytes, size_t size, int target) {
  bin_size_ = padded(bin_size_);
  views_.push_back({static_cast<const std::uint8_t*>(bytes), bin_size_, size});
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bin_size_;
  view.byteLength = size;
  view.target = target;
  model_.bufferViews.push_back(view);
  bin_size_ += size;
  return static_cast<int>(model_.bufferViews.size() - 1);
}

int GlbBuilder::add_owned_view(std::vector<std::uint8_t> bytes, int target) {
  owned_.push_back(std::move(bytes));
  return add_view(owned_.back(), target);
}

int GlbBuilder::add_accessor(int view, int component, int type, size_t count,
                             const std::vector<double>& min, const std::vector<double>& max) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = component;
  accessor.type = type;
  accessor.count = count;
  accessor.minValues = min;
  accessor.maxValues = max;
  model_.accessors.push_back(accessor);
  return static_cast<int>(model_.accessors.size() - 1);
}

void GlbBuilder::use_extension(const std::string& name, bool required) {
  auto add = [&](std::vector<std::string>& list) {
    if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
  };
  add(model_.extensionsUsed);
  if (required) add(model_.extensionsRequired);
}

size_t GlbBuilder::write(const Sink& out, const std::string& name) const {
  // tinygltf writes the JSON of a model without buffers; the one buffer, the BIN chunk
  // (glTF 2.0 4.4.3.3: a GLB's first buffer has no uri), is added here.
  tinygltf::Model model = model_;
  model.buffers.clear();
  std::ostringstream json_text;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, json_text, false, false))
    throw OutputError(name + ": tinygltf could not serialise the asset's JSON");
  nlohmann::json json = nlohmann::json::parse(json_text.str());
  if (bin_size_ > 0) json["buffers"] = nlohmann::json::array({{{"byteLength", bin_size_}}});
  std::string chunk = json.dump();
  chunk.resize(padded(chunk.size()), ' ');
  const size_t bin_chunk = bin_size_ > 0 ? 8 + padded(bin_size_) : 0;
  const size_t total = 12 + 8 + chunk.size() + bin_chunk;
  if (total > UINT32_MAX) throw OutputError(name + ": the asset exceeds the 4 GiB a GLB can hold");
  put_word(out, kGlbMagic);
  put_word(out, 2);
  put_word(out, static_cast<std::uint32_t>(total));
  put_word(out, static_cast<std::uint32_t>(chunk.size()));
  put_word(out, kJsonChunk);
  out(chunk.data(), chunk.size());
  if (bin_size_ > 0) {
    put_word(out, static_cast<std::uint32_t>(padded(bin_size_)));
    put_word(out, kBinChunk);
    const char zeros[4] = {0, 0, 0, 0};
    size_t at = 0;
    for (const View& view : views_) {
      out(zeros, view.offset - at);
      out(view.bytes, view.size);
      at = view.offset + view.size;
    }
    out(zeros, padded(bin_size_) - at);
  }
  return total;
}

}  // namespace wedge
