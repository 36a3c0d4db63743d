#pragma once
// A headless GL 4.5 context shared by every GL test in a process (created on first use), with KHR_debug on, and
// a fixture that fails a test when any GL error was reported during it.
#include <gtest/gtest.h>

#include <facet/runtime/GlContext.hpp>

namespace facet::test {

// The process-wide headless context; the test fails (fatally) when it cannot be created.
runtime::GlContext& glContext();

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

}  // namespace facet::test
