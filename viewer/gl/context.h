// OpenGL 4.5 core contexts through libepoxy: headless through EGL's surfaceless platform
// (Mesa llvmpipe, no display needed), so every GL test runs in CI, or through an EGL
// device (EGL_EXT_platform_device) where there is no surfaceless platform, as with
// NVIDIA's driver.
#pragma once

#include <string>

namespace wedge::viewer {

/// A current OpenGL 4.5 core context without any window or surface; rendering goes to
/// framebuffer objects. Tries the surfaceless platform, then each EGL device; the
/// environment variable WEDGE_EGL_PLATFORM (surfaceless or device) forces one, and
/// another value throws UsageError. Throws std::runtime_error when EGL or the context is
/// unavailable.
class HeadlessContext {
 public:
  HeadlessContext();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;
  /// The EGL platform in use: "surfaceless" or "device N".
  const std::string& platform() const { return platform_; }

 private:
  std::string platform_;
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace wedge::viewer
