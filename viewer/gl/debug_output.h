// GL errors as failures (KHR_debug, core in GL 4.3): in debug builds and wherever
// WEDGE_GL_DEBUG=1 (ctest sets it for every GL test), contexts are made as debug
// contexts with synchronous debug output, and every GL_DEBUG_TYPE_ERROR message is
// recorded. Tests fail on any recorded error; the tools exit 5 (GraphicsError) with it.
#pragma once

#include <string>
#include <vector>

namespace wedge::viewer {

/// Whether contexts are made with debug output: NDEBUG unset, or WEDGE_GL_DEBUG=1.
bool gl_debug_requested();

/// Turns on synchronous debug output in the current context and records every error
/// message from then on (other message types are ignored).
void capture_gl_errors();

/// The GL error messages recorded since the last call, oldest first; clears them.
std::vector<std::string> take_gl_errors();

/// Throws GraphicsError naming `work` and the first messages when any GL error was
/// recorded since the last take_gl_errors(); clears them.
void throw_on_gl_errors(const std::string& work);

}  // namespace wedge::viewer
