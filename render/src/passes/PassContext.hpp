#pragma once
// What every pass gets: the shader library, GPU assets, the frame's targets and per-frame buffers.
#include <facet/content/AssetCache.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/ShaderLibrary.hpp>
#include <facet/render/internal/GpuAssets.hpp>

#include "../RenderTargets.hpp"

namespace facet::render {

struct PassContext {
    ShaderLibrary& shaders;
    GpuAssets& gpu;
    const content::AssetCache& assets;
    RenderTargets& targets;
    DebugView debugView;
    Tonemapper tonemapper = Tonemapper::AcesFitted;
    bool clustered = false;  // forward+ light lists are bound (include/clusters.glsl)
    bool environment = false;           // IBL inputs are bound (EnvironmentData, cube maps): shade with them
    bool specularAntiAliasing = false;  // SPECULAR_AA variants
    bool shadowMask = false;            // the stencil shadow mask is bound: opaque shading reads it (HAS_SHADOW_MASK)
    bool sdfShadows = false;            // and the SDF shadow visibility (HAS_SDF_SHADOWS)
    bool irradianceCube = false;        // with environment: diffuse IBL from the irradiance cube (HAS_IRRADIANCE_CUBE)
    bool surfaceLists = false;          // with clustered: opaque shading reads the surface light lists (SURFACE_LISTS)
    bool reflections = false;           // opaque shading blends the screen-space reflections in (HAS_SSR); forward
                                        // paths' prepass and SDF march write the rays' start (SSR_SURFACE)
    bool reflectionsThisFrame = false;  // with reflections: traced after shading from this frame's colour, so
                                        // shading writes the composite's inputs instead (SSR_SPLIT, ReflectionSplit)
};

}  // namespace facet::render
