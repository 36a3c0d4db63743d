#pragma once
// The render and info commands' options, validated before any file is read or any context is created (through
// OptionTable: errors name the option).
#include <optional>
#include <string>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/runtime/GlContext.hpp>

namespace facet::cli {

struct RenderOptions {
    std::string scene = "showcase";
    std::string output;
    int width = 1280;
    int height = 720;
    int frames = 1;
    std::optional<float> ev100;
    int hdrBits = 16;
    bool hdrOutput = false;  // the output's extension (any case) is .exr or .hdr: the HDR buffer is written
    bool stats = false;
    bool cache = true;  // IBL bake cache (--no-cache)
    bool allowOutsideContentRoot = false;  // --allow-outside-content-root
    bool depthPrepass = false;
    bool specularAntiAliasing = false;
    bool depthOfField = true;  // --dof on|off|fast: on, the camera's depthOfField decides; off, a pinhole
    bool fastDepthOfField = false;  // --dof fast: as on, with the blur pyramid (RendererSettings::dofMode)
    bool halfDepthOfField = false;  // --dof half: as on, gathered at half resolution (RendererSettings::dofHalfResolution)
    // --dof accumulate: the mean of lens-grid^2 pinhole frames over the aperture (render/LensAccumulation.hpp)
    bool accumulateDepthOfField = false;
    int lensGrid = 8;  // --lens-grid
    bool reflections = true;   // --ssr on|off: on, the camera's screenSpaceReflections decides; off, none
    bool autoExposure = true;  // --auto-exposure on|off: on, the camera's autoExposure decides; off, physical exposure
    bool reflectionsThisFrame = false;  // --ssr this-frame: as on, from this frame's lit colour (ReflectionSettings::source)
    bool bloom = true;         // --bloom on|off: on, the camera's bloom decides; off, none
    bool flatBloom = false;    // --bloom flat: every chain level weighted the same (BloomSpread::Flat)
    // --bloom reference: the bloom-less frame convolved on the CPU with the eye's glare spread (glareReference)
    bool referenceBloom = false;
    render::RendererSettings::AntiAliasing antiAliasing = render::RendererSettings::AntiAliasing::Camera;  // --aa none|fxaa
    render::RenderPath path = render::RenderPath::Forward;  // --stats: per-pass GPU/CPU times, culled passes, CPU stages, GPU memory
    render::DebugView debugView = render::DebugView::None;
    render::Tonemapper tonemapper = render::Tonemapper::AcesFitted;
    runtime::ContextKind context = runtime::ContextKind::Auto;
    // --reference: the reference path tracer (render/reference/) instead of the GL renderer.
    bool reference = false;
    int samplesPerPixel = 64;  // --spp
    int bounces = 1;           // --bounces
    int seed = 1;              // --seed
    float timeLimit = 0.0f;    // --time-limit seconds, 0: none
    bool preview = false;      // --preview: rewrite the output after every pass of samples
    int tileIndex = 0, tileCount = 1;  // --tile I/N
    int firstSample = 0;               // --samples-from K
    bool blackmanHarris = false;       // --filter blackman-harris (else box)
    bool help = false;
};

struct InfoOptions {
    runtime::ContextKind context = runtime::ContextKind::Auto;
    bool help = false;
};

core::Expected<RenderOptions> parseRenderOptions(const std::vector<std::string>& args);
core::Expected<InfoOptions> parseInfoOptions(const std::vector<std::string>& args);

}  // namespace facet::cli
