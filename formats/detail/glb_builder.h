// A GLB (glTF 2.0 binary container, glTF 2.0 spec section 4.4) assembled without copying
// its payload: buffer views point at the caller's arrays, and write() streams the header,
// the JSON chunk and the BIN chunk straight to a file. A 1M-triangle shadow asset is
// about 180 MB of views; tinygltf's own GLB writer copies them three times over.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

namespace wedge {

/// A glTF model whose single buffer is the concatenation of the added views.
class GlbBuilder {
 public:
  /// Adds `size` bytes at `bytes` (which must stay alive until write()) as a buffer view,
  /// 4-byte aligned as glTF requires for every accessor type, and returns its index.
  /// `target` is the view's GL target (0: none).
  int add_view(const void* bytes, size_t size, int target = 0);

  /// add_view over a vector's elements (which must stay alive until write()).
  template <typename T>
  int add_view(const std::vector<T>& values, int target = 0) {
    return add_view(values.data(), values.size() * sizeof(T), target);
  }

  /// Keeps `bytes` in the builder and adds them as a view (for data made while encoding).
  int add_owned_view(std::vector<std::uint8_t> bytes, int target = 0);

  /// Adds an accessor over `view` (-1: none, as a Draco primitive's accessors have) and
  /// returns its index.
  int add_accessor(int view, int component, int type, size_t count,
                   const std::vector<double>& min = {}, const std::vector<double>& max = {});

  /// Lists `name` in extensionsUsed, and in extensionsRequired when `required`.
  void use_extension(const std::string& name, bool required);

  /// The model whose JSON the GLB carries (its buffers are added by write()).
  tinygltf::Model& model() { return model_; }

  /// Where write() puts the GLB's bytes, in order.
  using Sink = std::function<void(const void* bytes, size_t size)>;

  /// Streams the GLB to `sink`; returns the bytes written. Throws OutputError naming
  /// `name` when tinygltf cannot serialise the JSON (the sink throws its own errors).
  size_t write(const Sink& sink, const std::string& name) const;

 private:
  struct View {
    const std::uint8_t* bytes;
    size_t offset, size;
  };
  tinygltf::Model model_;
  std::vector<View> views_;
  std::deque<std::vector<std::uint8_t>> owned_;
  size_t bin_size_ = 0;
};

}  // namespace wedge
