// OpenGL 4.5 core contexts through libepoxy: headless through EGL's surfaceless platform
// (Mesa llvmpipe, no display needed), so every GL test runs in CI.
#pragma once

#include <string>

namespace wedge::viewer {

/// A current OpenGL 4.5 core context without any window or surface; rendering goes to
/// framebuffer objects. Throws std::runtime_error when EGL or the context is unavailable.
class HeadlessContext {
 public:
  HeadlessContext();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace wedge::viewer
