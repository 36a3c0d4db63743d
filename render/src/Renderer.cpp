// Renderer: owns GPU state for a context; each frame it declares the passes the RenderWorld needs in a frame
// graph (opaque, sky when there is an environment, transparent when there are blended draws, tonemap), which
// culls, allocates and times them. Image-based lighting is baked when a scene's environment first appears or
// changes, and not at all for scenes without one.
#include <algorithm>
#include <chrono>
#include <optional>

#include <facet/core/Log.hpp>
#include <facet/render/Renderer.hpp>

#include "FrameUniforms.hpp"
#include "GpuAssets.hpp"
#include "RenderTargets.hpp"
#include "clusters/ClusterCulling.hpp"
#include "graph/FrameGraph.hpp"
#include "ibl/BakeCache.hpp"
#include "ibl/EnvironmentLighting.hpp"
#include "passes/DeferredLightingPass.hpp"
#include "passes/ForwardPass.hpp"
#include "passes/SdfPass.hpp"
#include "passes/ShadowPass.hpp"
#include "passes/SkyPass.hpp"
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
    TonemapPass tonemap;
    graph::TexturePool pool;
    graph::PassTimers timers;
    std::uint64_t frame = 0;
    float lastExposure = 1.0f;
    bool reportedSkips = false;
    bool reportedOverflow = false;
    clusters::ClusterCulling clusters;
    ShadowPass shadows;
    SdfPass sdf;
    std::vector<std::uint32_t> shadowSlots;  // per light of the last frame: 1 + mask slot, 0 unshadowed
    std::vector<GpuLight> shadedLights;      // the frame's lights with their shadow slots (when any is shadowed)
};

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
ShaderLibrary& Renderer::shaders() { return impl_->shaders; }

core::Expected<FrameStats> Renderer::render(const RenderWorld& world, const content::AssetCache& assets) {
    const auto start = std::chrono::steady_clock::now();
    Impl& s = *impl_;

    FrameStats stats;
    // Bakes first: they use the compute bindings (storage buffer 0, image unit 0) that the frame binds below.
    if (world.environment) {
        if (!s.bakedFrom || !s.bakedFrom->sameBakeAs(*world.environment)) {
            const auto bakeStart = std::chrono::steady_clock::now();
            const std::filesystem::path& cacheDir = s.settings.ibl.cacheDirectory;
            const std::uint64_t key = cacheDir.empty() ? 0 : ibl::bakeKey(*world.environment, assets, s.settings.ibl);
            std::optional<ibl::BakedEnvironment> cached;
            if (!cacheDir.empty()) cached = ibl::loadBake(ibl::bakeCachePath(cacheDir, key), key, s.settings.ibl);
            if (cached) {
                s.environment = std::move(*cached);
                s.environment->bakeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - bakeStart).count();
            } else {
                auto baked = ibl::bakeEnvironment(*world.environment, assets, s.shaders, s.settings.ibl);
                if (!baked) return std::unexpected(baked.error());
                s.environment = std::move(*baked);
                if (!cacheDir.empty())
                    if (auto stored = ibl::storeBake(ibl::bakeCachePath(cacheDir, key), key, *s.environment); !stored)
                        core::logWarning("IBL cache not written: " + stored.error().toString());  // the bake itself is fine
            }
            stats.environmentFromCache = s.environment->fromCache;
            s.bakedFrom = world.environment;
            stats.environmentBakeMs = s.environment->bakeMs;
        }
        stats.environmentIrradianceCube = bool(s.environment->irradiance);
        stats.environmentShError = s.environment->shError;
        EnvironmentUniforms env{};
        std::copy(s.environment->sh.begin(), s.environment->sh.end(), env.sh);
        env.params = vec4(world.environment->intensity, std::cos(world.environment->rotation),
                          std::sin(world.environment->rotation), float(s.environment->specular.levels() - 1));
        s.environmentUniforms.update(0, sizeof env, &env);
        gl::bindUniformBuffer(kEnvironmentUniformBinding, s.environmentUniforms);
        gl::bindTexture(kSpecularEnvironmentUnit, s.environment->specular);
        gl::bindTexture(kSourceEnvironmentUnit, s.environment->source);
        if (s.environment->irradiance) gl::bindTexture(kIrradianceEnvironmentUnit, s.environment->irradiance);
    } else if (s.environment) {
        s.environment.reset();  // a scene without an environment keeps no IBL memory
        s.bakedFrom.reset();
    }
    gl::bindTexture(kDfgUnit, s.dfg);

    // Shadowed lights first: their mask slots go into the light buffer, and they decide whether depth needs
    // stencil (kept while the scene has shadow-casting lights and casters, so a light leaving the view for a
    // frame does not reallocate the target).
    s.sdf.prepare(world, s.settings.sdf);
    if (s.settings.shadows) {
        s.shadows.prepare(world, assets, s.targets.width, s.targets.height, s.settings.shadowScissor,
                          s.settings.truncateShadowVolumes, s.settings.jobs, s.shadowSlots);
        s.shadows.releaseUnused();
    } else {
        s.shadowSlots.assign(world.lights.size(), 0);
    }
    const bool shadowed = s.settings.shadows && s.shadows.active();
    const bool wantStencil = s.settings.shadows && s.shadows.wanted();
    if (wantStencil != s.targets.hasStencil()) {
        auto targets = RenderTargets::create(s.targets.width, s.targets.height, wantStencil);
        if (!targets) return std::unexpected(targets.error());
        s.targets = std::move(*targets);
        s.pool.invalidateFramebuffers();
        s.shadows.invalidateFramebuffers();
    }
    const std::vector<GpuLight>* lights = &world.lights;
    if (shadowed) {
        s.shadedLights = world.lights;
        for (std::size_t i = 0; i < s.shadedLights.size(); ++i) s.shadedLights[i].colorIntensity.w = float(s.shadowSlots[i]);
        lights = &s.shadedLights;
    }

    FrameUniforms frame{};
    frame.view = world.camera.view;
    frame.projection = world.camera.projection;
    frame.viewProjection = world.camera.projection * world.camera.view;
    frame.cameraPositionExposure = vec4(world.camera.position, world.camera.exposure);
    frame.counts = glm::uvec4(static_cast<std::uint32_t>(world.lights.size()),
                              s.settings.multiscatterCompensation ? 0u : kShadingNoMultiscatter, 0, 0);
    s.frameUniforms.update(0, sizeof frame, &frame);
    const std::size_t lightBytes = std::max<std::size_t>(world.lights.size(), 1) * sizeof(GpuLight);
    if (s.lights.size() < lightBytes) s.lights = gl::Buffer::create(lightBytes * 2, nullptr, true);
    s.lights.update(0, lights->size() * sizeof(GpuLight), lights->data());
    gl::bindUniformBuffer(kFrameUniformBinding, s.frameUniforms);
    gl::bindStorageBuffer(kLightStorageBinding, s.lights);
    s.lastExposure = world.camera.exposure;


    const bool deferred = s.settings.path == RenderPath::Deferred;
    const bool clustered = s.settings.path == RenderPath::ForwardPlus || deferred;  // deferred lighting is clustered
    PassContext ctx{s.shaders, s.gpu, assets, s.targets, s.settings.debugView, s.settings.tonemapper, clustered,
                    world.environment.has_value(), s.settings.specularAntiAliasing, shadowed,
                    shadowed && s.sdf.active() && s.sdf.castsShadows(),
                    world.environment && s.environment && bool(s.environment->irradiance)};
    s.forward.prepare(world);
    const bool sdf = s.sdf.active();
    if (clustered) s.clusters.prepare(world, s.targets.width, s.targets.height, s.settings.clusters);
    const bool surfaceLists = clustered && s.clusters.surfaceLists();
    ctx.surfaceLists = surfaceLists;
    const bool timed = s.settings.gpuTimings != RendererSettings::GpuTimings::Off;
    s.timers.setEnabled(timed);
    s.timers.beginFrame(s.frame);

    graph::FrameGraph frameGraph(s.pool, s.timers);
    const graph::ResourceId hdr = frameGraph.importTexture("hdr", s.targets.hdr);
    const graph::ResourceId depth = frameGraph.importTexture("depth", s.targets.depth);
    const graph::ResourceId display = frameGraph.importTexture("display", s.targets.display);
    core::Expected<void> failure;
    // Stencil shadow volumes, once scene depth exists: they write the mask that opaque lighting reads.
    graph::ResourceId shadowMask = 0;
    if (shadowed) shadowMask = frameGraph.importTexture("shadow mask", s.shadows.mask());
    // `sdfSurfaces`: the texture telling SDF pixels apart (kNoResource without SDFs), in the G-buffer when
    // `inGBuffer`.
    constexpr graph::ResourceId kNoResource = UINT32_MAX;
    auto addShadowPass = [&](graph::ResourceId sdfSurfaces, graph::ResourceId sdfNormals, bool inGBuffer) {
        frameGraph.addPass("shadow volumes",
                           [&, sdfSurfaces, sdfNormals](graph::PassBuilder& b) {
                               b.read(depth);
                               if (sdfSurfaces != kNoResource) b.read(sdfSurfaces);
                               if (sdfNormals != kNoResource) b.read(sdfNormals);
                               b.write(shadowMask);
                           },
                           [&, sdfSurfaces, sdfNormals, inGBuffer](const graph::PassResources& r) {
                               std::optional<ShadowPass::SdfShadows> sdfShadows;
                               if (s.sdf.active() && s.sdf.castsShadows())
                                   sdfShadows = ShadowPass::SdfShadows{s.sdf.defines(false),
                                                                       s.sdf.marchUniform(world, s.settings.sdf, s.targets.height),
                                                                       s.settings.sdf.maxDistance, s.settings.sdf.shadowSoftness,
                                                                       sdfSurfaces != kNoResource ? &r.texture(sdfSurfaces) : nullptr,
                                                                       sdfNormals != kNoResource ? &r.texture(sdfNormals) : nullptr,
                                                                       inGBuffer};
                               if (auto e = s.shadows.execute(ctx, world, s.targets.depth, s.settings.measureShadowFill,
                                                              sdfShadows ? &*sdfShadows : nullptr);
                                   !e)
                                   failure = e;
                           });
    };
    if (clustered) {
        // Writes the cluster light lists (buffers, which the graph does not track): never culled.
        frameGraph.addPass("light culling", [](graph::PassBuilder& b) { b.sideEffect(); }, [&](const graph::PassResources&) {
            if (auto r = s.clusters.cull(s.shaders); !r) failure = r;
            s.clusters.bind();
        });
    }
    // Surface light lists, once the opaque depth they are built from exists (buffers: a side effect).
    auto addSurfaceCulling = [&] {
        frameGraph.addPass("surface light culling",
                           [&](graph::PassBuilder& b) {
                               b.read(depth);
                               b.sideEffect();
                           },
                           [&](const graph::PassResources&) {
                               if (auto r = s.clusters.cullSurfaces(s.shaders, s.targets.depth); !r) failure = r;
                               s.clusters.bind();
                           });
    };
    if (deferred) {
        // G-buffer, 12 bytes per pixel of colour (docs/architecture.md): transient, pooled across frames.
        const int w = s.targets.width, h = s.targets.height;
        graph::ResourceId g0 = 0, g1 = 0, g2 = 0;
        frameGraph.addPass("gbuffer",
                           [&](graph::PassBuilder& b) {
                               g0 = b.createTexture("gbuffer base colour", {w, h, gl::Format::Srgb8Alpha8});
                               g1 = b.createTexture("gbuffer normal", {w, h, gl::Format::Rg16});
                               g2 = b.createTexture("gbuffer material", {w, h, gl::Format::Rgba8});
                               b.writeColor(g0);
                               b.writeColor(g1);
                               b.writeColor(g2);
                               b.writeColor(hdr);  // emission
                               b.writeDepth(depth);
                           },
                           [&](const graph::PassResources& r) { s.forward.drawGBuffer(world, ctx, *r.framebuffer()); });
        if (sdf) {
            // SDF surfaces into the same G-buffer and depth, before shadows so that they receive them.
            frameGraph.addPass("sdf march",
                               [&](graph::PassBuilder& b) {
                                   for (graph::ResourceId g : {g0, g1, g2, hdr}) {
                                       b.read(g);
                                       b.writeColor(g);
                                   }
                                   b.read(depth);
                                   b.writeDepth(depth);
                               },
                               [&](const graph::PassResources& r) {
                                   if (auto e = s.sdf.march(ctx, world, s.settings.sdf, true, *r.framebuffer()); !e) failure = e;
                               });
        }
        if (surfaceLists) addSurfaceCulling();  // after the SDFs: the lighting pass shades their pixels too
        if (shadowed) addShadowPass(sdf ? g2 : kNoResource, sdf ? g1 : kNoResource, true);
        frameGraph.addPass("deferred lighting",
                           [&](graph::PassBuilder& b) {
                               b.read(g0);
                               b.read(g1);
                               b.read(g2);
                               b.read(depth);
                               b.read(hdr);
                               if (shadowed) b.read(shadowMask);
                               b.writeColor(hdr);
                           },
                           [&, g0, g1, g2](const graph::PassResources& r) {
                               const GBufferTextures g{&r.texture(g0), &r.texture(g1), &r.texture(g2), &s.targets.depth};
                               if (auto e = s.deferredLighting.execute(ctx, g, s.forward.lightBits()); !e) failure = e;
                           });
    } else {
        // Shadow volumes and surface light lists need depth before shading: such frames always lay it down first.
        const bool prepass = s.settings.depthPrepass || shadowed || surfaceLists;
        if (prepass)
            frameGraph.addPass("depth prepass", [&](graph::PassBuilder& b) { b.writeDepth(depth); },
                               [&](const graph::PassResources& r) { s.forward.drawDepthOnly(world, ctx, *r.framebuffer()); });
        // Before the SDF march writes its depth: the lists then hold the meshes' points only (SDF shading and
        // transparent surfaces use the froxel lists).
        if (surfaceLists) addSurfaceCulling();
        // SDFs: traced once depth holds the meshes (after the prepass, else after the opaque pass), writing their
        // depth and root ids; shaded after the opaque pass, with the shadow mask when there is one.
        graph::ResourceId sdfIds = 0, sdfNormals = 0;
        auto addSdfMarch = [&] {
            const int w = s.targets.width, h = s.targets.height;
            frameGraph.addPass("sdf march",
                               [&](graph::PassBuilder& b) {
                                   sdfIds = b.createTexture("sdf ids", {w, h, gl::Format::R32UI});
                                   sdfNormals = b.createTexture("sdf normals", {w, h, gl::Format::Rg16});
                                   b.writeColor(sdfIds);
                                   b.writeColor(sdfNormals);
                                   b.read(depth);
                                   b.writeDepth(depth);
                               },
                               [&](const graph::PassResources& r) {
                                   if (auto e = s.sdf.march(ctx, world, s.settings.sdf, false, *r.framebuffer()); !e) failure = e;
                               });
        };
        if (sdf && prepass) addSdfMarch();
        if (shadowed) addShadowPass(sdf ? sdfIds : kNoResource, sdf ? sdfNormals : kNoResource, false);
        frameGraph.addPass("opaque",
                           [&](graph::PassBuilder& b) {
                               if (prepass) b.read(depth);
                               if (shadowed) b.read(shadowMask);
                               b.writeColor(hdr);
                               b.writeDepth(depth);
                           },
                           [&, prepass](const graph::PassResources& r) { s.forward.drawOpaque(world, ctx, *r.framebuffer(), prepass); });
        if (sdf && !prepass) addSdfMarch();
        if (sdf) {
            frameGraph.addPass("sdf shading",
                               [&](graph::PassBuilder& b) {
                                   b.read(sdfIds);
                                   b.read(sdfNormals);
                                   b.read(depth);
                                   b.read(hdr);
                                   if (shadowed) b.read(shadowMask);
                                   b.writeColor(hdr);
                               },
                               [&, sdfIds, sdfNormals](const graph::PassResources& r) {
                                   if (auto e = s.sdf.shade(ctx, world, s.settings.sdf, s.targets.depth, r.texture(sdfIds),
                                                            r.texture(sdfNormals),
                                                            s.forward.lightBits());
                                       !e)
                                       failure = e;
                               });
        }
    }
    if (world.environment && s.settings.debugView == DebugView::None) {
        frameGraph.addPass("sky",
                           [&](graph::PassBuilder& b) { b.read(hdr); b.read(depth); b.writeColor(hdr); b.writeDepth(depth); },
                           [&](const graph::PassResources&) {
                               if (auto r = s.sky.execute(ctx); !r) failure = r;
                           });
    }
    if (s.forward.hasBlended()) {
        frameGraph.addPass("transparent",
                           [&](graph::PassBuilder& b) { b.read(hdr); b.read(depth); b.writeColor(hdr); b.writeDepth(depth); },
                           [&](const graph::PassResources&) { s.forward.drawBlended(world, ctx); });
    }
    frameGraph.addPass("tonemap", [&](graph::PassBuilder& b) { b.read(hdr); b.writeColor(display); },
                       [&](const graph::PassResources&) {
                           if (auto r = s.tonemap.execute(ctx); !r) failure = r;
                       });
    frameGraph.markOutput(display);
    frameGraph.markOutput(hdr);  // readHdr() may read it after the frame
    if (auto compiled = frameGraph.compile(); !compiled) return std::unexpected(compiled.error());
    const std::vector<graph::PassRecord> records = frameGraph.execute();
    if (!failure) return std::unexpected(failure.error());
    s.pool.endFrame();
    const std::size_t skipped = s.forward.skipped();
    if (skipped && !s.reportedSkips) {
        core::logWarning(std::to_string(skipped) + " draws were skipped (see earlier messages)");
        s.reportedSkips = true;
    }

    const std::vector<graph::PassTiming> timings =
        timed ? s.timers.collect(s.settings.gpuTimings == RendererSettings::GpuTimings::Blocking) : std::vector<graph::PassTiming>{};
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
    ++s.frame;
    if (clustered) {
        stats.clusters = s.clusters.grid().count();
        {
            // Blocking: this frame's counters. Otherwise the last ones read (a frame late), without a stall.
            const clusters::CullCounters c = s.settings.gpuTimings == RendererSettings::GpuTimings::Blocking
                                                 ? s.clusters.readCounters() : s.clusters.lastCounters();
            stats.clusterEntries = c.listedEntries;
            stats.clusterDroppedEntries = c.droppedEntries;
            stats.clustersOverflowing = c.overflowingClusters;
            stats.surfaceTiles = s.clusters.surfaceLists() ? s.clusters.grid().surfaceTileCount() : 0;
            stats.surfaceEntries = c.listedSurfaceEntries;
            stats.surfaceFallbackTiles = c.surfaceTilesPastCapacity + c.surfaceTilesPastPool;
            if (c.droppedEntries && !s.reportedOverflow) {
                core::logWarning(std::to_string(c.overflowingClusters) + " clusters hold more than " +
                                 std::to_string(s.settings.clusters.maxLightsPerCluster) + " lights or found the index pool full; " +
                                 std::to_string(c.droppedEntries) +
                                 " light entries were not shaded (the pool grows for the next frame; raise the capacity if it persists)");
                s.reportedOverflow = true;
            }
        }
    }

    stats.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats.drawCount = world.draws.size() - skipped;
    stats.lightCount = world.lights.size();
    stats.shaderVariants = s.shaders.variantCount();
    stats.memory.targets = s.targets.bytes();
    stats.memory.transient = s.pool.bytes();
    stats.memory.lightLists = clustered ? s.clusters.bytes() : 0;
    stats.memory.shadows = s.shadows.bytes();
    stats.memory.sdf = s.sdf.bytes();
    stats.shadows = s.settings.shadows ? s.shadows.stats() : ShadowStats{};
    stats.memory.assets = s.gpu.bytesAllocated();
    stats.memory.environment = std::size_t(s.dfg.width()) * std::size_t(s.dfg.height()) * 8 +
                               (s.environment ? s.environment->bytes : 0);
    return stats;
}

LightEvaluationStats Renderer::measureLightEvaluations(const RenderWorld& world) const {
    const Impl& s = *impl_;
    const RenderTargets& t = s.targets;
    const clusters::LightSets sets = clusters::splitLights(world.lights);
    const clusters::Grid grid = clusters::makeGrid(t.width, t.height, s.settings.clusters, world.camera, world.lights, sets);
    // The CPU lists are a superset of every light reaching a cluster's points (the cluster test checks the GPU
    // lists match them), so the exact count only needs to look at them.
    const auto lists = clusters::cullOnCpu(grid, world.camera, world.lights, sets);
    const std::vector<float> depth = t.depth.readDepth();
    const bool clustered = s.settings.path != RenderPath::Forward;
    // Opaque pixels on clustered paths loop over their tile's surface list when the frame had them.
    const int surfaceTile = clustered ? grid.surfaceTile : 0;
    const auto surfaceLists = surfaceTile > 0 ? clusters::cullSurfacesOnCpu(grid, surfaceTile, world.camera, world.lights, lists, depth)
                                              : std::vector<std::vector<std::uint32_t>>{};
    const std::size_t surfaceTilesX = grid.surfaceTilesX;
    LightEvaluationStats out;
    double evaluated = 0.0, exact = 0.0;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            const float d = depth[std::size_t(y) * std::size_t(t.width) + std::size_t(x)];
            if (d <= 0.0f) continue;  // sky
            const vec3 p = clusters::surfacePoint(world.camera.projection, t.width, t.height, x, y, d);
            const auto& list = lists[clusters::clusterAt(grid, float(x) + 0.5f, float(y) + 0.5f, -p.z)];
            std::size_t reaching = sets.global.size();
            for (std::uint32_t i : list) reaching += clusters::lightReaches(world.lights[i], world.camera.view, p);
            exact += double(reaching);
            const std::size_t froxel = std::min<std::size_t>(list.size(), grid.maxPerCluster);
            std::size_t listed = froxel;  // also for tiles that fell back to their froxel lists
            if (surfaceTile > 0) {
                const auto& tileList = surfaceLists[std::size_t(y / surfaceTile) * surfaceTilesX + std::size_t(x / surfaceTile)];
                if (tileList.size() != 1 || tileList.front() != clusters::kSurfaceFallback) listed = tileList.size();
            }
            evaluated += clustered ? double(listed + sets.global.size()) : double(world.lights.size());
            ++out.pixels;
        }
    if (out.pixels) {
        out.evaluatedPerPixel = evaluated / double(out.pixels);
        out.exactPerPixel = exact / double(out.pixels);
    }
    return out;
}

std::vector<std::uint32_t> Renderer::readShadowMask(int layer) const {
    const Impl& s = *impl_;
    if (!s.settings.shadows || !s.shadows.active() || layer < 0 || layer >= s.shadows.mask().layers()) return {};
    const std::vector<std::uint32_t> bottomUp = s.shadows.mask().readUint(layer);
    const int w = s.shadows.mask().width(), h = s.shadows.mask().height();
    std::vector<std::uint32_t> out(bottomUp.size());
    for (int y = 0; y < h; ++y)
        std::copy_n(&bottomUp[std::size_t(h - 1 - y) * std::size_t(w)], w, &out[std::size_t(y) * std::size_t(w)]);
    return out;
}

std::vector<std::vector<std::uint32_t>> Renderer::readSurfaceLightLists() const {
    const Impl& s = *impl_;
    if (s.settings.path == RenderPath::Forward || !s.clusters.surfaceLists()) return {};
    return s.clusters.readSurfaceLists();
}

std::vector<float> Renderer::readDepth() const {
    const RenderTargets& t = impl_->targets;
    const std::vector<float> bottomUp = t.depth.readDepth();
    std::vector<float> out(bottomUp.size());
    for (int y = 0; y < t.height; ++y)
        std::copy_n(&bottomUp[std::size_t(t.height - 1 - y) * std::size_t(t.width)], t.width, &out[std::size_t(y) * std::size_t(t.width)]);
    return out;
}

std::vector<float> Renderer::readSdfShadowVisibility(int slot) const {
    const Impl& s = *impl_;
    const gl::Texture2D& v = s.shadows.sdfVisibility();
    if (!v || slot < 0 || slot >= v.layers()) return {};
    const std::vector<float> bottomUp = v.readRed(slot);
    std::vector<float> out(bottomUp.size());
    for (int y = 0; y < v.height(); ++y)
        std::copy_n(&bottomUp[std::size_t(v.height() - 1 - y) * std::size_t(v.width())], v.width(), &out[std::size_t(y) * std::size_t(v.width())]);
    return out;
}

const std::vector<std::uint32_t>& Renderer::shadowSlots() const { return impl_->shadowSlots; }

content::ImageRgba8 Renderer::readColor() const {
    const RenderTargets& t = impl_->targets;
    content::ImageRgba8 image{t.width, t.height, std::vector<std::uint8_t>(std::size_t(t.width) * t.height * 4)};
    std::vector<std::uint8_t> bottomUp(image.pixels.size());
    t.displayFramebuffer.readRgba8(0, t.width, t.height, bottomUp.data());
    const std::size_t row = std::size_t(t.width) * 4;
    for (int y = 0; y < t.height; ++y)
        std::copy_n(&bottomUp[std::size_t(t.height - 1 - y) * row], row, &image.pixels[std::size_t(y) * row]);
    return image;
}

content::ImageRgbaF Renderer::readHdr() const {
    const RenderTargets& t = impl_->targets;
    content::ImageRgbaF image{t.width, t.height, std::vector<float>(std::size_t(t.width) * t.height * 4)};
    std::vector<float> bottomUp(image.pixels.size());
    t.hdrFramebuffer.readRgbaF(0, t.width, t.height, bottomUp.data());
    const std::size_t row = std::size_t(t.width) * 4;
    const float unexpose = 1.0f / impl_->lastExposure;
    for (int y = 0; y < t.height; ++y) {
        const float* src = &bottomUp[std::size_t(t.height - 1 - y) * row];
        float* dst = &image.pixels[std::size_t(y) * row];
        for (std::size_t i = 0; i < row; ++i) dst[i] = (i % 4 == 3) ? src[i] : src[i] * unexpose;
    }
    return image;
}

void Renderer::presentToDefaultFramebuffer() const {
    gl::blitToDefault(impl_->targets.displayFramebuffer, impl_->targets.width, impl_->targets.height);
}

}  // namespace facet::render
