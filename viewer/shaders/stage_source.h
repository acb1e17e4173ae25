// One embedded GLSL stage, as embed_shaders.py generates them (viewer_shaders.h and the
// tests' test_shaders.h) and viewer/gl/program.h compiles them.
#pragma once

#include <span>
#include <string_view>

namespace wedge::viewer::shaders {

/// One stage file, includes expanded.
struct StageSource {
  std::string_view file;    ///< e.g. "wedge_hull.vert.glsl"; its suffix names the stage
  std::string_view source;  ///< the GLSL GL compiles
  /// The file names that the source's #line source-string numbers index.
  std::span<const std::string_view> files;
};

}  // namespace wedge::viewer::shaders
