#pragma once
// Renderer: turns a RenderWorld into an image in the context that is current when it is created (render never
// creates a context or a window). Frame: forward pass into an RGBA16F HDR target with a 32-bit float reversed-Z
// depth buffer, then tonemapping into an RGBA8 target holding sRGB-encoded display values.
#include <memory>
#include <string>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/IblSettings.hpp>
#include <facet/render/RenderWorld.hpp>
#include <facet/render/ShaderLibrary.hpp>

namespace facet::render {

enum class DebugView {
    None,
    Lambert,  // only E * albedo / pi per light: no Fresnel, no specular, no emission (falloff tests)
};

// Display transform of the HDR image (render/shaders/include/tonemap.glsl).
enum class Tonemapper {
    AcesFitted,  // Hill's ACES RRT+ODT fit: filmic contrast, hue shifts in saturated highlights
    PbrNeutral,  // Khronos PBR Neutral: base colours reproduce under unit light; for product/material views
    AgX,         // Sobotka's AgX: 16.5 stops log-encoded, soft highlight roll-off
};

struct RendererSettings {
    int width = 1280;
    int height = 720;
    DebugView debugView = DebugView::None;
    Tonemapper tonemapper = Tonemapper::AcesFitted;
    bool gpuTimings = true;  // GL timer queries per pass (read back at the end of the frame)
    IblSettings ibl;             // image-based lighting bake quality (scenes with an Environment)
};

struct PassTiming {
    std::string name;
    double gpuMs = 0.0;
};

struct FrameStats {
    double cpuMs = 0.0;  // CPU time spent in Renderer::render (submission)
    std::vector<PassTiming> passes;
    std::size_t drawCount = 0;
    std::size_t lightCount = 0;
    std::size_t shaderVariants = 0;  // compiled so far
    double environmentBakeMs = 0.0;  // > 0 on frames that (re)baked image-based lighting
};

class Renderer {
public:
    // Requires a current OpenGL 4.5 core context. Fails (with the reason) when the targets cannot be created.
    static core::Expected<std::unique_ptr<Renderer>> create(const RendererSettings& settings);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders one frame. Meshes and textures are uploaded on first use from `assets`; a draw whose mesh or
    // shader is unavailable is skipped (and reported once), never a crash.
    core::Expected<FrameStats> render(const RenderWorld& world, const content::AssetCache& assets);

    // Resizes the targets (width/height clamped to [1, 16384]).
    core::Expected<void> resize(int width, int height);
    int width() const;
    int height() const;

    // The last frame, top row first. Colour: sRGB-encoded 8-bit. HDR: linear scene radiance in nits
    // (the pre-exposure undone), as float.
    content::ImageRgba8 readColor() const;
    content::ImageRgbaF readHdr() const;

    // Copies the last frame's display image to the default framebuffer (window presentation).
    void presentToDefaultFramebuffer() const;

    ShaderLibrary& shaders();

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace facet::render
