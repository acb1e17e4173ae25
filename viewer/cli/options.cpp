#include <sstream>
#include <vector>

#include "core/cli_main.h"
#include "core/errors.h"
#include "viewer/cli/commands.h"

namespace wedge::viewer::cli {

void parse_size(const std::string& text, RenderOptions& render) {
  int width = 0, height = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> width >> x >> height) || x != 'x' || width <= 0 || height <= 0 || width > 8192 ||
      height > 8192)
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT, each 1 to 8192");
  render.width = width;
  render.height = height;
}

Camera camera_for(const Aabb& bounds, const std::string& eye_target, double fov) {
  Camera camera = default_camera(bounds);
  if (!eye_target.empty()) {
    const std::vector<double> values = comma_separated_numbers(eye_target, "--camera");
    if (values.size() != 6)
      throw UsageError("--camera " + eye_target + ": expected ex,ey,ez,tx,ty,tz (eye, target)");
    camera.eye = {values[0], values[1], values[2]};
    camera.target = {values[3], values[4], values[5]};
    if (camera.eye == camera.target)
      throw UsageError("--camera " + eye_target + ": the eye and the target coincide");
  }
  if (fov != 0) camera.fov_y_degrees = fov;
  return camera;
}

}  // namespace wedge::viewer::cli
