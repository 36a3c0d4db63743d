// GL 4.5 direct-state-access implementation of the wrappers in gl/Gl.hpp. The only file with raw gl* calls
// besides gl/Debug.cpp.
#include <epoxy/gl.h>

#include <vector>

#include <facet/core/Log.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render::gl {

namespace detail {
void deleteBuffer(std::uint32_t n) { glDeleteBuffers(1, &n); }
void deleteTexture(std::uint32_t n) { glDeleteTextures(1, &n); }
void deleteFramebuffer(std::uint32_t n) { glDeleteFramebuffers(1, &n); }
void deleteVertexArray(std::uint32_t n) { glDeleteVertexArrays(1, &n); }
void deleteProgram(std::uint32_t n) { glDeleteProgram(n); }
void deleteQuery(std::uint32_t n) { glDeleteQueries(1, &n); }
}  // namespace detail

namespace {
GLenum internalFormat(Format f) {
    switch (f) {
        case Format::Rgba8: return GL_RGBA8;
        case Format::Srgb8Alpha8: return GL_SRGB8_ALPHA8;
        case Format::Rg16: return GL_RG16;
        case Format::Rgba16: return GL_RGBA16;
        case Format::Rgba16F: return GL_RGBA16F;
        case Format::Rgba32F: return GL_RGBA32F;
        case Format::Depth32F: return GL_DEPTH_COMPONENT32F;
        case Format::Depth32FStencil8: return GL_DEPTH32F_STENCIL8;
        case Format::R32UI: return GL_R32UI;
        case Format::R8: return GL_R8;
        case Format::R32F: return GL_R32F;
    }
    return GL_RGBA8;
}
bool isDepth(Format f) { return f == Format::Depth32F || f == Format::Depth32FStencil8; }
}  // namespace

// ------------------------------------------------------------------------------------------------- Buffer

Buffer Buffer::create(std::size_t bytes, const void* data, bool dynamic) {
    Buffer b;
    GLuint name = 0;
    glCreateBuffers(1, &name);
    b.name_ = GlName<detail::deleteBuffer>(name);
    b.size_ = bytes;
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16)), data,
                         dynamic ? GL_DYNAMIC_STORAGE_BIT : 0);
    return b;
}

void Buffer::update(std::size_t offset, std::size_t bytes, const void* data) {
    if (name_ && bytes) glNamedBufferSubData(name_.get(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void Buffer::read(std::size_t offset, std::size_t bytes, void* out) const {
    if (name_ && bytes) glGetNamedBufferSubData(name_.get(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), out);
}

// ------------------------------------------------------------------------------------------------- Texture

Texture2D Texture2D::create(int width, int height, Format format, int levels, SamplerDesc sampler) {
    Texture2D t;
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    t.name_ = GlName<detail::deleteTexture>(name);
    t.width_ = width;
    t.height_ = height;
    t.format_ = format;
    t.levels_ = std::max(levels, 1);
    glTextureStorage2D(name, std::max(levels, 1), internalFormat(format), width, height);
    const GLint minFilter = sampler.mipmapped ? (sampler.linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST)
                                              : (sampler.linear ? GL_LINEAR : GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, isDepth(format) ? GL_NEAREST : minFilter);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, isDepth(format) || !sampler.linear ? GL_NEAREST : GL_LINEAR);
    const GLint wrap = sampler.repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, wrap);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, sampler.clampVertical ? GL_CLAMP_TO_EDGE : wrap);
    if (sampler.anisotropy > 1.0f && epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic"))
        glTextureParameterf(name, GL_TEXTURE_MAX_ANISOTROPY, sampler.anisotropy);
    return t;
}

Texture2D Texture2D::createArray(int width, int height, int layers, Format format) {
    Texture2D t;
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &name);
    t.name_ = GlName<detail::deleteTexture>(name);
    t.width_ = width;
    t.height_ = height;
    t.layers_ = std::max(layers, 1);
    t.format_ = format;
    glTextureStorage3D(name, 1, internalFormat(format), width, height, t.layers_);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

void Texture2D::uploadRgba8(const std::uint8_t* pixels) {
    if (!name_) return;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(name_.get(), 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

void Texture2D::uploadRgba16(const std::uint16_t* pixels) {
    if (!name_) return;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glTextureSubImage2D(name_.get(), 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_SHORT, pixels);
}

void Texture2D::uploadRgbaF(const float* pixels) {
    if (!name_) return;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(name_.get(), 0, 0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels);
}

std::vector<float> Texture2D::readRgbaF(int level) const {
    const int w = std::max(1, width_ >> level), h = std::max(1, height_ >> level);
    std::vector<float> out(std::size_t(w) * std::size_t(h) * 4);
    if (!name_) return out;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(name_.get(), level, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    return out;
}

TextureCube TextureCube::create(int size, Format format, int levels, SamplerDesc sampler) {
    TextureCube t;
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &name);
    t.name_ = GlName<detail::deleteTexture>(name);
    t.size_ = size;
    t.levels_ = std::max(levels, 1);
    t.format_ = format;
    glTextureStorage2D(name, t.levels_, internalFormat(format), size, size);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, t.levels_ > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, sampler.linear ? GL_LINEAR : GL_NEAREST);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTextureParameteri(name, wrap, GL_CLAMP_TO_EDGE);
    return t;
}

std::vector<float> TextureCube::readRgbaF(int level) const {
    const int s = std::max(1, size_ >> level);
    std::vector<float> out(std::size_t(s) * std::size_t(s) * 6 * 4);
    if (!name_) return out;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(name_.get(), level, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    return out;
}

void TextureCube::uploadRgbaF(int level, const float* sixFaces) {
    if (!name_) return;
    const int s = std::max(1, size_ >> level);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage3D(name_.get(), level, 0, 0, 0, s, s, 6, GL_RGBA, GL_FLOAT, sixFaces);
}

void TextureCube::generateMipmaps() {
    if (name_) glGenerateTextureMipmap(name_.get());
}

void Texture2D::setSampling(Wrap s, Wrap t, bool magLinear, bool minLinear, bool mipmaps, bool mipLinear) {
    if (!name_) return;
    auto wrap = [](Wrap w) { return w == Wrap::Repeat ? GL_REPEAT : w == Wrap::ClampToEdge ? GL_CLAMP_TO_EDGE : GL_MIRRORED_REPEAT; };
    glTextureParameteri(name_.get(), GL_TEXTURE_WRAP_S, wrap(s));
    glTextureParameteri(name_.get(), GL_TEXTURE_WRAP_T, wrap(t));
    glTextureParameteri(name_.get(), GL_TEXTURE_MAG_FILTER, magLinear ? GL_LINEAR : GL_NEAREST);
    const GLint minFilter = !mipmaps ? (minLinear ? GL_LINEAR : GL_NEAREST)
                            : minLinear ? (mipLinear ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST)
                                        : (mipLinear ? GL_NEAREST_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST);
    glTextureParameteri(name_.get(), GL_TEXTURE_MIN_FILTER, minFilter);
}

std::vector<float> Texture2D::readDepth() const {
    std::vector<float> out(std::size_t(width_) * std::size_t(height_));
    if (!name_) return out;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(name_.get(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    return out;
}

std::vector<std::uint32_t> Texture2D::readUint(int layer) const {
    std::vector<std::uint32_t> out(std::size_t(width_) * std::size_t(height_));
    if (!name_) return out;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureSubImage(name_.get(), 0, 0, 0, layers_ ? layer : 0, width_, height_, 1, GL_RED_INTEGER, GL_UNSIGNED_INT,
                         GLsizei(out.size() * sizeof(std::uint32_t)), out.data());
    return out;
}

std::vector<float> Texture2D::readRed(int layer) const {
    std::vector<float> out(std::size_t(width_) * std::size_t(height_));
    if (!name_) return out;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureSubImage(name_.get(), 0, 0, 0, layers_ ? layer : 0, width_, height_, 1, GL_RED, GL_FLOAT,
                         GLsizei(out.size() * sizeof(float)), out.data());
    return out;
}

void Texture2D::generateMipmaps() {
    if (name_) glGenerateTextureMipmap(name_.get());
}

// ------------------------------------------------------------------------------------------------- Framebuffer

core::Expected<Framebuffer> Framebuffer::create(std::span<const Texture2D* const> colors, const Texture2D* depth) {
    Framebuffer fb;
    GLuint name = 0;
    glCreateFramebuffers(1, &name);
    fb.name_ = GlName<detail::deleteFramebuffer>(name);
    std::vector<GLenum> drawBuffers;
    for (std::size_t i = 0; i < colors.size(); ++i) {
        glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT0 + GLenum(i), colors[i]->name(), 0);
        drawBuffers.push_back(GL_COLOR_ATTACHMENT0 + GLenum(i));
    }
    glNamedFramebufferDrawBuffers(name, GLsizei(drawBuffers.size()), drawBuffers.data());
    if (depth) {
        const GLenum attachment =
            depth->format() == Format::Depth32FStencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
        glNamedFramebufferTexture(name, attachment, depth->name(), 0);
    }
    const GLenum status = glCheckNamedFramebufferStatus(name, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return core::fail("", "framebuffer", "incomplete framebuffer (status 0x" + [&] {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%x", status);
            return std::string(buf);
        }() + ")");
    return fb;
}

core::Expected<Framebuffer> Framebuffer::createLayer(const Texture2D& colorArray, int layer, const Texture2D* depth) {
    Framebuffer fb;
    GLuint name = 0;
    glCreateFramebuffers(1, &name);
    fb.name_ = GlName<detail::deleteFramebuffer>(name);
    glNamedFramebufferTextureLayer(name, GL_COLOR_ATTACHMENT0, colorArray.name(), 0, layer);
    glNamedFramebufferDrawBuffer(name, GL_COLOR_ATTACHMENT0);
    if (depth)
        glNamedFramebufferTexture(name, depth->format() == Format::Depth32FStencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                  depth->name(), 0);
    const GLenum status = glCheckNamedFramebufferStatus(name, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return core::fail("", "framebuffer", "incomplete layered framebuffer (status " + std::to_string(status) + ")");
    return fb;
}

void Framebuffer::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, name_.get()); }

void Framebuffer::readRgba8(int index, int width, int height, std::uint8_t* out) const {
    glNamedFramebufferReadBuffer(name_.get(), GL_COLOR_ATTACHMENT0 + GLenum(index));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, name_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

void Framebuffer::readRgbaF(int index, int width, int height, float* out) const {
    glNamedFramebufferReadBuffer(name_.get(), GL_COLOR_ATTACHMENT0 + GLenum(index));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, name_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, out);
}

// ------------------------------------------------------------------------------------------------- VertexArray

VertexArray VertexArray::create(const Buffer& vertices, std::uint32_t stride, std::span<const VertexAttribute> attributes,
                                const Buffer* indices) {
    VertexArray va;
    GLuint name = 0;
    glCreateVertexArrays(1, &name);
    va.name_ = GlName<detail::deleteVertexArray>(name);
    glVertexArrayVertexBuffer(name, 0, vertices.name(), 0, GLsizei(stride));
    for (const VertexAttribute& a : attributes) {
        glEnableVertexArrayAttrib(name, a.location);
        glVertexArrayAttribFormat(name, a.location, a.components, GL_FLOAT, GL_FALSE, a.offset);
        glVertexArrayAttribBinding(name, a.location, 0);
    }
    if (indices) glVertexArrayElementBuffer(name, indices->name());
    return va;
}

VertexArray VertexArray::createEmpty() {
    VertexArray va;
    GLuint name = 0;
    glCreateVertexArrays(1, &name);
    va.name_ = GlName<detail::deleteVertexArray>(name);
    return va;
}

void VertexArray::bind() const { glBindVertexArray(name_.get()); }

// ------------------------------------------------------------------------------------------------- Program

namespace {
GLenum stageEnum(ShaderStage s) {
    switch (s) {
        case ShaderStage::Vertex: return GL_VERTEX_SHADER;
        case ShaderStage::Fragment: return GL_FRAGMENT_SHADER;
        case ShaderStage::Compute: return GL_COMPUTE_SHADER;
    }
    return GL_VERTEX_SHADER;
}
}  // namespace

core::Expected<Program> Program::create(std::span<const ShaderSource> sources) {
    std::vector<GLuint> shaders;
    auto cleanup = [&] {
        for (GLuint s : shaders) glDeleteShader(s);
    };
    for (const ShaderSource& src : sources) {
        const GLuint s = glCreateShader(stageEnum(src.stage));
        shaders.push_back(s);
        const char* text = src.text.c_str();
        glShaderSource(s, 1, &text, nullptr);
        glCompileShader(s);
        GLint ok = 0;
        glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            GLint len = 0;
            glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
            std::string log(std::size_t(std::max(len, 1)), '\0');
            glGetShaderInfoLog(s, len, nullptr, log.data());
            cleanup();
            return core::fail(src.name, "", "shader compilation failed:\n" + log);
        }
    }
    Program p;
    const GLuint program = glCreateProgram();
    p.name_ = GlName<detail::deleteProgram>(program);
    for (GLuint s : shaders) glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : shaders) glDetachShader(program, s);
    cleanup();
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
        std::string log(std::size_t(std::max(len, 1)), '\0');
        glGetProgramInfoLog(program, len, nullptr, log.data());
        std::string names;
        for (const auto& s : sources) names += (names.empty() ? "" : "+") + s.name;
        return core::fail(names, "", "program link failed:\n" + log);
    }
    return p;
}

void Program::use() const { glUseProgram(name_.get()); }
int Program::uniformLocation(std::string_view name) const {
    return glGetUniformLocation(name_.get(), std::string(name).c_str());
}
void Program::set(int l, float v) const { glProgramUniform1f(name_.get(), l, v); }
void Program::set(int l, int v) const { glProgramUniform1i(name_.get(), l, v); }
void Program::set(int l, std::uint32_t v) const { glProgramUniform1ui(name_.get(), l, v); }
void Program::set(int l, const vec2& v) const { glProgramUniform2fv(name_.get(), l, 1, glm::value_ptr(v)); }
void Program::set(int l, const vec3& v) const { glProgramUniform3fv(name_.get(), l, 1, glm::value_ptr(v)); }
void Program::set(int l, const vec4& v) const { glProgramUniform4fv(name_.get(), l, 1, glm::value_ptr(v)); }
void Program::set(int l, std::span<const vec4> v) const {
    glProgramUniform4fv(name_.get(), l, GLsizei(v.size()), glm::value_ptr(v[0]));
}
void Program::set(int l, const mat3& v) const { glProgramUniformMatrix3fv(name_.get(), l, 1, GL_FALSE, glm::value_ptr(v)); }
void Program::set(int l, const mat4& v) const { glProgramUniformMatrix4fv(name_.get(), l, 1, GL_FALSE, glm::value_ptr(v)); }

// ------------------------------------------------------------------------------------------------- Queries

namespace {
GLuint createQuery(GLenum target) {
    GLuint name = 0;
    glCreateQueries(target, 1, &name);
    return name;
}
}  // namespace

SampleQuery SampleQuery::create() {
    SampleQuery q;
    q.name_ = GlName<detail::deleteQuery>(createQuery(GL_SAMPLES_PASSED));
    return q;
}
void SampleQuery::begin() { glBeginQuery(GL_SAMPLES_PASSED, name_.get()); }
void SampleQuery::end() { glEndQuery(GL_SAMPLES_PASSED); }
std::uint64_t SampleQuery::samples() const {
    GLuint64 v = 0;
    glGetQueryObjectui64v(name_.get(), GL_QUERY_RESULT, &v);
    return v;
}

TimerQuery TimerQuery::create() {
    TimerQuery q;
    q.name_ = GlName<detail::deleteQuery>(createQuery(GL_TIME_ELAPSED));
    return q;
}
void TimerQuery::begin() { glBeginQuery(GL_TIME_ELAPSED, name_.get()); }
void TimerQuery::end() {
    glEndQuery(GL_TIME_ELAPSED);
    used_ = true;
}
bool TimerQuery::resultAvailable() const {
    if (!used_) return false;
    GLuint available = 0;
    glGetQueryObjectuiv(name_.get(), GL_QUERY_RESULT_AVAILABLE, &available);
    return available != 0;
}
double TimerQuery::milliseconds() const {
    if (!used_) return 0.0;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(name_.get(), GL_QUERY_RESULT, &ns);
    return double(ns) * 1e-6;
}

// ------------------------------------------------------------------------------------------------- state + commands

namespace {
PipelineState gState;
bool gStateValid = false;
}  // namespace

void invalidateStateCache() { gStateValid = false; }

void applyState(const PipelineState& s) {
    if (!gStateValid || s.depthTest != gState.depthTest) {
        if (s.depthTest == DepthTest::Off) {
            glDisable(GL_DEPTH_TEST);
        } else {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(s.depthTest == DepthTest::Greater ? GL_GREATER
                        : s.depthTest == DepthTest::GreaterEqual ? GL_GEQUAL : GL_EQUAL);
        }
    }
    if (!gStateValid || s.depthWrite != gState.depthWrite) glDepthMask(s.depthWrite ? GL_TRUE : GL_FALSE);
    if (!gStateValid || s.cull != gState.cull) {
        if (s.cull == Cull::None) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
    }
    if (!gStateValid || s.blend != gState.blend) {
        if (s.blend == Blend::Off) {
            glDisable(GL_BLEND);
        } else {
            glEnable(GL_BLEND);
            if (s.blend == Blend::Alpha)
                glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            else
                glBlendFunc(GL_ONE, GL_ONE);
        }
    }
    if (!gStateValid || s.frontFaceClockwise != gState.frontFaceClockwise) glFrontFace(s.frontFaceClockwise ? GL_CW : GL_CCW);
    gState = s;
    gStateValid = true;
}

void setViewport(int x, int y, int width, int height) { glViewport(x, y, width, height); }
void bindDefaultFramebuffer() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }
void clearColor(const Framebuffer& fb, int attachment, const vec4& color) {
    glClearNamedFramebufferfv(fb.name(), GL_COLOR, attachment, glm::value_ptr(color));
}
void clearDepth(const Framebuffer& fb, float depth) {
    // glClear honours the depth mask; make sure writes are on for the clear.
    PipelineState s = gState;
    s.depthWrite = true;
    applyState(s);
    glClearNamedFramebufferfv(fb.name(), GL_DEPTH, 0, &depth);
}
void bindTexture(std::uint32_t unit, const Texture2D& texture) { glBindTextureUnit(unit, texture.name()); }
void clearColorUint(const Framebuffer& fb, int attachment, std::uint32_t value) {
    const GLuint v[4] = {value, 0, 0, 0};
    glClearNamedFramebufferuiv(fb.name(), GL_COLOR, attachment, v);
}
void clearStencil(const Framebuffer& fb, int value) {
    glStencilMask(0xff);
    glClearNamedFramebufferiv(fb.name(), GL_STENCIL, 0, &value);
}
void drawTriangles(std::uint32_t firstVertex, std::uint32_t vertexCount) {
    glDrawArrays(GL_TRIANGLES, GLint(firstVertex), GLsizei(vertexCount));
}
void setScissor(const ScissorRect* r) {
    if (!r) {
        glDisable(GL_SCISSOR_TEST);
        return;
    }
    glEnable(GL_SCISSOR_TEST);
    glScissor(r->x, r->y, r->width, r->height);
}
void setColorWrites(bool enabled) {
    const GLboolean e = enabled ? GL_TRUE : GL_FALSE;
    glColorMask(e, e, e, e);
}
void setStencilVolumeCounting(bool zFail) {
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xff);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    if (zFail) {
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
    } else {
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    }
}
void setStencilTestNotZero() {
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0x00);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}
void disableStencil() {
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xff);
}
void setPolygonOffset(float factor, float units) {
    if (factor == 0.0f && units == 0.0f) {
        glDisable(GL_POLYGON_OFFSET_FILL);
        return;
    }
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(factor, units);
}
void setLogicOpOr(bool enabled) {
    if (!enabled) {
        glDisable(GL_COLOR_LOGIC_OP);
        return;
    }
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_OR);
}
void bindTexture(std::uint32_t unit, const TextureCube& texture) { glBindTextureUnit(unit, texture.name()); }

namespace {
GLenum accessOf(ImageAccess a) {
    return a == ImageAccess::Read ? GL_READ_ONLY : a == ImageAccess::Write ? GL_WRITE_ONLY : GL_READ_WRITE;
}
}  // namespace

void bindImage(std::uint32_t unit, const Texture2D& texture, int level, ImageAccess access) {
    glBindImageTexture(unit, texture.name(), level, GL_FALSE, 0, accessOf(access), internalFormat(texture.format()));
}
void bindImage(std::uint32_t unit, const TextureCube& texture, int level, ImageAccess access) {
    glBindImageTexture(unit, texture.name(), level, GL_TRUE, 0, accessOf(access), internalFormat(texture.format()));
}
void setFramebufferSrgb(bool enabled) { enabled ? glEnable(GL_FRAMEBUFFER_SRGB) : glDisable(GL_FRAMEBUFFER_SRGB); }
void imageBarrier() {
    // TEXTURE_UPDATE: later glGetTextureImage (cache, tests) and glGenerateTextureMipmap read what the stores wrote.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}
void bindUniformBuffer(std::uint32_t binding, const Buffer& b) { glBindBufferBase(GL_UNIFORM_BUFFER, binding, b.name()); }
void bindStorageBuffer(std::uint32_t binding, const Buffer& b) { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, b.name()); }
void drawIndexed(std::uint32_t indexCount) { glDrawElements(GL_TRIANGLES, GLsizei(indexCount), GL_UNSIGNED_INT, nullptr); }
void drawIndexedInstanced(std::uint32_t indexCount, std::uint32_t instances) {
    glDrawElementsInstanced(GL_TRIANGLES, GLsizei(indexCount), GL_UNSIGNED_INT, nullptr, GLsizei(instances));
}
void drawFullscreenTriangle() { glDrawArrays(GL_TRIANGLES, 0, 3); }
void dispatchCompute(std::uint32_t x, std::uint32_t y, std::uint32_t z) { glDispatchCompute(x, y, z); }
void storageBarrier() { glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT); }
void finish() { glFinish(); }
void blitToDefault(const Framebuffer& source, int width, int height) {
    glBlitNamedFramebuffer(source.name(), 0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void copyTexture(const Texture2D& source, const Texture2D& destination) {
    glCopyImageSubData(source.name(), GL_TEXTURE_2D, 0, 0, 0, 0, destination.name(), GL_TEXTURE_2D, 0, 0, 0, 0, source.width(), source.height(), 1);
}

void readDefaultFramebufferRgba8(int width, int height, std::uint8_t* out) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

ContextInfo queryContextInfo() {
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "?");
    };
    ContextInfo info{str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION), str(GL_SHADING_LANGUAGE_VERSION)};
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &info.maxUniformBlockSize);
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &info.maxSsboBindings);
    glGetIntegerv(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, &info.maxComputeInvocations);
    glGetIntegerv(GL_MAX_SAMPLES, &info.maxSamples);
    return info;
}

}  // namespace facet::render::gl
