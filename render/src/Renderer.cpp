// Renderer: owns GPU state for a context. Each frame it prepares what the RenderWorld needs (the environment
// bake, shadowed lights, the light and frame buffers), decides which features the frame needs (FrameSetup), and
// has them declare their passes on a frame graph in the order composeFrame() gives, which culls, allocates,
// runs and times them. Image-based lighting is baked when a scene's environment first appears or changes, and
// not at all for scenes without one.
#include <algorithm>
#include <chrono>
#include <optional>

#include <facet/core/Log.hpp>
#include <facet/render/GpuLayouts.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/internal/GpuAssets.hpp>
#include <facet/render/internal/clusters/ClusterCulling.hpp>
#include <facet/render/internal/graph/FrameGraph.hpp>
#include <facet/render/internal/ibl/BakeCache.hpp>
#include <facet/render/internal/ibl/EnvironmentLighting.hpp>

#include "RendererImpl.hpp"
#include "RenderTargets.hpp"
#include "passes/DeferredLightingPass.hpp"
#include "passes/ForwardPass.hpp"
#include "passes/LightCullingPasses.hpp"
#include "passes/SdfPass.hpp"
#include "passes/ShadowPass.hpp"
#include "passes/SkyPass.hpp"
#include "passes/TonemapPass.hpp"

namespace facet::render {


Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

namespace {
int clampDimension(int v) { return std::clamp(v, 1, content::kMaxImageDimension); }
}  // namespace

core::Expected<std::unique_ptr<Renderer>> Renderer::create(const RendererSettings& settings) {
    const ClusterSettings& c = settings.clusters;
    if (c.surfaceTileSize != 0 && c.surfaceTileSize != 8 && c.surfaceTileSize != 16)
        return core::fail("", "RendererSettings/clusters/surfaceTileSize", "expected 0, 8 or 16, got " + std::to_string(c.surfaceTileSize));
    auto impl = std::make_unique<Impl>();
    impl->settings = settings;
    impl->settings.width = clampDimension(settings.width);
    impl->settings.height = clampDimension(settings.height);
    auto targets = RenderTargets::create(impl->settings.width, impl->settings.height);
    if (!targets) return std::unexpected(targets.error());
    impl->targets = std::move(*targets);
    impl->frameUniforms = gl::Buffer::create(sizeof(FrameUniforms), nullptr, true);
    impl->environmentUniforms = gl::Buffer::create(sizeof(EnvironmentUniforms), nullptr, true);
    impl->shaders.setSourceDirectory(settings.shaderDirectory);
    auto dfg = ibl::bakeDfgLut(impl->shaders);
    if (!dfg) return std::unexpected(dfg.error());
    impl->dfg = std::move(*dfg);
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

core::Expected<void> Renderer::resize(int width, int height) {
    width = clampDimension(width);
    height = clampDimension(height);
    if (width == impl_->targets.width && height == impl_->targets.height) return {};
    auto targets = RenderTargets::create(width, height, impl_->targets.hasStencil());
    if (!targets) return std::unexpected(targets.error());
    impl_->targets = std::move(*targets);
    impl_->pool.invalidateFramebuffers();  // the old targets' GL names may be reused by the new ones
    impl_->shadows.invalidateFramebuffers();
    impl_->settings.width = width;
    impl_->settings.height = height;
    return {};
}

int Renderer::width() const { return impl_->targets.width; }
int Renderer::height() const { return impl_->targets.height; }

// The frame, in order. Each feature declares its passes (render/src/passes/) when the frame needs them; this
// function is where the order of the frame is decided, and the only place besides the feature that a new pass
// touches.
void Renderer::Impl::composeFrame(graph::FrameGraph& graph, Frame& frame) {
    const FrameSetup& need = frame.setup;
    if (need.clustered) declareLightCulling(graph, frame, clusters);
    if (need.deferred) {
        forward.declareGBuffer(graph, frame);
        if (need.sdf) sdf.declareMarch(graph, frame);  // into the G-buffer, before shadows so that they receive them
        if (need.reflections && !need.reflectionsThisFrame) reflections.declareTrace(graph, frame);
        if (need.surfaceLists) declareSurfaceCulling(graph, frame, clusters);  // after the SDFs: lighting shades them too
        if (need.shadowed) shadows.declare(graph, frame);
        deferredLighting.declare(graph, frame);
        if (need.reflectionsThisFrame) reflections.declareThisFrame(graph, frame);
    } else {
        if (need.prepass) forward.declareDepthPrepass(graph, frame);
        // Surface lists hold the meshes' points only (SDF shading and transparent surfaces use the froxel lists).
        if (need.surfaceLists) declareSurfaceCulling(graph, frame, clusters);
        // SDFs are traced once depth holds the meshes: after the prepass, else after the opaque pass.
        if (need.sdf && need.prepass) sdf.declareMarch(graph, frame);
        // From the prepass's (and SDFs') surfaces.
        if (need.reflections && !need.reflectionsThisFrame) reflections.declareTrace(graph, frame);
        if (need.shadowed) shadows.declare(graph, frame);
        forward.declareOpaque(graph, frame);
        if (need.sdf && !need.prepass) sdf.declareMarch(graph, frame);
        if (need.sdf) sdf.declareShading(graph, frame);
        if (need.reflectionsThisFrame) reflections.declareThisFrame(graph, frame);
    }
    if (need.sky) sky.declare(graph, frame);
    if (need.blended) forward.declareTransparent(graph, frame);
    if (need.taa) taa.declare(graph, frame);  // the complete lit frame, accumulated
    // The complete lit frame, for the next one's rays.
    if (need.reflections && !need.reflectionsThisFrame) reflections.declareHistory(graph, frame);
    if (need.depthOfField) depthOfField.declare(graph, frame);
    if (need.bloom) bloom.declare(graph, frame);  // the lens's glare, of the defocused image
    if (need.autoExposure) autoExposure.declare(graph, frame);  // metering what the viewer sees
    tonemap.declare(graph, frame);
    if (need.fxaa) tonemap.declareFxaa(graph, frame);
}

core::Expected<FrameStats> Renderer::render(const RenderWorld& world, const content::AssetCache& assets) {
    Impl& s = *impl_;
    s.cutPending = world.cameraCut;
    // Automatic exposure meters the frame it shades. Without a metering yet, priming frames set the exposure
    // until it settles (a scene 1e6x brighter than the camera expects first clips at the HDR target's ceiling,
    // one far darker underflows: each frame gets closer), at most 6.
    // What a priming frame baked is reported with the frame render() returns.
    double bakeMs = 0.0;
    bool bakeFromCache = false;
    auto prime = [&]() -> core::Expected<void> {
        auto primed = s.renderFrame(world, assets);
        if (!primed) return std::unexpected(primed.error());
        if (primed->environmentBakeMs > 0.0) {
            bakeMs = primed->environmentBakeMs;
            bakeFromCache = primed->environmentFromCache;
        }
        return {};
    };
    if (AutoExposurePass::wanted(world, s.settings) && !s.autoExposure.metered()) {
        s.primingExposure = true;
        for (int i = 0; i < 6; ++i) {
            if (auto primed = prime(); !primed) {
                s.primingExposure = false;
                return std::unexpected(primed.error());
            }
            if (i > 0 && std::abs(s.exposureChange) < 0.01f) break;
        }
        s.primingExposure = false;
    }
    // Reflections read the previous frame: without one (the first frame, a resize) a priming frame renders first,
    // so that a still image has its reflections too. Temporal anti-aliasing without a history (or after a cut)
    // accumulates TaaSettings::warmupFrames of the same world, which prime the reflections as well.
    int extra = 0;
    if (TemporalPass::wanted(world, s.settings) && s.taa.needsWarmup(world, s.targets.width, s.targets.height))
        extra = std::max(s.settings.taa.warmupFrames, 1) - 1;
    if (ReflectionPass::wanted(world, s.settings) && s.settings.reflections.source == ReflectionSettings::Source::PreviousFrame &&
        s.reflections.needsHistory(s.targets.width, s.targets.height))
        extra = std::max(extra, 1);
    for (int i = 0; i < extra; ++i)
        if (auto primed = prime(); !primed) return std::unexpected(primed.error());
    auto stats = s.renderFrame(world, assets);
    if (stats && bakeMs > 0.0) {
        stats->environmentBakeMs = bakeMs;
        stats->environmentFromCache = bakeFromCache;
    }
    return stats;
}

core::Expected<FrameStats> Renderer::Impl::renderFrame(const RenderWorld& world, const content::AssetCache& assets) {
    const auto start = std::chrono::steady_clock::now();
    Impl& s = *this;
    FrameStats stats;
    // Bakes first: they use the compute bindings (storage buffer 0, image unit 0) that the frame binds below.
    if (auto baked = s.prepareEnvironment(world, assets, stats); !baked) return std::unexpected(baked.error());
    auto setup = s.prepareFrame(world, assets);
    if (!setup) return std::unexpected(setup.error());
    PassContext ctx = s.passContext(world, assets, *setup);
    Frame frame{world, s.settings, ctx, *setup, s.forward.lightBits(), s.frameExposure, s.frameProjection};

    const bool timed = s.settings.gpuTimings != RendererSettings::GpuTimings::Off;
    s.timers.setEnabled(timed);
    s.timers.beginFrame(s.frameIndex);
    graph::FrameGraph frameGraph(s.pool, s.timers);
    frameGraph.blackboard().put(SceneTargets{frameGraph.importTexture("hdr", s.targets.hdr), frameGraph.importTexture("depth", s.targets.depth),
                                             frameGraph.importTexture("display", s.targets.display)});
    s.composeFrame(frameGraph, frame);
    const SceneTargets& out = frameGraph.blackboard().get<SceneTargets>();
    frameGraph.markOutput(out.display);
    frameGraph.markOutput(out.hdr);  // readHdr() may read it after the frame
    if (auto compiled = frameGraph.compile(); !compiled) return std::unexpected(compiled.error());
    const auto records = frameGraph.execute();
    if (!records) return std::unexpected(records.error());
    s.pool.endFrame();
    const std::size_t skipped = s.forward.skipped();
    if (skipped && !s.reportedSkips) {
        core::logWarning(std::to_string(skipped) + " draws were skipped (see earlier messages)");
        s.reportedSkips = true;
    }
    s.recordPasses(*records, timed, stats);
    if (setup->autoExposure) s.exposureChange = s.autoExposure.update(world, s.settings, s.primingExposure);
    stats.exposure = s.frameExposure;
    ++s.frameIndex;
    if (setup->clustered) s.recordClusters(stats);
    stats.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats.drawCount = world.draws.size() - skipped;
    stats.drawBatches = s.forward.drawCalls();
    stats.meshSubmitMs = s.forward.submitMs();
    stats.meshDrawCallMs = s.forward.drawCallMs();
    stats.lightCount = world.lights.size();
    s.recordMemory(setup->clustered, stats);
    return stats;
}

core::Expected<void> Renderer::Impl::prepareEnvironment(const RenderWorld& world, const content::AssetCache& assets, FrameStats& stats) {
    if (!world.environment) {
        environment.reset();  // a scene without an environment keeps no IBL memory
        bakedFrom.reset();
        gl::bindTexture(unit::Dfg, dfg);
        return {};
    }
    if (!bakedFrom || !bakedFrom->sameBakeAs(*world.environment)) {
        const auto bakeStart = std::chrono::steady_clock::now();
        const std::filesystem::path& cacheDir = settings.ibl.cacheDirectory;
        const std::uint64_t key = cacheDir.empty() ? 0 : ibl::bakeKey(*world.environment, assets, settings.ibl);
        std::optional<ibl::BakedEnvironment> cached;
        if (!cacheDir.empty()) cached = ibl::loadBake(ibl::bakeCachePath(cacheDir, key), key, settings.ibl);
        if (cached) {
            environment = std::move(*cached);
            environment->bakeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - bakeStart).count();
        } else {
            auto baked = ibl::bakeEnvironment(*world.environment, assets, shaders, settings.ibl);
            if (!baked) return std::unexpected(baked.error());
            environment = std::move(*baked);
            if (!cacheDir.empty())
                if (auto stored = ibl::storeBake(ibl::bakeCachePath(cacheDir, key), key, *environment); !stored)
                    core::logWarning("IBL cache not written: " + stored.error().toString());  // the bake itself is fine
        }
        stats.environmentFromCache = environment->fromCache;
        bakedFrom = world.environment;
        stats.environmentBakeMs = environment->bakeMs;
    }
    stats.environmentIrradianceCube = bool(environment->irradiance);
    stats.environmentShError = environment->shError;
    EnvironmentUniforms env{};
    std::copy(environment->sh.begin(), environment->sh.end(), env.sh);
    env.environmentParams = vec4(world.environment->intensity, std::cos(world.environment->rotation), std::sin(world.environment->rotation),
                      float(environment->specular.levels() - 1));
    environmentUniforms.update(0, sizeof env, &env);
    gl::bindUniformBuffer(ubo::Environment, environmentUniforms);
    gl::bindTexture(unit::SpecularEnvironment, environment->specular);
    gl::bindTexture(unit::SourceEnvironment, environment->source);
    if (environment->irradiance) gl::bindTexture(unit::IrradianceEnvironment, environment->irradiance);
    gl::bindTexture(unit::Dfg, dfg);
    return {};
}

core::Expected<FrameSetup> Renderer::Impl::prepareFrame(const RenderWorld& world, const content::AssetCache& assets) {
    // Shadowed lights first: their mask slots go into the light buffer, and they decide whether depth needs
    // stencil (kept while the scene has shadow-casting lights and casters, so a light leaving the view for a
    // frame does not reallocate the target).
    sdf.prepare(world, settings.sdf);
    if (settings.shadows) {
        shadows.prepare(world, assets, targets.width, targets.height, settings.shadowScissor, settings.truncateShadowVolumes, settings.jobs,
                        shadowSlots);
        shadows.releaseUnused();
    } else {
        shadowSlots.assign(world.lights.size(), 0);
    }
    const bool wantStencil = settings.shadows && shadows.wanted();
    if (wantStencil != targets.hasStencil()) {
        auto remade = RenderTargets::create(targets.width, targets.height, wantStencil);
        if (!remade) return std::unexpected(remade.error());
        targets = std::move(*remade);
        pool.invalidateFramebuffers();
        shadows.invalidateFramebuffers();
    }
    FrameSetup need;
    need.shadowed = settings.shadows && shadows.active();
    need.deferred = settings.path == RenderPath::Deferred;
    need.clustered = settings.path == RenderPath::ForwardPlus || need.deferred;  // deferred lighting is clustered
    need.sdf = sdf.active();
    need.sky = world.environment && settings.debugView == DebugView::None;
    need.autoExposure = AutoExposurePass::wanted(world, settings);
    if (!need.autoExposure) autoExposure.invalidate();  // re-enabled, it meters afresh
    frameExposure = autoExposure.frameExposure(world, settings);
    need.taa = TemporalPass::wanted(world, settings);
    if (!need.taa) taa.invalidate();
    frameProjection = need.taa ? taa.beginFrame(world, settings, targets.width, targets.height, cutPending) : world.camera.projection;
    cutPending = false;
    uploadFrameData(world, need.shadowed, frameExposure, frameProjection);
    forward.prepare(world);
    need.blended = forward.hasBlended();
    if (need.clustered) clusters.prepare(world, targets.width, targets.height, settings.clusters);
    need.surfaceLists = need.clustered && clusters.surfaceLists();
    // Shadow volumes and surface light lists need depth before shading: such forward frames lay it down first.
    need.prepass = !need.deferred && (settings.depthPrepass || need.shadowed || need.surfaceLists);
    need.depthOfField = settings.depthOfField && world.camera.lensRadius > 0.0f && settings.debugView == DebugView::None;
    need.reflections = ReflectionPass::wanted(world, settings);
    need.bloom = BloomPass::wanted(world, settings);
    need.fxaa = settings.antiAliasing == RendererSettings::AntiAliasing::Fxaa ||
                (settings.antiAliasing == RendererSettings::AntiAliasing::Camera && world.camera.fxaa);
    need.reflectionsThisFrame = need.reflections && settings.reflections.source == ReflectionSettings::Source::ThisFrame;
    // Without reflections from the previous frame their history goes stale (the pool frees it when unused).
    if (!need.reflections || need.reflectionsThisFrame) reflections.invalidate();
    need.prepass = need.prepass || (need.reflections && !need.deferred);  // the rays start from the prepass's surfaces
    return need;
}

void Renderer::Impl::uploadFrameData(const RenderWorld& world, bool shadowed, float exposure, const mat4& projection) {
    // The lights' GPU records, with their shadow mask slots.
    gpuLights.resize(world.lights.size());
    for (std::size_t i = 0; i < world.lights.size(); ++i) gpuLights[i] = packLight(world.lights[i], shadowed ? shadowSlots[i] : 0u);
    FrameUniforms frame{};
    frame.view = world.camera.view;
    frame.projection = projection;
    frame.viewProjection = projection * world.camera.view;
    frame.cameraPositionExposure = vec4(world.camera.position, exposure);
    frame.counts = glm::uvec4(static_cast<std::uint32_t>(world.lights.size()), settings.multiscatterCompensation ? 0u : gpu::ShadingNoMultiscatter,
                              settings.reflections.halfResolution && !settings.reflections.resolve ? 1u : 0u, 0);
    frameUniforms.update(0, sizeof frame, &frame);
    const std::size_t lightBytes = std::max<std::size_t>(world.lights.size(), 1) * sizeof(GpuLight);
    if (lights.size() < lightBytes) lights = gl::Buffer::create(lightBytes * 2, nullptr, true);
    lights.update(0, gpuLights.size() * sizeof(GpuLight), gpuLights.data());
    gl::bindUniformBuffer(ubo::Frame, frameUniforms);
    gl::bindStorageBuffer(ssbo::Lights, lights);
}

PassContext Renderer::Impl::passContext(const RenderWorld& world, const content::AssetCache& assets, const FrameSetup& need) {
    return PassContext{
        .shaders = shaders,
        .gpu = gpu,
        .assets = assets,
        .targets = targets,
        .debugView = settings.debugView,
        .tonemapper = settings.tonemapper,
        .clustered = need.clustered,
        .environment = world.environment.has_value(),
        .specularAntiAliasing = settings.specularAntiAliasing,
        .shadowMask = need.shadowed,
        .sdfShadows = need.shadowed && need.sdf && sdf.castsShadows(),
        .irradianceCube = world.environment && environment && bool(environment->irradiance),
        .surfaceLists = need.surfaceLists,
        .reflections = need.reflections,
        .reflectionsThisFrame = need.reflectionsThisFrame,
    };
}

void Renderer::Impl::recordPasses(const std::vector<graph::PassRecord>& records, bool timed, FrameStats& stats) {
    const std::vector<graph::PassTiming> timings =
        timed ? timers.collect(settings.gpuTimings == RendererSettings::GpuTimings::Blocking) : std::vector<graph::PassTiming>{};
    for (const graph::PassRecord& r : records) {
        if (r.culled) {
            stats.culledPasses.push_back(r.name);
            continue;
        }
        PassTiming t{r.name, -1.0, r.cpuMs};
        // The newest available measurement of this pass (this frame's when blocking).
        for (const graph::PassTiming& g : timings)
            if (g.name == r.name) t.gpuMs = g.gpuMs;
        stats.passes.push_back(t);
    }
}

void Renderer::Impl::recordClusters(FrameStats& stats) {
    stats.clusters = clusters.grid().count();
    // Blocking: this frame's counters. Otherwise the last ones read (a frame late), without a stall.
    const clusters::CullCounters c =
        settings.gpuTimings == RendererSettings::GpuTimings::Blocking ? clusters.readCounters() : clusters.lastCounters();
    stats.clusterEntries = c.listedEntries;
    stats.clusterDroppedEntries = c.droppedEntries;
    stats.clustersOverflowing = c.overflowingClusters;
    stats.surfaceTiles = clusters.surfaceLists() ? clusters.grid().surfaceTileCount() : 0;
    stats.surfaceEntries = c.listedSurfaceEntries;
    stats.surfaceFallbackTiles = c.surfaceTilesPastCapacity + c.surfaceTilesPastPool;
    if (c.droppedEntries && !reportedOverflow) {
        core::logWarning(std::to_string(c.overflowingClusters) + " clusters hold more than " + std::to_string(settings.clusters.maxLightsPerCluster) +
                         " lights or found the index pool full; " + std::to_string(c.droppedEntries) +
                         " light entries were not shaded (the pool grows for the next frame; raise the capacity if it persists)");
        reportedOverflow = true;
    }
}

void Renderer::Impl::recordMemory(bool clustered, FrameStats& stats) const {
    stats.shaderVariants = shaders.variantCount();
    stats.memory.targets = targets.bytes();
    stats.memory.transient = pool.bytes();
    stats.memory.lightLists = clustered ? clusters.bytes() : 0;
    stats.memory.shadows = shadows.bytes();
    stats.memory.sdf = sdf.bytes();
    stats.memory.draws = forward.gpuBytes();
    stats.shadows = settings.shadows ? shadows.stats() : ShadowStats{};
    stats.memory.assets = gpu.bytesAllocated();
    stats.memory.environment = std::size_t(dfg.width()) * std::size_t(dfg.height()) * 8 + (environment ? environment->bytes : 0);
}

std::vector<float> Renderer::readDepth() const {
    const RenderTargets& t = impl_->targets;
    return topRowFirst(t.depth.readDepth(), t.height);
}

content::ImageRgba8 Renderer::readColor() const {
    const RenderTargets& t = impl_->targets;
    std::vector<std::uint8_t> bottomUp(std::size_t(t.width) * std::size_t(t.height) * 4);
    t.displayFramebuffer.readRgba8(0, t.width, t.height, bottomUp.data());
    return content::ImageRgba8{t.width, t.height, topRowFirst(bottomUp, t.height)};
}

content::ImageRgbaF Renderer::readHdr() const {
    const RenderTargets& t = impl_->targets;
    content::ImageRgbaF image{t.width, t.height, std::vector<float>(std::size_t(t.width) * t.height * 4)};
    std::vector<float> bottomUp(image.pixels.size());
    t.hdrFramebuffer.readRgbaF(0, t.width, t.height, bottomUp.data());
    const std::size_t row = std::size_t(t.width) * 4;
    const float unexpose = 1.0f / impl_->frameExposure;
    for (int y = 0; y < t.height; ++y) {
        const float* src = &bottomUp[std::size_t(t.height - 1 - y) * row];
        float* dst = &image.pixels[std::size_t(y) * row];
        for (std::size_t i = 0; i < row; ++i) dst[i] = (i % 4 == 3) ? src[i] : src[i] * unexpose;
    }
    return image;
}

core::Expected<std::size_t> Renderer::reloadShaders() { return impl_->shaders.reload(); }

std::uint32_t Renderer::displayTexture() const { return impl_->targets.display.name(); }

void Renderer::presentToDefaultFramebuffer() const {
    gl::blitToDefault(impl_->targets.displayFramebuffer, impl_->targets.width, impl_->targets.height);
}

}  // namespace facet::render
