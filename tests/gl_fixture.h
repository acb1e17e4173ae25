// The base of every in-process GL test: one headless GL 4.5 context per suite (EGL
// surfaceless, Mesa llvmpipe in CI), made with KHR_debug output, and every GL error
// that a test causes reported as that test's failure.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "viewer/gl/context.h"
#include "viewer/gl/debug_output.h"

namespace wedge::viewer {

class GlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("WEDGE_GL_DEBUG", "1", 1);  // debug contexts, also for tools the tests run
    context_ = std::make_unique<HeadlessContext>();
  }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { take_gl_errors(); }
  void TearDown() override {
    for (const std::string& error : take_gl_errors()) ADD_FAILURE() << error;
  }

  static inline std::unique_ptr<HeadlessContext> context_;
};

}  // namespace wedge::viewer
