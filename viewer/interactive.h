// The interactive viewer: a GLFW window showing the asset with a shadow method; arrows
// orbit the camera, M switches method, W/A/S/D/Q/E move light 0 (its silhouette loops are
// recomputed at run time, meshprep's RuntimeSilhouette), Escape quits.
#pragma once

#include <filesystem>

#include "formats/shadow_asset.h"
#include "viewer/render.h"

namespace wedge::viewer {

/// How the window runs.
struct InteractiveOptions {
  RenderOptions render;
  int max_frames = 0;                ///< quit after this many frames (0: until Escape)
  std::filesystem::path screenshot;  ///< read the window back after the last frame
};

/// Opens the window and runs until quit. Throws std::runtime_error without a display.
void run_interactive(ShadowAsset asset, const InteractiveOptions& options);

}  // namespace wedge::viewer
