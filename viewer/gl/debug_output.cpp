#include "viewer/gl/debug_output.h"

#include <epoxy/gl.h>

#include <cstdlib>
#include <mutex>
#include <string_view>

#include "core/errors.h"

namespace wedge::viewer {

namespace {

std::mutex& log_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::string>& error_log() {
  static std::vector<std::string> log;
  return log;
}

void GLAPIENTRY record_message(GLenum /*source*/, GLenum type, GLuint id, GLenum /*severity*/,
                               GLsizei length, const GLchar* message, const void* /*user*/) {
  if (type != GL_DEBUG_TYPE_ERROR) return;
  const std::string_view text =
      length < 0 ? std::string_view(message) : std::string_view(message, size_t(length));
  const std::lock_guard lock(log_mutex());
  error_log().push_back("GL error " + std::to_string(id) + ": " + std::string(text));
}

}  // namespace

bool gl_debug_requested() {
#ifndef NDEBUG
  return true;
#else
  const char* value = std::getenv("WEDGE_GL_DEBUG");
  return value != nullptr && std::string_view(value) == "1";
#endif
}

void capture_gl_errors() {
  glEnable(GL_DEBUG_OUTPUT);
  // Synchronous: the callback runs inside the call that failed, so a debugger's stack
  // (and the order of the log) points at it.
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(record_message, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
  glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

std::vector<std::string> take_gl_errors() {
  const std::lock_guard lock(log_mutex());
  std::vector<std::string> errors;
  errors.swap(error_log());
  return errors;
}

void throw_on_gl_errors(const std::string& work) {
  const std::vector<std::string> errors = take_gl_errors();
  if (errors.empty()) return;
  std::string message = work + ": " + std::to_string(errors.size()) + " GL error(s); first: ";
  message += errors.front();
  throw GraphicsError(message);
}

}  // namespace wedge::viewer
