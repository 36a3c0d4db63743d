#include <algorithm>
#include <optional>
#include <cmath>
#include <chrono>
#include <functional>

#include <facet/core/Log.hpp>

#include <facet/render/GpuLayouts.hpp>
#include "ShadowPass.hpp"

namespace facet::render {
namespace {

// Caps are pushed a little away from the camera (reversed-Z: towards 0) so that a light cap, which lies
// exactly on its caster's lit triangle, fails the depth test there in every case: the lit surface counts the
// cap (-1) and the dark cap (+1) behind it and stays lit, instead of depending on how two rasterisations of
// one triangle round. Side quads are not offset: seen edge-on, a slope-scaled offset would push them behind
// the receivers they pass in front of (measured: a lit band below every terminator).
constexpr float kVolumeOffsetFactor = -1.0f, kVolumeOffsetUnits = -2.0f;


std::string meshName(const content::AssetCache& assets, MeshHandle h) {
    const content::MeshAsset* a = assets.mesh(h);
    if (a && !a->builtinName.empty()) return "builtin:" + a->builtinName;
    if (a && !a->file.empty()) return a->file.string();
    return "mesh #" + std::to_string(h.index);
}

}  // namespace

const shadows::CasterMesh* ShadowPass::casterFor(MeshHandle mesh, const content::AssetCache& assets) {
    // Handles are per cache: another cache's (a new scene's) mesh 0 is not this one's (GpuAssets does the same).
    if (assets.id() != casterCache_) {
        casters_.clear();
        casterCache_ = assets.id();
    }
    auto [it, inserted] = casters_.try_emplace(mesh.key());
    if (inserted) {
        const content::MeshAsset* asset = assets.mesh(mesh);
        const content::MeshTopology* topology = asset ? assets.topology(mesh) : nullptr;
        if (asset && topology && asset->data.triangleCount() > 0) {
            it->second = std::make_unique<shadows::CasterMesh>(shadows::buildCasterMesh(asset->data, *topology));
            const shadows::CasterMesh& c = *it->second;
            if (!c.closed)
                core::logInfo(meshName(assets, mesh) + " is not closed (" + std::to_string(c.boundaryEdges) +
                              " boundary edges, " + std::to_string(c.nonManifoldEdges) +
                              " non-manifold): its shadow volumes are built from both sides of every triangle");
        }
    }
    return it->second.get();
}

void ShadowPass::prepare(const RenderWorld& world, const content::AssetCache& assets, int width, int height, bool scissor,
                         bool truncate, core::JobSystem* jobs, std::vector<std::uint32_t>& slots) {
    const auto start = std::chrono::steady_clock::now();
    lights_.clear();
    stats_ = {};
    slots.assign(world.lights.size(), 0);
    bool anyLight = false;
    for (std::size_t l = 0; l < world.lights.size(); ++l) anyLight |= l < world.lightCastsShadows.size() && world.lightCastsShadows[l];
    // Without a shadow-casting light the casters are not even listed (a frame pays only for what it uses).
    FrameCasters casters = anyLight ? collectCasters(world) : FrameCasters{};
    wanted_ = anyLight && !casters.draws.empty();
    keep_ = wanted_ || (anyLight && !casters.sdfBounds.empty());
    if (!wanted_) casters_.clear();  // no mesh casters: nothing to keep their CPU data for
    if (!keep_) return;
    boundCasters(world, assets, casters);
    const double scissorArea = chooseLights(world, casters, width, height, scissor, slots);
    if (lights_.empty()) return;
    extractVolumes(world, casters, truncate, jobs);
    stats_.shadowedLights = std::uint32_t(lights_.size());
    for (std::size_t k = 0; k < lights_.size(); ++k) {
        stats_.volumes += std::uint32_t(casters.perLight[k].size());
        for (const auto& entry : casters.perLight[k]) {
            stats_.zFailVolumes += entry.second ? 1u : 0u;
            stats_.casterTriangles += casters.meshes[entry.first]->triangles.size();
        }
        stats_.volumeTriangles += casters.counts[k].sideTriangles + casters.counts[k].capTriangles;
        stats_.capTriangles += casters.counts[k].capTriangles;
    }
    stats_.scissorFraction = scissorArea / double(lights_.size());
    stats_.extractionMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

ShadowPass::FrameCasters ShadowPass::collectCasters(const RenderWorld& world) {
    FrameCasters casters;
    // Casters: opaque draws that cast. A volume is built from triangles, not texels, so an alpha-masked or
    // blended surface would cast the shadow of its whole triangles (a leaf card as a black square): they cast
    // none.
    const DrawList& draws = world.draws;
    for (std::size_t i = 0; i < draws.size(); ++i)
        if ((i >= draws.castsShadows.size() || draws.castsShadows[i]) &&
            world.materials[draws.material[i]].alphaMode == RenderAlphaMode::Opaque)
            casters.draws.push_back(i);
    // SDF casters' bounds, culled per light like mesh casters (unbounded roots, planes, always count).
    for (const GpuSdfRoot& r : world.sdf.roots) {
        if (!r.program.z) continue;
        casters.sdfUnbounded.push_back(r.boundsMin.w > 0.5f);
        const vec3 lo(r.boundsMin), hi(r.boundsMax);
        casters.sdfBounds.push_back(casters.sdfUnbounded.back() ? shadows::Sphere{} : shadows::Sphere{(lo + hi) * 0.5f, glm::length(hi - lo) * 0.5f});
    }
    return casters;
}

void ShadowPass::boundCasters(const RenderWorld& world, const content::AssetCache& assets, FrameCasters& casters) {
    const DrawList& draws = world.draws;
    // Bounds of each caster in render space (cheap), so that culling runs before any vertex is transformed.
    placed_.resize(casters.draws.size());
    casters.bounds.resize(casters.draws.size());
    casters.meshes.resize(casters.draws.size());
    casters.used.assign(casters.draws.size(), 0);
    for (std::size_t c = 0; c < casters.draws.size(); ++c) {
        const std::size_t i = casters.draws[c];
        casters.meshes[c] = casterFor(draws.mesh[i], assets);
        if (!casters.meshes[c]) continue;
        const mat4& m = draws.model[i];
        const float scale = std::max({glm::length(vec3(m[0])), glm::length(vec3(m[1])), glm::length(vec3(m[2]))});
        casters.bounds[c] = {vec3(m * vec4(casters.meshes[c]->center, 1.0f)), casters.meshes[c]->radius * scale};
        placed_[c].mesh = nullptr;  // placed below when some light needs it
    }
}

double ShadowPass::chooseLights(const RenderWorld& world, FrameCasters& casters, int width, int height, bool scissor,
                                std::vector<std::uint32_t>& slots) {
    const shadows::Frustum frustum = shadows::viewFrustum(world.camera);
    double scissorArea = 0.0;
    for (std::uint32_t l = 0; l < world.lights.size(); ++l) {
        if (l >= world.lightCastsShadows.size() || !world.lightCastsShadows[l]) continue;
        const RenderLight& light = world.lights[l];
        if (!shadows::lightReachesView(frustum, light)) {
            ++stats_.skippedLights;
            continue;
        }
        const vec4 h = shadows::homogeneousLight(light);
        std::vector<std::pair<std::uint32_t, bool>> list;
        for (std::uint32_t c = 0; c < casters.draws.size(); ++c) {
            if (!casters.meshes[c]) continue;
            if (!shadows::casterInLightRange(casters.bounds[c], light) ||
                !shadows::volumeMayBeVisible(frustum, casters.bounds[c], h, light.range)) {
                ++stats_.culledVolumes;
                continue;
            }
            // Z-pass leaves out the caps on the premise that the caster's own surface hides its light cap: not so
            // for open meshes (a single-sided plane seen from behind), which count z-fail.
            list.emplace_back(c, !casters.meshes[c]->closed || shadows::nearPlaneMayBeShadowed(world.camera, casters.bounds[c], h));
            casters.used[c] = 1;
        }
        const gl::ScissorRect rect = scissor ? shadows::lightScissor(world.camera, light, width, height)
                                             : gl::ScissorRect{0, 0, width, height};
        bool sdfInReach = false;
        for (std::size_t k = 0; k < casters.sdfBounds.size() && !sdfInReach; ++k)
            sdfInReach = casters.sdfUnbounded[k] || (shadows::casterInLightRange(casters.sdfBounds[k], light) &&
                                                     shadows::volumeMayBeVisible(frustum, casters.sdfBounds[k], h, light.range));
        if ((list.empty() && !sdfInReach) || rect.width <= 0 || rect.height <= 0) {
            ++stats_.skippedLights;  // nothing in view can be shadowed from it: it shades unshadowed
            continue;
        }
        ShadowedLight s;
        s.light = l;
        s.slot = std::uint32_t(lights_.size());
        s.scissor = rect;
        scissorArea += double(rect.width) * double(rect.height) / (double(width) * double(height));
        slots[l] = s.slot + 1;
        lights_.push_back(std::move(s));
        casters.perLight.push_back(std::move(list));
    }
    return scissorArea;
}

void ShadowPass::extractVolumes(const RenderWorld& world, FrameCasters& casters, bool truncate, core::JobSystem* jobs) {
    // Place the casters some light needs (their render-space vertices), then extract per light; both in
    // parallel on the job system when there is one.
    const DrawList& draws = world.draws;
    auto placeRange = [&](std::size_t begin, std::size_t end) {
        for (std::size_t c = begin; c < end; ++c)
            if (casters.used[c]) {
                const std::size_t i = casters.draws[c];
                shadows::placeCaster(*casters.meshes[c], draws.model[i], draws.mirrored[i] != 0, placed_[c]);
            }
    };
    casters.counts.assign(lights_.size(), {});
    auto extractRange = [&](std::size_t begin, std::size_t end) {
        std::vector<std::int8_t> scratch;
        for (std::size_t k = begin; k < end; ++k) {
            ShadowedLight& s = lights_[k];
            const vec4 h = shadows::homogeneousLight(world.lights[s.light]);
            for (const auto& [c, zFail] : casters.perLight[k]) {
                const float extrusion =
                    truncate ? shadows::extrusionDistance(world.lights[s.light], placed_[c].center, placed_[c].radius) : 0.0f;
                const shadows::VolumeCounts n = shadows::appendShadowVolume(
                    placed_[c], h, zFail ? s.zFail : s.zPass, zFail ? &s.zFailCaps : nullptr, scratch, extrusion);
                casters.counts[k].sideTriangles += n.sideTriangles;
                casters.counts[k].capTriangles += n.capTriangles;
            }
        }
    };
    if (jobs && jobs->threadCount() > 1) {
        jobs->parallelFor(casters.draws.size(), 16, placeRange);
        jobs->parallelFor(lights_.size(), 1, extractRange);
    } else {
        placeRange(0, casters.draws.size());
        extractRange(0, lights_.size());
    }
}

void ShadowPass::releaseUnused() {
    if (keep_) return;
    // The scene has no shadow-casting light with casters any more: give the GPU memory back.
    mask_ = {};
    layerFramebuffers_.clear();
    sdfVisibility_ = {};
    sdfVisibilityFramebuffers_.clear();
    vertices_ = {};
    vertexArray_ = {};
    framebufferDepth_ = 0;
}

void ShadowPass::declare(graph::FrameGraph& graph, Frame& frame) {
    const graph::Blackboard& board = graph.blackboard();
    const std::optional<SdfSurfaces> surfaces = board.find<SdfSurfaces>() ? std::optional(board.get<SdfSurfaces>()) : std::nullopt;
    const std::optional<SdfShadowCasting> casting =
        board.find<SdfShadowCasting>() ? std::optional(board.get<SdfShadowCasting>()) : std::nullopt;
    graph.addPass("shadow volumes",
                  [&](graph::PassBuilder& b) {
                      b.read(graph.blackboard().get<SceneTargets>().depth);
                      if (surfaces) {
                          b.read(surfaces->ids);
                          b.read(surfaces->normals);
                      }
                      graph.blackboard().put(ShadowMask{b.write(graph.importTexture("shadow mask", mask_))});
                  },
                  [this, &frame, surfaces, casting](const graph::PassResources& r) {
                      std::optional<SdfShadows> sdf;
                      if (casting && surfaces)
                          sdf = SdfShadows{casting->defines,   casting->march,        frame.settings.sdf.maxDistance,
                                           frame.settings.sdf.shadowSoftness, &r.texture(surfaces->ids), &r.texture(surfaces->normals),
                                           surfaces->inGBuffer};
                      return execute(frame.ctx, frame.world, frame.ctx.targets.depth, frame.settings.measureShadowFill, sdf ? &*sdf : nullptr);
                  });
}

core::Expected<void> ShadowPass::execute(PassContext& ctx, const RenderWorld& world, const gl::Texture2D& depth,
                                         bool measureFill, const SdfShadows* sdf) {
    if (lights_.empty()) return {};
    if (auto made = ensureMask(depth); !made) return made;
    uploadVolumes();
    static constexpr std::string_view kVolumeFiles[] = {"shadow_volume.vert", "depth_only.frag"};
    static constexpr std::string_view kMaskFiles[] = {"fullscreen.vert", "shadow_mask.frag"};
    auto volume = ctx.shaders.program(kVolumeFiles);
    if (!volume) return std::unexpected(volume.error());
    auto resolve = ctx.shaders.program(kMaskFiles);
    if (!resolve) return std::unexpected(resolve.error());
    const gl::Program* sdfShadow = nullptr;
    if (sdf) {
        static constexpr std::string_view kSdfFiles[] = {"fullscreen.vert", "sdf_shadow.frag"};
        std::vector<std::string> defines = sdf->defines;
        if (sdf->idsInGBuffer) defines.emplace_back("SDF_IDS_IN_GBUFFER");
        auto p = ctx.shaders.program(kSdfFiles, defines);
        if (!p) return std::unexpected(p.error());
        sdfShadow = *p;
    }
    if (auto made = ensureSdfVisibility(depth.width(), depth.height(), sdf != nullptr); !made) return made;
    gl::setScissor(nullptr);
    for (const gl::Framebuffer& fb : layerFramebuffers_) gl::clearColorUint(fb, 0, 0u);
    for (const gl::Framebuffer& fb : sdfVisibilityFramebuffers_) gl::clearColor(fb, 0, vec4(1.0f));
    gl::setViewport(0, 0, depth.width(), depth.height());
    for (const ShadowedLight& s : lights_) {
        if (sdfShadow) traceSdfShadow(s, *sdfShadow, *sdf, world, depth);
        if (!s.zPass.empty() || !s.zFail.empty() || !s.zFailCaps.empty()) drawVolumes(s, **volume, **resolve, measureFill);
    }
    gl::disableStencil();
    gl::setScissor(nullptr);
    gl::bindTexture(unit::ShadowMask, mask_);
    if (sdfVisibility_) gl::bindTexture(unit::SdfShadows, sdfVisibility_);
    return {};
}

core::Expected<void> ShadowPass::ensureMask(const gl::Texture2D& depth) {
    const int w = depth.width(), h = depth.height();
    const int layers = int((lights_.size() + 31) / 32);
    if (mask_ && mask_.width() == w && mask_.height() == h && mask_.layers() == layers && framebufferDepth_ == depth.name()) return {};
    mask_ = gl::Texture2D::createArray(w, h, layers, gl::Format::R32UI);
    layerFramebuffers_.clear();
    for (int layer = 0; layer < layers; ++layer) {
        auto fb = gl::Framebuffer::createLayer(mask_, layer, depth.format() == gl::Format::Depth32FStencil8 ? &depth : nullptr);
        if (!fb) return std::unexpected(fb.error());
        layerFramebuffers_.push_back(std::move(*fb));
    }
    framebufferDepth_ = depth.name();
    return {};
}

void ShadowPass::uploadVolumes() {
    // One vertex buffer for the frame: per light its z-pass then its z-fail triangles.
    std::vector<vec4> all;
    for (ShadowedLight& s : lights_) {
        s.zPassFirst = std::uint32_t(all.size());
        all.insert(all.end(), s.zPass.begin(), s.zPass.end());
        s.zFailFirst = std::uint32_t(all.size());
        all.insert(all.end(), s.zFail.begin(), s.zFail.end());
        s.zFailCapsFirst = std::uint32_t(all.size());
        all.insert(all.end(), s.zFailCaps.begin(), s.zFailCaps.end());
    }
    const std::size_t bytes = std::max<std::size_t>(all.size(), 3) * sizeof(vec4);
    if (vertices_.size() < bytes) {
        vertices_ = gl::Buffer::create(bytes + bytes / 2, nullptr, true);
        const gl::VertexAttribute position{0, 4, 0};
        vertexArray_ = gl::VertexArray::create(vertices_, sizeof(vec4), std::span(&position, 1), nullptr);
    }
    vertices_.update(0, all.size() * sizeof(vec4), all.data());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
}

core::Expected<void> ShadowPass::ensureSdfVisibility(int w, int h, bool wanted) {
    if (!wanted) {
        sdfVisibility_ = {};  // no SDF shadows this frame: no memory for them
        sdfVisibilityFramebuffers_.clear();
        return {};
    }
    // One R8 layer per shadowed light, cleared to fully visible; its own framebuffers, without depth (the pass
    // samples depth).
    const int count = int(lights_.size());
    if (sdfVisibility_ && sdfVisibility_.width() == w && sdfVisibility_.height() == h && sdfVisibility_.layers() == count) return {};
    sdfVisibility_ = gl::Texture2D::createArray(w, h, count, gl::Format::R8);
    sdfVisibilityFramebuffers_.clear();
    for (int layer = 0; layer < count; ++layer) {
        auto fb = gl::Framebuffer::createLayer(sdfVisibility_, layer, nullptr);
        if (!fb) return std::unexpected(fb.error());
        sdfVisibilityFramebuffers_.push_back(std::move(*fb));
    }
    return {};
}

void ShadowPass::traceSdfShadow(const ShadowedLight& s, const gl::Program& program, const SdfShadows& sdf, const RenderWorld& world,
                                const gl::Texture2D& depth) {
    // SDF casters: a shadow ray from every pixel in the light's rectangle, its visibility into the light's layer.
    sdfVisibilityFramebuffers_[s.slot].bind();
    gl::setScissor(&s.scissor);
    gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Off, false});
    program.use();
    program.set(0, std::tan(std::clamp(sdf.softness, 0.0f, 1.5f)));
    program.set(1, shadows::homogeneousLight(world.lights[s.light]));
    program.set(2, sdf.march);
    program.set(3, sdf.maxDistance);
    program.set(4, world.lights[s.light].range);
    gl::bindTexture(unit::SceneDepth, depth);
    if (sdf.surfaceIds) gl::bindTexture(sdf.idsInGBuffer ? unit::SdfGBufferIds : unit::SdfIds, *sdf.surfaceIds);
    if (sdf.surfaceNormals) gl::bindTexture(unit::SdfNormals, *sdf.surfaceNormals);
    empty_.bind();
    gl::drawFullscreenTriangle();
}

void ShadowPass::drawVolumes(const ShadowedLight& s, const gl::Program& volume, const gl::Program& resolve, bool measureFill) {
    const gl::Framebuffer& fb = layerFramebuffers_[s.slot / 32];
    fb.bind();
    gl::setScissor(&s.scissor);
    gl::clearStencil(fb, 0);
    // Count: depth tested, not written; no colour; both faces in one draw.
    gl::applyState({gl::DepthTest::Greater, false, gl::Cull::None, gl::Blend::Off, false});
    gl::setColorWrites(false);
    volume.use();
    vertexArray_.bind();
    if (!s.zPass.empty()) {
        gl::setStencilVolumeCounting(false);
        gl::drawTriangles(s.zPassFirst, std::uint32_t(s.zPass.size()));
    }
    if (!s.zFail.empty() || !s.zFailCaps.empty()) {
        gl::setStencilVolumeCounting(true);
        gl::drawTriangles(s.zFailFirst, std::uint32_t(s.zFail.size()));
        gl::setPolygonOffset(kVolumeOffsetFactor, kVolumeOffsetUnits);
        gl::drawTriangles(s.zFailCapsFirst, std::uint32_t(s.zFailCaps.size()));
    }
    if (measureFill) {
        // Every fragment the volumes rasterise inside the scissor, whatever the depth test would say.
        if (!fillQuery_) fillQuery_ = gl::SampleQuery::create();
        gl::disableStencil();
        gl::setPolygonOffset(0.0f, 0.0f);
        gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Off, false});
        fillQuery_.begin();
        gl::drawTriangles(s.zPassFirst, std::uint32_t(s.zPass.size() + s.zFail.size() + s.zFailCaps.size()));
        fillQuery_.end();
        stats_.volumeFragments += fillQuery_.samples();
    }
    // Resolve: this light's bit where the count is not zero.
    gl::setPolygonOffset(0.0f, 0.0f);
    gl::setColorWrites(true);
    gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Off, false});
    gl::setStencilTestNotZero();
    gl::setLogicOpOr(true);
    resolve.use();
    resolve.set(0, std::uint32_t(1u << (s.slot % 32)));
    empty_.bind();
    gl::drawFullscreenTriangle();
    gl::setLogicOpOr(false);
}

std::size_t ShadowPass::bytes() const {
    return (mask_ ? std::size_t(mask_.width()) * std::size_t(mask_.height()) * 4 * std::size_t(mask_.layers()) : 0) +
           (sdfVisibility_ ? std::size_t(sdfVisibility_.width()) * std::size_t(sdfVisibility_.height()) * std::size_t(sdfVisibility_.layers()) : 0) +
           vertices_.size();
}

}  // namespace facet::render
