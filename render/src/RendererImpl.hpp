#pragma once
// The Renderer's state, shared by Renderer.cpp (the frame) and RendererDiagnostics.cpp (read-backs for tests and
// benchmarks).
#include <algorithm>
#include <optional>
#include <vector>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/internal/GpuAssets.hpp>
#include <facet/render/internal/clusters/ClusterCulling.hpp>
#include <facet/render/internal/graph/FrameGraph.hpp>
#include <facet/render/internal/ibl/EnvironmentLighting.hpp>

#include "RenderTargets.hpp"
#include "passes/AutoExposurePass.hpp"
#include "passes/BloomPass.hpp"
#include "passes/DeferredLightingPass.hpp"
#include "passes/DepthOfFieldPass.hpp"
#include "passes/ForwardPass.hpp"
#include "passes/ReflectionPass.hpp"
#include "passes/SdfPass.hpp"
#include "passes/ShadowPass.hpp"
#include "passes/SkyPass.hpp"
#include "passes/TemporalPass.hpp"
#include "passes/TonemapPass.hpp"

namespace facet::render {

struct Renderer::Impl {
    RendererSettings settings;
    ShaderLibrary shaders;
    GpuAssets gpu;
    RenderTargets targets;
    gl::Buffer frameUniforms;
    gl::Buffer lights;
    gl::Buffer environmentUniforms;
    gl::Texture2D dfg;
    std::optional<ibl::BakedEnvironment> environment;
    std::optional<RenderEnvironment> bakedFrom;
    ForwardPass forward;
    DeferredLightingPass deferredLighting;
    SkyPass sky;
    DepthOfFieldPass depthOfField;
    ReflectionPass reflections;
    BloomPass bloom;
    AutoExposurePass autoExposure;
    TemporalPass taa;
    mat4 frameProjection{1.0f};       // this frame's projection (jittered with TAA)
    bool cutPending = false;          // the world's cameraCut, for the first frame render() renders
    float frameExposure = 1.0f;       // this frame's pre-exposure (AutoExposurePass::frameExposure)
    bool primingExposure = false;     // render()'s metering frames: set the exposure rather than adapt it
    float exposureChange = 0.0f;      // EV100 change of the last metering
    TonemapPass tonemap;
    graph::TexturePool pool;
    graph::PassTimers timers;
    std::uint64_t frameIndex = 0;
    bool reportedSkips = false;
    bool reportedOverflow = false;
    clusters::ClusterCulling clusters;
    ShadowPass shadows;
    SdfPass sdf;
    std::vector<std::uint32_t> shadowSlots;  // per light of the last frame: 1 + mask slot, 0 unshadowed
    std::vector<GpuLight> gpuLights;         // the frame's lights as uploaded, with their shadow slots

    // The steps of Renderer::render: one frame (render() may run two: a priming frame for reflections).
    core::Expected<FrameStats> renderFrame(const RenderWorld& world, const content::AssetCache& assets);
    core::Expected<void> prepareEnvironment(const RenderWorld& world, const content::AssetCache& assets, FrameStats& stats);
    core::Expected<FrameSetup> prepareFrame(const RenderWorld& world, const content::AssetCache& assets);
    void uploadFrameData(const RenderWorld& world, bool shadowed, float exposure, const mat4& projection);
    PassContext passContext(const RenderWorld& world, const content::AssetCache& assets, const FrameSetup& need);
    void composeFrame(graph::FrameGraph& graph, Frame& frame);
    void recordPasses(const std::vector<graph::PassRecord>& records, bool timed, FrameStats& stats);
    void recordClusters(FrameStats& stats);
    void recordMemory(bool clustered, FrameStats& stats) const;
};

// GL reads images bottom row first; Facet's read-backs give the top row first.
template <class T>
std::vector<T> topRowFirst(const std::vector<T>& bottomUp, int height) {
    std::vector<T> out(bottomUp.size());
    const std::size_t row = bottomUp.size() / std::size_t(std::max(height, 1));
    for (int y = 0; y < height; ++y) std::copy_n(&bottomUp[std::size_t(height - 1 - y) * row], row, &out[std::size_t(y) * row]);
    return out;
}

// What RendererDiagnostics.cpp reaches through (Renderer befriends it).
struct RendererDiagnosticsAccess {
    static const Renderer::Impl& impl(const Renderer& r) { return *r.impl_; }
    static Renderer::Impl& impl(Renderer& r) { return *r.impl_; }
};

}  // namespace facet::render
