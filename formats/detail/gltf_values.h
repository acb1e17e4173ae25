// Reading and writing the JSON values of glTF extensions (tinygltf::Value) with checks:
// every member a reader needs is tested for presence and type, and failures name the
// JSON path, so a corrupt or hostile asset gets a clear error instead of a crash.
#pragma once

#include <tiny_gltf.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "formats/aabb.h"

namespace wedge {

/// A JSON object under construction.
using JsonObject = tinygltf::Value::Object;

/// `value` as a tinygltf number array.
template <size_t N>
tinygltf::Value number_array(const std::array<double, N>& value) {
  tinygltf::Value::Array array;
  for (double element : value) array.emplace_back(element);
  return tinygltf::Value(array);
}
/// {"min": [...], "max": [...]}.
tinygltf::Value aabb_value(const Aabb& box);

/// Checked reads from an extension object. `path` names the object in errors
/// (e.g. "WEDGE_shadow_asset.meshes[2]"); `where` starts every message (the file name).
class ValueReader {
 public:
  ValueReader(const tinygltf::Value& object, std::string where, std::string path);

  /// The member `key`, required to exist.
  const tinygltf::Value& member(const std::string& key) const;
  /// A non-negative integer member no larger than `limit`.
  std::uint64_t count(const std::string& key, std::uint64_t limit) const;
  /// A finite number member.
  double number(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::array<double, 3> vec3(const std::string& key) const;
  std::array<double, 2> vec2(const std::string& key) const;
  /// True when the member `key` exists.
  bool has(const std::string& key) const;
  Aabb aabb(const std::string& key) const;
  /// The length of array member `key`; 0 when it is absent (writers drop empty arrays).
  size_t array_size(const std::string& key) const;
  /// Element `index` of array member `key`, as a reader of its object.
  ValueReader element(const std::string& key, size_t index) const;
  /// A reader of the object member `key`.
  ValueReader object(const std::string& key) const;
  /// The message prefix "where: path.key".
  std::string at(const std::string& key) const;

 private:
  /// An array member of exactly `count` finite numbers.
  std::vector<double> finite_numbers(const std::string& key, int count) const;

  const tinygltf::Value& object_;
  std::string where_, path_;
};

}  // namespace wedge
