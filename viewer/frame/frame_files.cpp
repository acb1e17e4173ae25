#include "viewer/frame/frame_files.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "formats/image_files.h"
#include "viewer/frame/metrics.h"

namespace wedge::viewer {

namespace {

FloatImage dump_header(const FrameResult& frame, const ShadowAsset& asset,
                       const std::string& method, const std::string& scene_name) {
  FloatImage image;
  image.width = frame.width;
  image.height = frame.height;
  nlohmann::json lights = nlohmann::json::array();
  for (const AssetLight& light : asset.lights) {
    if (light.shape != AssetLightShape::rect) {
      lights.push_back({{"shape", "sphere"}, {"center", light.position}, {"radius", light.radius}});
      continue;
    }
    // docs/dumps.md (the contract's section 9).
    nlohmann::json entry = {{"shape", "rect"},
                            {"center", light.position},
                            {"u", light.axis_u},
                            {"v", light.axis_v},
                            {"halfSize", light.half_size}};
    if (!light.texture.png.empty()) {
      entry["texture"] = light.texture.file_name;
      entry["textureSha256"] = light.texture.sha256;
    }
    lights.push_back(std::move(entry));
  }
  image.attributes = {
      {"wedge.method", method}, {"wedge.scene", scene_name}, {"wedge.lights", lights.dump()}};
  return image;
}

}  // namespace

void write_visibility_dump(const std::filesystem::path& file, const FrameResult& frame,
                           const ShadowAsset& asset, const std::string& method,
                           const std::string& scene_name) {
  FloatImage image = visibility_image(frame);
  image.attributes = dump_header(frame, asset, method, scene_name).attributes;
  write_float_exr(file, image);
}

void write_position_dump(const std::filesystem::path& file, const FrameResult& frame,
                         const ShadowAsset& asset, const std::string& method,
                         const std::string& scene_name) {
  FloatImage image = dump_header(frame, asset, method, scene_name);
  const size_t pixels = size_t(frame.width) * size_t(frame.height);
  for (size_t a = 0; a < 3; ++a) {
    image.channel_names.push_back(std::string(1, char('X' + a)));
    std::vector<float> channel(pixels);
    for (size_t p = 0; p < pixels; ++p) channel[p] = frame.positions[4 * p + a];
    image.channels.push_back(std::move(channel));
  }
  write_float_exr(file, image);
}

std::vector<std::uint8_t> shaded_rgb(const FrameResult& frame, const ShadowAsset& asset) {
  const size_t pixels = size_t(frame.width) * size_t(frame.height);
  std::vector<std::uint8_t> rgb(3 * pixels);
  for (size_t p = 0; p < pixels; ++p) {
    const float* position = &frame.positions[4 * p];
    if (std::isnan(position[0])) {
      rgb[3 * p] = 20, rgb[3 * p + 1] = 24, rgb[3 * p + 2] = 40;
      continue;
    }
    const float* normal = &frame.normals[4 * p];
    double light_sum = 0.15;  // ambient
    for (size_t l = 0; l < asset.lights.size() && l < frame.visibility.size(); ++l) {
      double to[3], length = 0;
      for (int a = 0; a < 3; ++a) {
        to[a] = asset.lights[l].position[size_t(a)] - position[a];
        length += to[a] * to[a];
      }
      length = std::sqrt(length);
      if (asset.lights[l].range > 0 && length > asset.lights[l].range)
        continue;  // out of its reach
      const double lambert = std::abs(normal[0] * to[0] + normal[1] * to[1] + normal[2] * to[2]) /
                             std::max(length, 1e-9);
      light_sum += 0.85 * lambert * frame.visibility[l][p] / double(asset.lights.size());
    }
    const auto value = std::uint8_t(std::lround(255 * std::pow(std::min(1.0, light_sum), 1 / 2.2)));
    rgb[3 * p] = rgb[3 * p + 1] = rgb[3 * p + 2] = value;
  }
  return rgb;
}

void write_screenshot(const std::filesystem::path& file, const FrameResult& frame,
                      const ShadowAsset& asset) {
  write_rgb_png(file, frame.width, frame.height, shaded_rgb(frame, asset));
}

}  // namespace wedge::viewer
