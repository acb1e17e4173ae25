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

namespace {

double positive_number(const tinygltf::Value& value, const std::string& what,
                       const std::string& key) {
  if (!value.IsNumber() || !std::isfinite(value.GetNumberAsDouble()) ||
      !(value.GetNumberAsDouble() > 0))
    throw InputError(what + ": extras.wedgeLight." + key + " must be a positive number, found " +
                     describe(value));
  return value.GetNumberAsDouble();
}

}  // namespace

std::optional<WedgeLightExtra> wedge_light_extra(const tinygltf::Value& extras,
                                                 const std::string& what) {
  if (!extras.IsObject() || !extras.Has("wedgeLight")) return std::nullopt;
  const tinygltf::Value& light = extras.Get("wedgeLight");
  if (!light.IsObject())
    throw InputError(what + ": extras.wedgeLight must be an object, found " + describe(light));
  WedgeLightExtra extra;
  const tinygltf::Value& shape = light.Get("shape");
  const std::optional<AssetLightShape> parsed =
      shape.IsString() ? parse_light_shape(shape.Get<std::string>()) : std::nullopt;
  if (!parsed)
    throw InputError(what + ": extras.wedgeLight.shape must be \"rect\" or \"sphere\", found " +
                     describe(shape));
  extra.shape = *parsed;
  if (extra.shape == AssetLightShape::rect) {
    const tinygltf::Value& size = light.Get("size");
    if (!size.IsArray() || size.ArrayLen() != 2)
      throw InputError(what + ": extras.wedgeLight.size must be [width, height], found " +
                       describe(size));
    extra.width = positive_number(size.Get(0), what, "size[0]");
    extra.height = positive_number(size.Get(1), what, "size[1]");
    if (light.Has("texture")) {
      if (!light.Get("texture").IsString() || light.Get("texture").Get<std::string>().empty())
        throw InputError(what + ": extras.wedgeLight.texture must be a file name, found " +
                         describe(light.Get("texture")));
      extra.texture = light.Get("texture").Get<std::string>();
    }
  } else {
    extra.radius = positive_number(light.Get("radius"), what, "radius");
  }
  if (light.Has("range")) {
    const tinygltf::Value& range = light.Get("range");
    if (!range.IsNumber() || !std::isfinite(range.GetNumberAsDouble()) ||
        range.GetNumberAsDouble() < 0)
      throw InputError(what + ": extras.wedgeLight.range must be a number >= 0, found " +
                       describe(range));
    extra.range = range.GetNumberAsDouble();
  }
  return extra;
}

}  // namespace wedge
