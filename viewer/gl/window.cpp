#include "viewer/gl/window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <stdexcept>

#include "core/errors.h"
#include "viewer/gl/debug_output.h"

namespace wedge::viewer {

WindowContext::WindowContext(int width, int height, const std::string& title)
    : width_(width), height_(height) {
  if (!glfwInit())
    throw GraphicsError(
        "GLFW: no display to open a window on; pass --headless to render off-screen");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, gl_debug_requested() ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    glfwTerminate();
    throw GraphicsError("GLFW: could not open an OpenGL 4.5 core window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);
  if (gl_debug_requested()) capture_gl_errors();
  glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
  glTextureStorage2D(texture_, 1, GL_RGBA8, width, height);
  glCreateFramebuffers(1, &framebuffer_);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, texture_, 0);
}

WindowContext::~WindowContext() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &texture_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void WindowContext::present(const std::vector<std::uint8_t>& rgb) {
  // Upload bottom row first (GL's order), then blit onto the window's back buffer.
  std::vector<std::uint8_t> flipped(rgb.size());
  const size_t row = size_t(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::copy_n(rgb.begin() + std::ptrdiff_t(size_t(height_ - 1 - y) * row), row,
                flipped.begin() + std::ptrdiff_t(size_t(y) * row));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(texture_, 0, 0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
  glBlitNamedFramebuffer(framebuffer_, 0, 0, 0, width_, height_, 0, 0, width_, height_,
                         GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glFinish();
}

std::vector<std::uint8_t> WindowContext::read_back() const {
  std::vector<std::uint8_t> bottom_up(size_t(width_) * size_t(height_) * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  std::vector<std::uint8_t> top_down(bottom_up.size());
  const size_t row = size_t(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::copy_n(bottom_up.begin() + std::ptrdiff_t(size_t(height_ - 1 - y) * row), row,
                top_down.begin() + std::ptrdiff_t(size_t(y) * row));
  return top_down;
}

WindowInput WindowContext::poll(double seconds) {
  glfwSwapBuffers(window_);
  glfwPollEvents();
  WindowInput input;
  auto held = [&](int key) { return glfwGetKey(window_, key) == GLFW_PRESS ? 1.0 : 0.0; };
  input.orbit_yaw = (held(GLFW_KEY_RIGHT) - held(GLFW_KEY_LEFT)) * seconds;
  input.orbit_pitch = (held(GLFW_KEY_UP) - held(GLFW_KEY_DOWN)) * seconds;
  const double speed = 2.0 * seconds;  // metres per second
  input.light_move = {(held(GLFW_KEY_D) - held(GLFW_KEY_A)) * speed,
                      (held(GLFW_KEY_E) - held(GLFW_KEY_Q)) * speed,
                      (held(GLFW_KEY_S) - held(GLFW_KEY_W)) * speed};
  const bool method_key = held(GLFW_KEY_M) > 0;
  input.next_method = method_key && !method_key_down_;
  method_key_down_ = method_key;
  input.light_yaw = (held(GLFW_KEY_X) - held(GLFW_KEY_Z)) * seconds;
  input.light_tilt = (held(GLFW_KEY_F) - held(GLFW_KEY_R)) * seconds;
  input.quit = glfwWindowShouldClose(window_) || held(GLFW_KEY_ESCAPE) > 0;
  return input;
}

}  // namespace wedge::viewer
