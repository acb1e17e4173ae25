#include "viewer/frame/difference_chart.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "core/temporary_files.h"
#include "lutgen/gnuplot.h"
#include "viewer/frame/metrics.h"
#include "viewer_charts.h"

namespace wedge::viewer {

namespace {

constexpr std::array<double, 3> kWhite = {255, 255, 255};
constexpr std::array<double, 3> kTooDark = {33, 102, 172};   // RdBu's darkest blue
constexpr std::array<double, 3> kTooBright = {178, 24, 43};  // RdBu's darkest red
constexpr std::uint8_t kBackground = 96;                     // no surface seen
constexpr double kPercentile = 0.995;
// Errors below this are not counted for the scale: most pixels of a frame are exact, and
// they would pull a percentile of all pixels to 0.
constexpr double kVisibleError = 1e-3;
// Layout in PNG pixels: the gap around panels, the bar's width, the title's and the
// bar labels' room.
constexpr int kGap = 24, kBarWidth = 24, kBarLabels = 90, kTop = 90, kBottom = 16;
constexpr int kTitleWidth = 760;  // room for the two title lines

double nice_ceiling(double value) {
  const double power = std::pow(10.0, std::floor(std::log10(value)));
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (value <= step * power * (1 + 1e-9)) return step * power;
  return 10 * power;
}

void write_raw(const std::filesystem::path& file, const std::vector<std::uint8_t>& rgb,
               const std::filesystem::path& png) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(rgb.data()), std::streamsize(rgb.size()));
  if (!out) throw OutputError(png.string() + ": cannot write its panel data " + file.string());
}

}  // namespace

std::array<std::uint8_t, 3> difference_colour(double fraction) {
  const double t = std::min(1.0, std::abs(fraction));
  const std::array<double, 3>& end = fraction < 0 ? kTooDark : kTooBright;
  std::array<std::uint8_t, 3> rgb{};
  for (size_t c = 0; c < 3; ++c)
    rgb[c] = static_cast<std::uint8_t>(std::lround(kWhite[c] + t * (end[c] - kWhite[c])));
  return rgb;
}

double difference_scale(const FrameResult& frame, const FloatImage& reference,
                        const std::vector<AssetLight>& lights) {
  std::vector<double> errors;
  for (size_t l = 0; l < frame.visibility.size() && l < lights.size(); ++l) {
    const std::vector<float>* truth = light_visibility(reference, l);
    if (truth == nullptr) continue;
    for (size_t p = 0; p < truth->size() && p < frame.visibility[l].size(); ++p)
      if (!std::isnan(frame.positions[4 * p]) && within_range(frame, p, lights[l])) {
        const double error = std::abs(double(frame.visibility[l][p]) - (*truth)[p]);
        if (error > kVisibleError) errors.push_back(error);
      }
  }
  if (errors.empty()) return 0.01;
  const size_t at = std::min(errors.size() - 1, size_t(kPercentile * double(errors.size())));
  std::nth_element(errors.begin(), errors.begin() + std::ptrdiff_t(at), errors.end());
  return std::clamp(nice_ceiling(std::max(errors[at], 1e-12)), 0.01, 1.0);
}

double write_difference_chart(const std::filesystem::path& png, const FrameResult& frame,
                              const FloatImage& reference, const std::vector<AssetLight>& lights) {
  const double scale = difference_scale(frame, reference, lights);
  const size_t pixels = size_t(frame.width) * size_t(frame.height);
  std::vector<std::filesystem::path> files;
  std::string panels, names;
  auto temporary = [&](const std::string& what) {
    files.push_back(temporary_for(png.parent_path() / (png.filename().string() + "." + what)));
    track_temporary(files.back());
    return files.back();
  };
  struct Cleanup {
    std::vector<std::filesystem::path>& files;
    ~Cleanup() {
      for (const auto& file : files) {
        std::error_code ignored;
        std::filesystem::remove(file, ignored);
        untrack_temporary(file);
      }
    }
  } cleanup{files};
  for (size_t l = 0; l < lights.size() && l < frame.visibility.size(); ++l) {
    std::vector<std::uint8_t> rgb(3 * pixels, kBackground);
    if (const std::vector<float>* truth = light_visibility(reference, l)) {
      for (size_t p = 0; p < pixels && p < truth->size(); ++p) {
        if (std::isnan(frame.positions[4 * p]) || !within_range(frame, p, lights[l])) continue;
        const auto colour =
            difference_colour((double(frame.visibility[l][p]) - (*truth)[p]) / scale);
        std::copy(colour.begin(), colour.end(), rgb.begin() + std::ptrdiff_t(3 * p));
      }
    }
    const std::filesystem::path panel = temporary("light" + std::to_string(l));
    write_raw(panel, rgb, png);
    if (!panels.empty()) panels += ' ';
    panels += panel.string();
    // gnuplot's word() splits at spaces; a light's name keeps its letters, not its blanks.
    std::string name = lights[l].name;
    std::replace(name.begin(), name.end(), ' ', '_');
    if (!names.empty()) names += ' ';
    names += name;
  }
  std::vector<std::uint8_t> bar;
  for (int i = 0; i < 256; ++i) {
    const auto colour = difference_colour((i + 0.5) / 128.0 - 1.0);
    // Two columns: gnuplot draws no image one pixel wide.
    for (int column = 0; column < 2; ++column) bar.insert(bar.end(), colour.begin(), colour.end());
  }
  const std::filesystem::path bar_file = temporary("bar");
  write_raw(bar_file, bar, png);
  const int count = static_cast<int>(std::min(lights.size(), frame.visibility.size()));
  const int total_width =
      std::max(kTitleWidth, kGap + count * (frame.width + kGap) + kBarWidth + kBarLabels);
  const int total_height = kTop + frame.height + kBottom;
  render_gnuplot(png, charts::difference,
                 {{"panels", gnuplot_string(panels)},
                  {"names", gnuplot_string(names)},
                  {"width", std::to_string(frame.width)},
                  {"height", std::to_string(frame.height)},
                  {"scale", std::to_string(scale)},
                  {"bar", gnuplot_string(bar_file.string())},
                  {"gap", std::to_string(kGap)},
                  {"bar_width", std::to_string(kBarWidth)},
                  {"bottom", std::to_string(kBottom)},
                  {"total_width", std::to_string(total_width) + ".0"},
                  {"total_height", std::to_string(total_height) + ".0"}},
                 {total_width, total_height});
  return scale;
}

}  // namespace wedge::viewer
