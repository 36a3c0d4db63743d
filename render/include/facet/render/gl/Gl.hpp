#pragma once
// The GL 4.5 layer: RAII objects created with direct state access, and the few commands passes issue.
// This header (and render/src/gl/) is the only place Facet talks to OpenGL; it does not include GL headers,
// so enums cross it as the small Facet enums below.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/core/Math.hpp>
#include <facet/render/gl/Handle.hpp>

namespace facet::render::gl {

namespace detail {
void deleteBuffer(std::uint32_t);
void deleteTexture(std::uint32_t);
void deleteFramebuffer(std::uint32_t);
void deleteVertexArray(std::uint32_t);
void deleteProgram(std::uint32_t);
void deleteQuery(std::uint32_t);
}  // namespace detail

enum class Format { Rgba8, Srgb8Alpha8, Rg16, Rgba16, Rgba16F, Rgba32F, Depth32F, Depth32FStencil8, R32UI, R8, R32F };

class Buffer {
public:
    Buffer() = default;
    // Immutable-size storage; `dynamic` allows update().
    static Buffer create(std::size_t bytes, const void* data, bool dynamic);
    void update(std::size_t offset, std::size_t bytes, const void* data);
    void read(std::size_t offset, std::size_t bytes, void* out) const;
    std::size_t size() const { return size_; }
    std::uint32_t name() const { return name_.get(); }

private:
    GlName<detail::deleteBuffer> name_;
    std::size_t size_ = 0;
};

struct SamplerDesc {
    bool linear = true;
    bool mipmapped = false;
    bool repeat = false;
    float anisotropy = 1.0f;
    bool clampVertical = false;  // with `repeat`: repeat along S only (equirectangular maps wrap in longitude only)
};

class Texture2D {
public:
    Texture2D() = default;
    static Texture2D create(int width, int height, Format format, int levels = 1, SamplerDesc sampler = {});
    // A 2D array texture of `layers` layers, one level, point sampled (per-pixel data such as the shadow mask).
    static Texture2D createArray(int width, int height, int layers, Format format);
    // Uploads RGBA8 pixels, top row first, to level 0. GL puts the first uploaded row at v = 0, which is exactly
    // glTF's top-left UV origin, so images are uploaded unflipped.
    void uploadRgba8(const std::uint8_t* pixels);
    void uploadRgba16(const std::uint16_t* pixels);  // unsigned normalised 16-bit
    void uploadRgbaF(const float* pixels);           // converted to the texture's format by GL
    // Reads one mip level back as float RGBA (tests, offline bakes).
    std::vector<float> readRgbaF(int level = 0) const;
    std::vector<float> readDepth() const;  // depth textures: level 0, bottom row first
    std::vector<std::uint32_t> readUint(int layer = 0) const;  // R32UI textures: one layer, bottom row first
    std::vector<float> readRed(int layer = 0) const;           // the red channel of one layer as float, bottom row first
    void generateMipmaps();
    // Sampling state (glTF samplers): wrap per axis and the filters, replacing what create() set.
    enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
    void setSampling(Wrap s, Wrap t, bool magLinear, bool minLinear, bool mipmaps, bool mipLinear);
    int width() const { return width_; }
    int height() const { return height_; }
    int layers() const { return layers_; }  // 0: not an array texture
    int levels() const { return levels_; }
    Format format() const { return format_; }
    std::uint32_t name() const { return name_.get(); }
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::deleteTexture> name_;
    int width_ = 0, height_ = 0, layers_ = 0, levels_ = 1;
    Format format_ = Format::Rgba8;
};

// A cube map with a full or partial mip chain. Faces are in GL order (+X, -X, +Y, -Y, +Z, -Z); compute shaders
// write them as a layered image (imageCube).
class TextureCube {
public:
    TextureCube() = default;
    static TextureCube create(int size, Format format, int levels, SamplerDesc sampler = {});
    // One mip level, all six faces in GL order, as float RGBA (tests, disk cache).
    std::vector<float> readRgbaF(int level) const;
    void uploadRgbaF(int level, const float* sixFaces);
    void generateMipmaps();
    int size() const { return size_; }
    int levels() const { return levels_; }
    Format format() const { return format_; }
    std::uint32_t name() const { return name_.get(); }
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::deleteTexture> name_;
    int size_ = 0, levels_ = 0;
    Format format_ = Format::Rgba16F;
};

class Framebuffer {
public:
    Framebuffer() = default;
    // Colour attachments in order; depth (may be null). Fails with the GL completeness status.
    static core::Expected<Framebuffer> create(std::span<const Texture2D* const> colors, const Texture2D* depth);
    // One layer of an array texture as the only colour attachment, with `depth` (may be null).
    static core::Expected<Framebuffer> createLayer(const Texture2D& colorArray, int layer, const Texture2D* depth);
    void bind() const;
    std::uint32_t name() const { return name_.get(); }
    // Reads attachment `index` as RGBA (bottom row first, as GL stores it).
    void readRgba8(int index, int width, int height, std::uint8_t* out) const;
    void readRgbaF(int index, int width, int height, float* out) const;

private:
    GlName<detail::deleteFramebuffer> name_;
};

struct VertexAttribute {
    std::uint32_t location;
    int components;               // float components
    std::uint32_t offset;         // bytes into the vertex
};

class VertexArray {
public:
    VertexArray() = default;
    // Interleaved float vertex buffer + 32-bit index buffer.
    static VertexArray create(const Buffer& vertices, std::uint32_t stride, std::span<const VertexAttribute> attributes,
                              const Buffer* indices);
    // An empty VAO for attribute-less draws (full-screen triangle).
    static VertexArray createEmpty();
    void bind() const;
    std::uint32_t name() const { return name_.get(); }

private:
    GlName<detail::deleteVertexArray> name_;
};

enum class ShaderStage { Vertex, Fragment, Compute };

struct ShaderSource {
    ShaderStage stage;
    std::string name;  // for error messages
    std::string text;
};

class Program {
public:
    Program() = default;
    // Compiles and links; the error carries the shader name and the driver's log.
    static core::Expected<Program> create(std::span<const ShaderSource> sources);
    void use() const;
    int uniformLocation(std::string_view name) const;
    void set(int location, float v) const;
    void set(int location, int v) const;
    void set(int location, std::uint32_t v) const;
    void set(int location, const vec2& v) const;
    void set(int location, const vec3& v) const;
    void set(int location, const vec4& v) const;
    void set(int location, std::span<const vec4> v) const;  // a vec4 array starting at `location`
    void set(int location, const mat3& v) const;
    void set(int location, const mat4& v) const;
    std::uint32_t name() const { return name_.get(); }
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::deleteProgram> name_;
};

// GL_SAMPLES_PASSED query (fragments that pass every test); samples() waits for the GPU.
class SampleQuery {
public:
    static SampleQuery create();
    void begin();
    void end();
    std::uint64_t samples() const;
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::deleteQuery> name_;
};

// GL_TIME_ELAPSED query; result() waits for the GPU.
class TimerQuery {
public:
    static TimerQuery create();
    void begin();
    void end();
    double milliseconds() const;
    bool resultAvailable() const;  // without waiting
    explicit operator bool() const { return bool(name_); }
    bool used() const { return used_; }

private:
    GlName<detail::deleteQuery> name_;
    bool used_ = false;
};

// Fixed-function state a pass asks for; applyState() changes only what differs from the last applied state.
enum class DepthTest { Off, Greater, GreaterEqual, Equal };
enum class Cull { None, Back };
enum class Blend { Off, Alpha, Additive };
struct PipelineState {
    DepthTest depthTest = DepthTest::Off;
    bool depthWrite = false;
    Cull cull = Cull::None;
    Blend blend = Blend::Off;
    bool frontFaceClockwise = false;  // for mirrored (negative determinant) transforms
    bool operator==(const PipelineState&) const = default;
};

// Commands.
void applyState(const PipelineState& state);
void invalidateStateCache();
void setViewport(int x, int y, int width, int height);
void bindDefaultFramebuffer();
void clearColor(const Framebuffer& fb, int attachment, const vec4& color);
void clearDepth(const Framebuffer& fb, float depth);
void bindTexture(std::uint32_t unit, const Texture2D& texture);
// Unsigned-integer colour clear (R32UI attachments).
void clearColorUint(const Framebuffer& fb, int attachment, std::uint32_t value);
void clearStencil(const Framebuffer& fb, int value);
void bindTexture(std::uint32_t unit, const TextureCube& texture);
// Binds one mip level for image load/store from compute shaders (cube maps layered, as imageCube).
enum class ImageAccess { Read, Write, ReadWrite };
void bindImage(std::uint32_t unit, const Texture2D& texture, int level, ImageAccess access);
void bindImage(std::uint32_t unit, const TextureCube& texture, int level, ImageAccess access);
// Linear -> sRGB encoding on writes to sRGB-format attachments (the G-buffer's base colour); off by default so
// that the display target, which the tonemap pass encodes itself, is never encoded twice.
void setFramebufferSrgb(bool enabled);
// Makes image stores visible to later texture fetches and image loads.
void imageBarrier();
void bindUniformBuffer(std::uint32_t binding, const Buffer& buffer);
void bindStorageBuffer(std::uint32_t binding, const Buffer& buffer);
void drawIndexed(std::uint32_t indexCount);
// `instances` instances of the bound indexed triangle list (gl_InstanceID 0..instances-1).
void drawIndexedInstanced(std::uint32_t indexCount, std::uint32_t instances);
void drawTriangles(std::uint32_t firstVertex, std::uint32_t vertexCount);  // non-indexed triangle list

// State the stencil shadow passes use on top of PipelineState; each setter has an "off" that restores the
// default every other pass assumes (no scissor, colour writes on, no stencil, no offset, no logic op).
struct ScissorRect {
    int x = 0, y = 0, width = 0, height = 0;
};
void setScissor(const ScissorRect* rect);  // null: scissor test off
void setColorWrites(bool enabled);
// Shadow volume counting with two-sided stencil (increment/decrement wrap in one draw). zFail (Carmack's
// reverse): back faces increment and front faces decrement where the depth test fails; otherwise (z-pass)
// front faces increment and back faces decrement where it passes.
void setStencilVolumeCounting(bool zFail);
// Passes only where the stencil value is not 0 (inside at least one volume); writes nothing to stencil.
void setStencilTestNotZero();
void disableStencil();
// glPolygonOffset; (0, 0) turns it off.
void setPolygonOffset(float factor, float units);
// Bitwise OR of the fragment's colour into integer attachments (GL_COLOR_LOGIC_OP).
void setLogicOpOr(bool enabled);
void drawFullscreenTriangle();
void dispatchCompute(std::uint32_t x, std::uint32_t y, std::uint32_t z);
void storageBarrier();
void finish();
void blitToDefault(const Framebuffer& source, int width, int height);
// Copies level 0 of `source` into `destination` (same size and format class).
void copyTexture(const Texture2D& source, const Texture2D& destination);
// Reads the default framebuffer's back buffer as RGBA8, bottom row first (window screenshots).
void readDefaultFramebufferRgba8(int width, int height, std::uint8_t* out);

// Once per context: reversed-Z clip control, seamless cubemaps, and (when `debugOutput`) KHR_debug routed to the log.
void initializeContext(bool debugOutput);

struct ContextInfo {
    std::string vendor, renderer, version, glsl;
    int maxTextureSize = 0, maxUniformBlockSize = 0, maxSsboBindings = 0, maxComputeInvocations = 0;
    int maxSamples = 0;
};
ContextInfo queryContextInfo();

// Count of GL errors reported through KHR_debug (and glGetError) since the last call; resets the count.
int takeErrorCount();
// Count of KHR_debug messages of high or medium severity that are not errors (performance, deprecated or
// undefined behaviour), since the last call; resets the count.
int takeDebugWarningCount();
// GL objects (buffers, textures, framebuffers, vertex arrays, programs, queries) alive in Facet's wrappers.
std::int64_t liveObjectCount();

}  // namespace facet::render::gl
