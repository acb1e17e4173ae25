// An interactive window with an OpenGL 4.5 core context (GLFW 3.3), for artists who
// preview shadows; the frames are rendered off-screen and shown by a blit.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace wedge::viewer {

/// Keys the viewer reacts to, as they are held or pressed.
struct WindowInput {
  double orbit_yaw = 0, orbit_pitch = 0;      ///< arrows: radians to turn the camera this frame
  std::array<double, 3> light_move{0, 0, 0};  ///< W/S, A/D, Q/E: metres to move light 0
  double light_yaw = 0, light_tilt = 0;       ///< Z/X, R/F: radians to turn light 0
  bool next_method = false;                   ///< M pressed
  bool quit = false;                          ///< Escape, or the window closed
};

/// A visible window whose context is current. Throws UsageError (exit 1) without a display.
class WindowContext {
 public:
  WindowContext(int width, int height, const std::string& title);
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  /// Shows 8-bit RGB pixels (top row first, the window's size) and swaps buffers.
  void present(const std::vector<std::uint8_t>& rgb);
  /// The window's back buffer as presented last, RGB, top row first.
  std::vector<std::uint8_t> read_back() const;
  /// Polls events; `seconds` scales held keys into motion.
  WindowInput poll(double seconds);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GLFWwindow* window_ = nullptr;
  int width_, height_;
  unsigned texture_ = 0, framebuffer_ = 0;
  bool method_key_down_ = false;
};

}  // namespace wedge::viewer
