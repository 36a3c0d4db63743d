#pragma once
// A headless GL 4.5 context shared by every GL test in a process (created on first use), with KHR_debug on, and
// a fixture that fails a test when any GL error was reported during it.
#include <gtest/gtest.h>

#include <facet/runtime/GlContext.hpp>

namespace facet::test {

// Goldens and the measured bounds of the GL tests were made on Mesa's llvmpipe; a GPU driver renders other (not
// necessarily wrong) pixels. So the tests, and the `facet` processes the CLI tests start, use the EGL
// surfaceless platform (llvmpipe) even where a GPU's EGL device exists, unless FACET_TEST_EGL_PLATFORM names
// another platform on purpose (then the goldens' driver check fails, saying so). Sets FACET_EGL_PLATFORM.
void pinTestPlatform();

// The process-wide headless context on the pinned platform; the test fails (fatally) when it cannot be created.
runtime::GlContext& glContext();

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

}  // namespace facet::test
