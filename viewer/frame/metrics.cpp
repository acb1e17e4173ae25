#include "viewer/frame/metrics.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace wedge::viewer {

const std::vector<float>* light_visibility(const FloatImage& dump, size_t light) {
  const auto it =
      std::find(dump.channel_names.begin(), dump.channel_names.end(), visibility_channel(light));
  if (it == dump.channel_names.end()) return nullptr;
  return &dump.channels[size_t(it - dump.channel_names.begin())];
}

bool within_range(const FrameResult& frame, size_t pixel, const AssetLight& light) {
  if (light.range <= 0) return true;
  double squared = 0;
  for (size_t a = 0; a < 3; ++a) {
    const double d = frame.positions[4 * pixel + a] - light.position[a];
    squared += d * d;
  }
  return squared <= light.range * light.range;
}

std::string visibility_channel(size_t light) {
  std::string name = "V";  // appended, not "V" + ...: GCC 12 warns falsely (-Wrestrict) on that
  name += std::to_string(light);
  return name;
}

FloatImage visibility_image(const FrameResult& frame) {
  FloatImage image;
  image.width = frame.width;
  image.height = frame.height;
  for (size_t l = 0; l < frame.visibility.size(); ++l) {
    image.channel_names.push_back(visibility_channel(l));
    image.channels.push_back(frame.visibility[l]);
  }
  return image;
}

ErrorMetrics compare_visibility(const FrameResult& frame, const FloatImage& reference,
                                const std::vector<AssetLight>& lights,
                                const std::string& reference_name) {
  if (reference.width != frame.width || reference.height != frame.height)
    throw InputError(reference_name + ": " + std::to_string(reference.width) + " x " +
                     std::to_string(reference.height) + ", but the frame is " +
                     std::to_string(frame.width) + " x " + std::to_string(frame.height));
  ErrorMetrics metrics;
  double squared = 0;
  size_t over = 0;
  for (size_t l = 0; l < frame.visibility.size(); ++l) {
    const std::vector<float>* channel = light_visibility(reference, l);
    if (channel == nullptr)
      throw InputError(reference_name + ": no channel " + visibility_channel(l));
    const std::vector<float>& truth = *channel;
    for (size_t p = 0; p < truth.size(); ++p) {
      if (std::isnan(frame.positions[4 * p]) || !within_range(frame, p, lights[l])) continue;
      const double error = std::abs(double(frame.visibility[l][p]) - truth[p]);
      squared += error * error;
      if (error > metrics.max) {
        metrics.max = error;
        metrics.worst = {
            int(p % size_t(frame.width)),
            int(p / size_t(frame.width)),
            l,
            {frame.positions[4 * p], frame.positions[4 * p + 1], frame.positions[4 * p + 2]},
            frame.visibility[l][p],
            truth[p]};
      }
      over += error > 0.05;
      ++metrics.pixels;
    }
  }
  if (metrics.pixels > 0) {
    metrics.rms = std::sqrt(squared / double(metrics.pixels));
    metrics.share_over_0_05 = double(over) / double(metrics.pixels);
  }
  return metrics;
}

Spread spread_of(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  const size_t half = values.size() / 2;
  // An even count has two middle values; the median is their mean, not the larger one.
  const double median =
      values.size() % 2 == 1 ? values[half] : 0.5 * (values[half - 1] + values[half]);
  return {median, values.front(), values.back()};
}

}  // namespace wedge::viewer
