#include "formats/detail/gltf_extras.h"

#include <cmath>

#include "core/errors.h"

namespace wedge {

namespace {

// The value as glTF JSON would print it, for warnings ("\"no\"", "2", "an object").
std::string describe(const tinygltf::Value& value) {
  if (value.IsString()) return "\"" + value.Get<std::string>() + "\"";
  if (value.IsNumber()) {
    std::string text = std::to_string(value.GetNumberAsDouble());
    text.erase(text.find_last_not_of('0') + 1);
    if (!text.empty() && text.back() == '.') text.pop_back();
    return text;
  }
  if (value.IsObject()) return "an object";
  if (value.IsArray()) return "an array";
  return "null";
}

}  // namespace

std::optional<bool> cast_shadows_extra(const tinygltf::Value& extras, const std::string& what,
                                       std::vector<std::string>& warnings) {
  if (!extras.IsObject() || !extras.Has("castShadows")) return std::nullopt;
  const tinygltf::Value& value = extras.Get("castShadows");
  if (value.IsBool()) return value.Get<bool>();
  // Blender's integer custom property (0 or 1) stands in for a boolean.
  if (value.IsNumber() && (value.GetNumberAsDouble() == 0 || value.GetNumberAsDouble() == 1))
    return value.GetNumberAsDouble() == 1;
  warnings.push_back(what + ": extras.castShadows is " + describe(value) +
                     " (expected true, false, 0 or 1); assumed it casts shadows");
  return std::nullopt;
}

std::optional<double> radius_extra(const tinygltf::Value& extras, const std::string& what) {
  if (!extras.IsObject() || !extras.Has("radius")) return std::nullopt;
  const tinygltf::Value& value = extras.Get("radius");
  if (!value.IsNumber() || !std::isfinite(value.GetNumberAsDouble()) ||
      !(value.GetNumberAsDouble() > 0))
    throw InputError(what + ": extras.radius must be a positive number of metres, found " +
                     describe(value));
  return value.GetNumberAsDouble();
}

}  // namespace wedge
