#pragma once
// One frame as the features see it while they declare their passes: what the frame needs (FrameSetup, decided
// from the world and the settings before anything is declared), the world and settings, and the handles that
// features share through the frame graph's blackboard. Each feature reads the handles it needs from the
// blackboard and puts back the versions its passes wrote.
#include <cstdint>
#include <string>
#include <vector>

#include <facet/render/RenderWorld.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/internal/graph/FrameGraph.hpp>

#include "PassContext.hpp"

namespace facet::render {

// The passes a frame declares follow from these; a feature the frame does not need declares nothing.
struct FrameSetup {
    bool deferred = false;
    bool clustered = false;     // froxel light lists (forward+ and deferred)
    bool surfaceLists = false;  // with clustered: per-tile lists built from opaque depth
    bool prepass = false;       // forward paths: depth first (asked for, or needed by shadows or surface lists)
    bool sdf = false;           // SDF shapes in the frame
    bool shadowed = false;      // a shadowed light in view: stencil volumes write the shadow mask
    bool sky = false;           // an environment, drawn where nothing else is
    bool blended = false;       // alpha-blended draws
    bool depthOfField = false;  // a thin-lens camera and depth of field on
    bool reflections = false;   // screen-space reflections (a camera with them, opaque surfaces to start from)
    bool reflectionsThisFrame = false;  // with reflections: from this frame's lit colour (ReflectionSettings::Source)
    bool bloom = false;         // a camera with bloom
    bool fxaa = false;          // FXAA after tonemapping (tonemapping then writes a transient target)
    bool autoExposure = false;  // a camera with autoExposure: the frame's luminance histogram is metered
    bool taa = false;           // temporal anti-aliasing: a jittered projection resolved into a history
};

struct Frame {
    const RenderWorld& world;
    const RendererSettings& settings;
    PassContext& ctx;
    FrameSetup setup;
    std::uint32_t lightBits = 0;  // ForwardPass's light-kind variant bits of this frame
    float exposure = 1.0f;        // the pre-exposure shading multiplies radiance by (camera's, or automatic)
    mat4 projection{1.0f};        // the projection the frame rasterises with (the camera's, jittered with TAA)
};

// Blackboard entries.
struct SceneTargets {
    graph::TextureId hdr, depth, display;
};
struct LightLists {
    graph::BufferId froxels;   // written by light culling
    graph::BufferId surfaces;  // valid when the frame has surface lists
};
struct GBuffer {
    graph::TextureId baseColor, normal, material;
};
// Which pixels SDFs drew: the forward paths' root ids and normals, or the G-buffer's material and normal (the
// material's alpha is 1 on SDF pixels) when `inGBuffer`.
struct SdfSurfaces {
    graph::TextureId ids, normals;
    bool inGBuffer = false;
    std::vector<std::string> defines;  // what every SDF shader of the frame needs (SdfPass::defines(false))
};
// What the shadow volumes need to add the SDF casters' shadows (only when a shadow-casting SDF root exists).
struct SdfShadowCasting {
    std::vector<std::string> defines;
    vec4 march{0.0f};
};
struct ShadowMask {
    graph::TextureId mask;
};
// The forward paths' thin target reflection rays start from (depth prepass and SDF march with SSR_SURFACE):
// octahedral normal, roughness, 1 on surfaces. The deferred path's rays start from the G-buffer instead.
struct ReflectionSurfaces {
    graph::TextureId surface;
};
// What the opaque shading passes blend into their IBL specular (HAS_SSR): pre-exposed radiance, confidence.
struct Reflections {
    graph::TextureId texture;
};
// Reflections from this frame's colour: what opaque shading (SSR_SPLIT) leaves for the composite after it, per
// pixel the specular directional albedo and the environment's specular light it was shaded with (pre-exposed),
// RGBA16F each, zero where no opaque surface is. Colour attachments 1 and 2 after the HDR target.
struct ReflectionSplit {
    graph::TextureId specularAlbedo, environmentSpecular;
};
// Declares a shading pass's writes of the ReflectionSplit targets (creating them when `create`) and puts them.
void writeReflectionSplit(graph::FrameGraph& graph, graph::PassBuilder& b, int width, int height, bool create);

}  // namespace facet::render
