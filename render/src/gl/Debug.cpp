// KHR_debug routing: driver messages go to the Facet log; errors and warnings are also counted so that tests
// (and the CLI in GL-debug builds) fail on any GL error, and the live GL objects so that soak tests can watch
// them. Context set-up that every Facet context needs lives here too.
#include <epoxy/gl.h>

#include <atomic>
#include <string>

#include <facet/core/Log.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render::gl {
namespace {
std::atomic<int> gErrors{0}, gWarnings{0};
std::atomic<std::int64_t> gLiveObjects{0};

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                               const GLchar* message, const void*) {
    const std::string text = "GL [" + std::to_string(id) + "] " + std::string(message, std::size_t(length));
    // A shader that does not compile is an error by value already (Program::create returns the driver's log,
    // and the caller decides: a hot reload keeps the last good program). Mesa repeats the log as a KHR_debug
    // error; counted, it would fail a GL-debug run for a failure that was handled.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
        core::logDebug(text);
    } else if (type == GL_DEBUG_TYPE_ERROR) {
        ++gErrors;
        core::logError(text);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        ++gWarnings;
        core::logWarning(text);
    } else if (severity != GL_DEBUG_SEVERITY_NOTIFICATION) {
        core::logDebug(text);
    }
}
}  // namespace

void initializeContext(bool debugOutput) {
    // Reversed-Z: depth 1 at the near plane, 0 at infinity, with [0, 1] clip depth for float precision
    // (Reed 2015, "Depth Precision Visualized").
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    if (debugOutput && (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(onDebugMessage, nullptr);
    }
    invalidateStateCache();
}

int takeErrorCount() {
    int n = gErrors.exchange(0);
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
        core::logError("GL error 0x" + std::to_string(e));
        ++n;
    }
    return n;
}

int takeDebugWarningCount() { return gWarnings.exchange(0); }

std::int64_t liveObjectCount() { return gLiveObjects.load(); }

namespace detail {
void countLiveObjects(int delta) { gLiveObjects += delta; }
}  // namespace detail

}  // namespace facet::render::gl
