// A GLFW window with an OpenGL 4.5 core context.
#include <GLFW/glfw3.h>

#include <string>

#include <facet/runtime/GlContext.hpp>

namespace facet::runtime {
namespace {

std::string gLastGlfwError;
void onGlfwError(int code, const char* description) {
    gLastGlfwError = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}

class GlfwWindowContext final : public GlContext {
public:
    explicit GlfwWindowContext(GLFWwindow* window) : window_(window) {}
    ~GlfwWindowContext() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    std::string platform() const override { return "glfw"; }
    bool isWindow() const override { return true; }
    bool shouldClose() const override { return glfwWindowShouldClose(window_); }
    void pollEvents() override { glfwPollEvents(); }
    void swapBuffers() override { glfwSwapBuffers(window_); }
    void framebufferSize(int& w, int& h) const override { glfwGetFramebufferSize(window_, &w, &h); }
    void* nativeWindow() const override { return window_; }

private:
    GLFWwindow* window_;
};

}  // namespace

core::Expected<std::unique_ptr<GlContext>> createGlfwWindowContext(const ContextOptions& options) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) return core::fail("", "window", "cannot initialise GLFW: " + gLastGlfwError);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);  // the tonemap pass writes sRGB-encoded values itself
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window) {
        const std::string reason = gLastGlfwError;
        glfwTerminate();
        return core::fail("", "window", "cannot create an OpenGL 4.5 core window: " + reason);
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    return std::make_unique<GlfwWindowContext>(window);
}

}  // namespace facet::runtime
