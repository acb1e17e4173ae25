#include "formats/detail/gltf_values.h"

#include <cmath>

#include "core/errors.h"

namespace wedge {

tinygltf::Value aabb_value(const Aabb& box) {
  return tinygltf::Value(
      JsonObject{{"min", number_array(box.min)}, {"max", number_array(box.max)}});
}

ValueReader::ValueReader(const tinygltf::Value& object, std::string where, std::string path)
    : object_(object), where_(std::move(where)), path_(std::move(path)) {
  if (!object_.IsObject()) throw InputError(where_ + ": " + path_ + ": expected a JSON object");
}

std::string ValueReader::at(const std::string& key) const {
  return where_ + ": " + path_ + "." + key;
}

const tinygltf::Value& ValueReader::member(const std::string& key) const {
  if (!object_.Has(key)) throw InputError(at(key) + ": missing");
  return object_.Get(key);
}

std::uint64_t ValueReader::count(const std::string& key, std::uint64_t limit) const {
  const tinygltf::Value& value = member(key);
  if (!value.IsNumber()) throw InputError(at(key) + ": expected an integer");
  const double number = value.GetNumberAsDouble();
  if (!(number >= 0) || number != std::floor(number) || number > static_cast<double>(limit)) {
    throw InputError(at(key) + ": expected an integer in [0, " + std::to_string(limit) +
                     "], found " + std::to_string(number));
  }
  return static_cast<std::uint64_t>(number);
}

double ValueReader::number(const std::string& key) const {
  const tinygltf::Value& value = member(key);
  if (!value.IsNumber() || !std::isfinite(value.GetNumberAsDouble()))
    throw InputError(at(key) + ": expected a finite number");
  return value.GetNumberAsDouble();
}

bool ValueReader::boolean(const std::string& key) const {
  const tinygltf::Value& value = member(key);
  if (!value.IsBool()) throw InputError(at(key) + ": expected true or false");
  return value.Get<bool>();
}

std::string ValueReader::string(const std::string& key) const {
  const tinygltf::Value& value = member(key);
  if (!value.IsString()) throw InputError(at(key) + ": expected a string");
  return value.Get<std::string>();
}

std::vector<double> ValueReader::finite_numbers(const std::string& key, int count) const {
  const tinygltf::Value& value = member(key);
  const std::string expected = ": expected " + std::to_string(count) + " finite numbers";
  if (!value.IsArray() || value.ArrayLen() != static_cast<size_t>(count))
    throw InputError(at(key) + expected);
  std::vector<double> result;
  for (int i = 0; i < count; ++i) {
    const tinygltf::Value& element = value.Get(i);
    if (!element.IsNumber() || !std::isfinite(element.GetNumberAsDouble()))
      throw InputError(at(key) + expected);
    result.push_back(element.GetNumberAsDouble());
  }
  return result;
}

std::array<double, 3> ValueReader::vec3(const std::string& key) const {
  const std::vector<double> v = finite_numbers(key, 3);
  return {v[0], v[1], v[2]};
}

std::array<double, 2> ValueReader::vec2(const std::string& key) const {
  const std::vector<double> v = finite_numbers(key, 2);
  return {v[0], v[1]};
}

bool ValueReader::has(const std::string& key) const { return object_.Has(key); }

Aabb ValueReader::aabb(const std::string& key) const {
  const ValueReader box = object(key);
  Aabb result;
  result.min = box.vec3("min");
  result.max = box.vec3("max");
  for (int a = 0; a < 3; ++a)
    if (result.min[a] > result.max[a]) throw InputError(at(key) + ": min exceeds max");
  return result;
}

size_t ValueReader::array_size(const std::string& key) const {
  if (!object_.Has(key)) return 0;  // tinygltf writes no empty arrays, so absent means empty
  const tinygltf::Value& value = member(key);
  if (!value.IsArray()) throw InputError(at(key) + ": expected an array");
  return value.ArrayLen();
}

ValueReader ValueReader::element(const std::string& key, size_t index) const {
  if (index >= array_size(key)) throw InputError(at(key) + ": index past the end");
  return ValueReader(member(key).Get(static_cast<int>(index)), where_,
                     path_ + "." + key + "[" + std::to_string(index) + "]");
}

ValueReader ValueReader::object(const std::string& key) const {
  return ValueReader(member(key), where_, path_ + "." + key);
}

}  // namespace wedge
