#include "viewer/interactive.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "formats/image_files.h"
#include "meshprep/scene_build.h"
#include "viewer/frame/frame_files.h"
#include "viewer/frame/light_outline.h"
#include "viewer/gl/window.h"
#include "viewer/methods/method_registry.h"

namespace wedge::viewer {

namespace {

// Turns the eye about the target: yaw about the up axis, pitch about the side axis.
void orbit(Camera& camera, double yaw, double pitch) {
  const glm::dvec3 offset = camera.eye - camera.target;
  const glm::dvec3 side = glm::normalize(glm::cross(offset, camera.up));
  glm::dmat4 turn = glm::rotate(glm::dmat4(1), yaw, camera.up);
  turn = glm::rotate(turn, pitch, side);
  camera.eye = camera.target + glm::dvec3(turn * glm::dvec4(offset, 0));
}

// Light 0 moved: its loop tables are recomputed for every closed caster.
void recompute_loops(ShadowAsset& asset, std::uint32_t light) {
  std::vector<AssetLoops> kept;
  for (const AssetLoops& table : asset.loops)
    if (table.light != light) kept.push_back(table);
  for (std::uint32_t m = 0; m < asset.meshes.size(); ++m)
    if (asset.meshes[m].closed)
      kept.push_back(meshprep::loop_table(asset.meshes[m], asset.lights[light], light, m));
  asset.loops = std::move(kept);
}

}  // namespace

void run_interactive(ShadowAsset asset, const InteractiveOptions& options) {
  WindowContext window(options.render.width, options.render.height, "wedgeview");
  const GpuScene scene = upload_scene(asset);
  RenderOptions render = options.render;
  std::vector<const MethodEntry*> methods;  // the M key's cycle
  for (const MethodEntry& entry : shadow_methods())
    if (entry.in_window) methods.push_back(&entry);
  const auto start = std::find_if(methods.begin(), methods.end(),
                                  [&](const MethodEntry* entry) { return entry == render.method; });
  size_t method = start == methods.end() ? 0 : size_t(start - methods.begin());
  // The method in use, prepared once for the scene, and again only when M switches
  // method or light 0 moves (its loops, so its wedges, change).
  std::unique_ptr<ShadowMethod> prepared;
  auto last = std::chrono::steady_clock::now();
  for (int frame = 1;; ++frame) {
    if (!prepared) {
      render.method = methods[method];
      prepared = prepared_method(render, scene);
    }
    const FrameResult result = render_prepared(asset, scene, render, *prepared);
    std::vector<std::uint8_t> rgb = shaded_rgb(result, asset);
    draw_light_outlines(rgb, result.width, result.height,
                        render.camera.view_projection(double(result.width) / result.height), asset);
    window.present(rgb);
    const bool last_frame = options.max_frames > 0 && frame >= options.max_frames;
    if (last_frame && !options.screenshot.empty())
      write_rgb_png(options.screenshot, window.width(), window.height(), window.read_back());
    const auto now = std::chrono::steady_clock::now();
    const WindowInput input = window.poll(std::chrono::duration<double>(now - last).count());
    last = now;
    if (last_frame || input.quit) break;
    orbit(render.camera, input.orbit_yaw, input.orbit_pitch);
    if (input.next_method) {
      method = (method + 1) % methods.size();
      prepared.reset();
    }
    const bool turned = !asset.lights.empty() && asset.lights[0].shape == AssetLightShape::rect &&
                        (input.light_yaw != 0 || input.light_tilt != 0);
    if (!asset.lights.empty() && (turned || input.light_move[0] != 0 || input.light_move[1] != 0 ||
                                  input.light_move[2] != 0)) {
      for (int a = 0; a < 3; ++a)
        asset.lights[0].position[size_t(a)] += input.light_move[size_t(a)];
      turn_light(asset.lights[0], input.light_yaw, input.light_tilt);
      recompute_loops(asset, 0);
      prepared.reset();
    }
  }
}

}  // namespace wedge::viewer
