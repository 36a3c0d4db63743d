// Context selection and the per-context set-up shared by both platforms.
#include <cstdlib>

#include <facet/core/Log.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/GlContext.hpp>

namespace facet::runtime {

core::Expected<std::unique_ptr<GlContext>> createGlContext(const ContextOptions& options) {
    ContextKind kind = options.kind;
    if (kind == ContextKind::Auto) {
        const char* x = std::getenv("DISPLAY");
        const char* wl = std::getenv("WAYLAND_DISPLAY");
        kind = ((x && *x) || (wl && *wl)) ? ContextKind::Window : ContextKind::Headless;
    }
    auto context = kind == ContextKind::Window ? createGlfwWindowContext(options) : createEglHeadlessContext(options);
    if (!context) return context;
    render::gl::initializeContext(options.debug);
    const auto info = render::gl::queryContextInfo();
    if (info.version.rfind("4.", 0) != 0 || info.version.substr(0, 3) < "4.5")
        return core::fail("", "", "OpenGL 4.5 is required, the context reports " + info.version);
    return context;
}

}  // namespace facet::runtime
