#pragma once
// Stencil shadow volumes for every shadow-casting light (Crow 1977; z-fail after Carmack / Bilodeau-Songy
// 2000; DOOM 3 BFG's per-light scissor and inside test). prepare() picks the frame's shadowed lights (a light
// whose range misses the view, or that no caster can shadow in view, gets no pass), extracts the volumes on
// the CPU (render/src/shadows/) and gives each shadowed light a slot. execute(), after depth is laid down, runs
// per light: clear stencil inside the light's scissor rectangle, draw its volumes with two-sided increment/
// decrement-wrap stencil (z-pass volumes first, then z-fail ones with caps), then OR the light's bit into the
// shadow mask where the count is not zero. The mask (R32UI array, 32 lights per layer) is what the lighting
// shaders read (include/shadows.glsl), so one lighting pass serves shadowed and unshadowed lights on every
// path, and clustered lists are unchanged.
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include <facet/core/JobSystem.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/internal/shadows/ShadowCulling.hpp>
#include <facet/render/internal/shadows/ShadowVolumes.hpp>

#include "Frame.hpp"

namespace facet::render {

class ShadowPass {
public:
    // Chooses shadowed lights and builds their volumes; `slots` gets one entry per light: 1 + its mask slot,
    // or 0 for unshadowed lights. Casters' CPU data is built on first use of a mesh and kept.
    // `scissor` and `truncate` as RendererSettings::shadowScissor / truncateShadowVolumes. Shadow-casting SDF roots
    // (RenderWorld::sdf) count as casters like meshes: a light they may shadow in view gets a slot.
    void prepare(const RenderWorld& world, const content::AssetCache& assets, int width, int height, bool scissor,
                 bool truncate, core::JobSystem* jobs, std::vector<std::uint32_t>& slots);
    // Any shadowed light this frame (then the lighting reads the mask).
    bool active() const { return !lights_.empty(); }
    // The feature's pass, once scene depth exists: reads SceneTargets' depth (and SdfSurfaces with
    // SdfShadowCasting when SDFs cast shadows), puts ShadowMask.
    void declare(graph::FrameGraph& graph, Frame& frame);
    // Frees the GPU memory once the scene has no shadow-casting lights with casters (kept while it has, so that
    // a light leaving the view for a frame does not reallocate). Call after prepare().
    void releaseUnused();
    // Whether the world has shadow-casting lights and mesh casters (keeps the stencil allocated while true).
    bool wanted() const { return wanted_; }
    // SDF shadow rays, traced after each light's stencil volumes: the SDF shaders' defines and march uniform.
    struct SdfShadows {
        std::vector<std::string> defines;
        vec4 march{0.0f};
        float maxDistance = 0.0f;
        float softness = 0.0f;  // SdfSettings::shadowSoftness
        // Which pixels SDFs drew: the forward paths' root ids (R32UI), or the G-buffer material (alpha 1 on SDF
        // pixels) when `idsInGBuffer`.
        const gl::Texture2D* surfaceIds = nullptr;
        const gl::Texture2D* surfaceNormals = nullptr;  // octahedral RG16 (the forward SDF normals or the G-buffer's)
        bool idsInGBuffer = false;
    };
    // Stencil passes into the mask; `depth` is the frame's depth-stencil target, already holding scene depth.
    // `measureFill` also counts the volumes' fragments (ShadowStats::volumeFragments); `sdf` (may be null) adds
    // the SDF casters' shadows.
    core::Expected<void> execute(PassContext& ctx, const RenderWorld& world, const gl::Texture2D& depth, bool measureFill,
                                 const SdfShadows* sdf);
    const gl::Texture2D& mask() const { return mask_; }
    // Per shadowed light (layer = slot), the visibility past SDF casters (R8; written when execute() had SDF
    // shadows this frame, and bound to texture unit 14).
    const gl::Texture2D& sdfVisibility() const { return sdfVisibility_; }
    // The depth target was recreated: its GL name may be reused, so the layer framebuffers are rebuilt.
    void invalidateFramebuffers() { framebufferDepth_ = 0; }
    ShadowStats stats() const { return stats_; }
    std::size_t bytes() const;

private:
    struct ShadowedLight {
        std::uint32_t light = 0;
        std::uint32_t slot = 0;
        gl::ScissorRect scissor;
        std::vector<vec4> zPass, zFail, zFailCaps;  // volume triangles
        std::uint32_t zPassFirst = 0, zFailFirst = 0, zFailCapsFirst = 0;  // in the frame's vertex buffer
    };
    // What prepare() works from: the frame's casting draws with their render-space bounds and caster meshes
    // (null: not usable), the SDF casters' bounds, then per shadowed light its casters (index, z-fail) and
    // triangle counts.
    struct FrameCasters {
        std::vector<std::size_t> draws;
        std::vector<shadows::Sphere> bounds;
        std::vector<const shadows::CasterMesh*> meshes;
        std::vector<char> used;  // some light needs the caster's render-space vertices
        std::vector<shadows::Sphere> sdfBounds;
        std::vector<char> sdfUnbounded;
        std::vector<std::vector<std::pair<std::uint32_t, bool>>> perLight;
        std::vector<shadows::VolumeCounts> counts;
    };
    const shadows::CasterMesh* casterFor(MeshHandle mesh, const content::AssetCache& assets);
    // The steps of prepare(): the casting draws and SDF casters, the draws' caster meshes and bounds (only when
    // some light may use them), the lights that get a slot (returns the sum of their scissor rectangles' screen
    // fractions), their volumes.
    FrameCasters collectCasters(const RenderWorld& world);
    void boundCasters(const RenderWorld& world, const content::AssetCache& assets, FrameCasters& casters);
    double chooseLights(const RenderWorld& world, FrameCasters& casters, int width, int height, bool scissor,
                        std::vector<std::uint32_t>& slots);
    void extractVolumes(const RenderWorld& world, FrameCasters& casters, bool truncate, core::JobSystem* jobs);
    // The steps of execute(): the mask and its layer framebuffers for `depth`, the frame's volume vertices, the
    // SDF visibility layers (freed when not `wanted`), then per light its SDF shadow rays and its volumes.
    core::Expected<void> ensureMask(const gl::Texture2D& depth);
    void uploadVolumes();
    core::Expected<void> ensureSdfVisibility(int width, int height, bool wanted);
    void traceSdfShadow(const ShadowedLight& light, const gl::Program& program, const SdfShadows& sdf, const RenderWorld& world,
                        const gl::Texture2D& depth);
    void drawVolumes(const ShadowedLight& light, const gl::Program& volume, const gl::Program& resolve, bool measureFill);
    std::unordered_map<std::uint64_t, std::unique_ptr<shadows::CasterMesh>> casters_;  // null: not usable
    std::uint64_t casterCache_ = 0;  // the AssetCache the casters' handles belong to
    std::vector<shadows::PlacedCaster> placed_;
    std::vector<ShadowedLight> lights_;
    bool wanted_ = false;
    bool keep_ = false;  // shadow-casting lights and casters exist: keep the GPU resources
    ShadowStats stats_;
    gl::Buffer vertices_;
    gl::VertexArray vertexArray_, empty_;
    gl::SampleQuery fillQuery_;
    gl::Texture2D mask_;
    std::vector<gl::Framebuffer> layerFramebuffers_;
    gl::Texture2D sdfVisibility_;
    std::vector<gl::Framebuffer> sdfVisibilityFramebuffers_;
    std::uint32_t framebufferDepth_ = 0;  // the depth texture the layer framebuffers were made with
};

}  // namespace facet::render
