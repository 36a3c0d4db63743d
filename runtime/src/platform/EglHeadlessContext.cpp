// Headless OpenGL 4.5 core through EGL without any window system.
// Order of preference: the EGL device platform (EGL_EXT_platform_device) on a device that is not Mesa's software
// device, which is how NVIDIA and other GPU drivers offer headless rendering; then Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless), which gives llvmpipe on machines without a GPU. FACET_EGL_PLATFORM=device or
// =surfaceless forces one. Rendering goes to framebuffer objects, so no EGL surface is created
// (EGL_KHR_surfaceless_context).
#include <epoxy/egl.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <facet/core/Log.hpp>
#include <facet/runtime/GlContext.hpp>

namespace facet::runtime {
namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t len = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += len)
        if ((p == list || p[-1] == ' ') && (p[len] == ' ' || p[len] == '\0')) return true;
    return false;
}

class EglHeadlessContext final : public GlContext {
public:
    EglHeadlessContext(EGLDisplay display, EGLContext context, std::string platform, int w, int h)
        : display_(display), context_(context), platform_(std::move(platform)), width_(w), height_(h) {}
    ~EglHeadlessContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    void makeCurrent() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_); }
    std::string platform() const override { return platform_; }
    bool isWindow() const override { return false; }
    void framebufferSize(int& w, int& h) const override {
        w = width_;
        h = height_;
    }

private:
    EGLDisplay display_;
    EGLContext context_;
    std::string platform_;
    int width_, height_;
};

struct Candidate {
    EGLDisplay display;
    std::string platform;
};

std::vector<Candidate> candidateDisplays(std::string& tried) {
    std::vector<Candidate> out;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const char* forced = std::getenv("FACET_EGL_PLATFORM");
    const std::string force = forced ? forced : "";
    if ((force.empty() || force == "device") && hasExtension(client, "EGL_EXT_platform_device") &&
        hasExtension(client, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (eglQueryDevicesEXT(16, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                const char* exts = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
                if (hasExtension(exts, "EGL_MESA_device_software")) continue;  // llvmpipe: surfaceless is simpler
                EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (d != EGL_NO_DISPLAY) out.push_back({d, "egl-device"});
            }
        }
        tried += "egl-device (" + std::to_string(out.size()) + " hardware devices) ";
    }
    if ((force.empty() || force == "surfaceless") && hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({d, "egl-surfaceless"});
        tried += "egl-surfaceless ";
    }
    return out;
}

}  // namespace

core::Expected<std::unique_ptr<GlContext>> createEglHeadlessContext(const ContextOptions& options) {
    std::string tried;
    std::string lastError = "no EGL platform available";
    for (const Candidate& c : candidateDisplays(tried)) {
        EGLint major = 0, minor = 0;
        if (!eglInitialize(c.display, &major, &minor)) {
            lastError = c.platform + ": eglInitialize failed";
            continue;
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            lastError = c.platform + ": desktop OpenGL not supported";
            eglTerminate(c.display);
            continue;
        }
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint numConfigs = 0;
        eglChooseConfig(c.display, configAttribs, &config, 1, &numConfigs);
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                                         EGL_CONTEXT_MINOR_VERSION, 5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE,
                                         EGL_NONE};
        EGLContext context = eglCreateContext(c.display, numConfigs ? config : nullptr, EGL_NO_CONTEXT, contextAttribs);
        if (context == EGL_NO_CONTEXT) {
            lastError = c.platform + ": cannot create an OpenGL 4.5 core context (EGL error 0x" +
                        std::to_string(eglGetError()) + ")";
            eglTerminate(c.display);
            continue;
        }
        if (!eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
            lastError = c.platform + ": eglMakeCurrent without a surface failed";
            eglDestroyContext(c.display, context);
            eglTerminate(c.display);
            continue;
        }
        return std::make_unique<EglHeadlessContext>(c.display, context, c.platform, options.width, options.height);
    }
    return core::fail("", "--headless", "cannot create a headless OpenGL 4.5 context (tried: " + tried + "): " + lastError +
                                            ". Install libegl-mesa0 and libgl1-mesa-dri for software rendering.");
}

}  // namespace facet::runtime
