#include <cstdio>
#include <cstdlib>

#include <facet/render/gl/Gl.hpp>

#include "GlTestContext.hpp"

namespace facet::test {

void pinTestPlatform() {
    const char* chosen = std::getenv("FACET_TEST_EGL_PLATFORM");
    ::setenv("FACET_EGL_PLATFORM", chosen && *chosen ? chosen : "surfaceless", 1);
}

runtime::GlContext& glContext() {
    static std::unique_ptr<runtime::GlContext> context = [] {
        pinTestPlatform();
        runtime::ContextOptions o;
        o.kind = runtime::ContextKind::Headless;
        o.debug = true;
        auto c = runtime::createGlContext(o);
        if (!c) {
            std::fprintf(stderr, "cannot create the test GL context: %s\n", c.error().toString().c_str());
            std::abort();
        }
        return std::move(*c);
    }();
    return *context;
}

void GlTest::SetUp() {
    glContext().makeCurrent();
    render::gl::takeErrorCount();  // start clean
}

void GlTest::TearDown() { EXPECT_EQ(render::gl::takeErrorCount(), 0) << "OpenGL errors were reported during the test"; }

}  // namespace facet::test
