#pragma once
// Renderer: turns a RenderWorld into an image in the context that is current when it is created (render never
// creates a context or a window). The frame is composed of the features the world needs (forward, forward+ or
// deferred geometry and lighting, light culling, shadow volumes, SDFs, sky, transparent surfaces) drawing into
// an RGBA16F HDR target with a 32-bit float reversed-Z depth buffer (with stencil when lights cast shadows),
// then tonemapping into an RGBA8 target holding sRGB-encoded display values (docs/architecture.md, "The frame
// as features").
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/core/JobSystem.hpp>
#include <facet/render/AutoExposure.hpp>
#include <facet/render/BloomSettings.hpp>
#include <facet/render/ClusterSettings.hpp>
#include <facet/render/IblSettings.hpp>
#include <facet/render/ReflectionSettings.hpp>
#include <facet/render/RenderWorld.hpp>
#include <facet/render/SdfSettings.hpp>
#include <facet/render/TaaSettings.hpp>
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
    // Hot reload: shader files are read from this directory (a checkout's render/shaders/) instead of the copies
    // embedded at build time, and reloadShaders() rebuilds them. Empty: the embedded copies only.
    std::filesystem::path shaderDirectory;
    DebugView debugView = DebugView::None;
    Tonemapper tonemapper = Tonemapper::AcesFitted;
    RenderPath path = RenderPath::Forward;
    ClusterSettings clusters;  // forward+
    // Forward paths: lay down opaque depth first, then shade each pixel once (EQUAL test). Pays when fragments
    // are expensive and overdraw is high (many lights); costs a second geometry pass otherwise (facet bench lights
    // --prepass measures both).
    bool depthPrepass = false;
    // Geometric specular anti-aliasing (Kaplanyan-Hill 2016): roughness widened by the normal's variation over
    // the pixel, so dense normal maps and small curved highlights do not sparkle. Off: the reference look.
    bool specularAntiAliasing = false;
    // Multiscatter energy compensation of the specular lobe (Fdez-Aguera 2019, Kulla-Conty 2017): rough metals
    // keep the energy single-scattering GGX loses (up to 69% for a white metal at roughness 1). Off: the
    // single-scattering BRDF alone, for measurements against it; costs nothing either way (a uniform).
    bool multiscatterCompensation = true;
    // GL timer queries per pass. Blocking: read back at the end of the frame (this frame's numbers, a stall;
    // the CLI and tests). Pipelined: read when ready, typically two frames later, without stalling (editor).
    enum class GpuTimings { Off, Pipelined, Blocking } gpuTimings = GpuTimings::Blocking;
    IblSettings ibl;             // image-based lighting bake quality (scenes with an Environment)
    SdfSettings sdf;             // sphere tracing of SDF shapes (scenes with SdfShape entities)
    // Stencil shadow volumes for lights with castsShadows (on: the scene decides; off: no shadow pass at all).
    bool shadows = true;
    // Stencil work of each shadowed light is confined to the screen rectangle its range can reach (off: whole
    // target; for measuring what the scissor saves).
    bool shadowScissor = true;
    // Point and spot volumes of lights with a range end just beyond it instead of at infinity (off: extruded to
    // infinity; for measuring the fill that truncation saves).
    bool truncateShadowVolumes = true;
    // Diagnostics (facet bench shadows): count the fragments each light's volumes rasterise (an occlusion query
    // over a second, untested draw of them). Costs that draw; off in normal rendering.
    bool measureShadowFill = false;
    // Depth of field from the camera's thin lens (RenderCamera::lensRadius, focusDistance; ecs::Camera's
    // depthOfField, aperture, sensor and focus): on, the camera decides; off, a pinhole frame and no pass. The
    // gather takes `dofSamples` points over a disk of the largest blur radius, `dofMaxRadius` of the image
    // height (circles of confusion beyond it are clamped). The cost is the sample count's, not the radius's; a
    // larger radius spreads the samples thinner over small circles (facet bench dof: 6% is at the knee of both
    // edge scenes at 64 samples, where 3% clamps their blur and 12% starves small circles at 8-16 samples).
    bool depthOfField = true;
    int dofSamples = 64;
    float dofMaxRadius = 0.06f;
    // Gather: the near and far fields above. Pyramid: the fast mode, a blur pyramid of the frame read at each
    // pixel's circle of confusion (no fields; facet bench dof measures what it gives up).
    enum class DepthOfFieldMode { Gather, Pyramid } dofMode = DepthOfFieldMode::Gather;
    // The gather at half resolution (colour averaged, depth the nearest of each 2x2), its near and far fields
    // blended over the sharp full-resolution frame by each pixel's own circle. facet bench dof: at 32 samples the
    // whole frame's error of the 64-sample full gather for a quarter of its time; off by default because edge
    // profiles, where the blur is seen, have 1.5-1.8x the error (DepthOfFieldAgainstReferenceTest).
    bool dofHalfResolution = false;
    // Screen-space reflections of a camera with screenSpaceReflections (off: none, and no SSR work at all).
    ReflectionSettings reflections;
    // Bloom of a camera with bloom > 0 (off: none, and no bloom work at all).
    BloomSettings bloom;
    // Automatic exposure of a camera with autoExposure (off: every camera keeps its physical exposure).
    AutoExposureSettings autoExposure;
    // Anti-aliasing: the camera's antiAliasing, or forced off, to FXAA or to TAA (facet render --aa none|fxaa|taa).
    enum class AntiAliasing { Camera, None, Fxaa, Taa } antiAliasing = AntiAliasing::Camera;
    TaaSettings taa;
    // Worker threads for CPU work that splits (shadow volume extraction); not owned; null: the calling thread.
    core::JobSystem* jobs = nullptr;
};

struct PassTiming {
    std::string name;
    double gpuMs = -1.0;  // < 0: not measured (timings off, not yet available, or a driver's unreliable first frame)
    double cpuMs = 0.0;   // CPU time recording the pass
};

// GPU memory the renderer holds, by owner (bytes).
struct GpuMemory {
    std::size_t targets = 0;      // persistent frame targets (HDR, depth, display)
    std::size_t transient = 0;    // frame graph pool
    std::size_t assets = 0;       // meshes and textures
    std::size_t environment = 0;  // IBL cube maps and the DFG table
    std::size_t lightLists = 0;   // forward+ cluster lists
    std::size_t shadows = 0;      // shadow mask and the frame's shadow volume vertices
    std::size_t sdf = 0;          // SDF node, program, root and material buffers
    std::size_t draws = 0;        // per-draw transform and material records, and the instance order of the batches
    std::size_t total() const { return targets + transient + assets + environment + lightLists + shadows + sdf + draws; }
};

// Stencil shadow volumes of one frame (zero when no light casts shadows).
struct ShadowStats {
    std::uint32_t shadowedLights = 0;  // lights that ran a stencil pass
    std::uint32_t skippedLights = 0;   // shadow-casting lights that needed none (range out of view, no caster)
    std::uint32_t volumes = 0;         // caster volumes drawn, over all lights
    std::uint32_t zFailVolumes = 0;    // of which counted z-fail (the near plane may be in them), with caps
    std::uint32_t culledVolumes = 0;   // casters of a light culled by its range or by the view
    std::size_t casterTriangles = 0;   // caster triangles extraction went through, summed over the volumes
    std::size_t volumeTriangles = 0;   // triangles drawn into stencil, caps included
    std::size_t capTriangles = 0;
    double extractionMs = 0.0;         // CPU: culling and silhouette extraction of every light
    double scissorFraction = 0.0;      // mean share of the target inside a shadowed light's scissor rectangle
    std::uint64_t volumeFragments = 0;  // with RendererSettings::measureShadowFill: fragments the volumes rasterised
};

struct FrameStats {
    double cpuMs = 0.0;  // CPU time spent in Renderer::render (submission)
    std::vector<PassTiming> passes;        // passes that ran, in order
    std::vector<std::string> culledPasses;  // declared but culled (their outputs were not needed)
    GpuMemory memory;
    std::size_t drawCount = 0;
    // CPU time of the passes that draw meshes, split: Facet's own work (sorting, batching, per-draw records and
    // uploads, state) and the time inside the mesh draw calls (a GPU driver's per-call cost; a software
    // rasteriser such as llvmpipe also shades vertices there).
    double meshSubmitMs = 0.0, meshDrawCallMs = 0.0;
    std::size_t drawBatches = 0;  // mesh draw calls (instanced batches) over the passes that draw meshes: prepass, opaque or G-buffer, blended
    std::size_t lightCount = 0;
    float exposure = 1.0f;  // the pre-exposure the frame was shaded with (the camera's, or automatic exposure's)
    std::size_t shaderVariants = 0;  // compiled so far
    double environmentBakeMs = 0.0;  // > 0 on frames that (re)baked image-based lighting (or loaded it)
    bool environmentFromCache = false;  // that frame loaded the bake from the disk cache
    // The environment's diffuse light: true when shading reads the irradiance cube (the SH were off by more
    // than IblSettings::shMaxError), and that SH error (mean relative, against the cube); 0 without environment.
    bool environmentIrradianceCube = false;
    float environmentShError = 0.0f;
    // Clustered light culling (zero on the forward path). With blocking GPU timings these are this frame's;
    // otherwise the previous frame's.
    std::uint32_t clusters = 0;
    std::uint32_t clusterEntries = 0;          // light entries listed over all clusters
    std::uint32_t clusterDroppedEntries = 0;   // entries past a cluster's capacity (lights missing there)
    std::uint32_t clustersOverflowing = 0;
    // Surface light lists (ClusterSettings::surfaceTileSize; zero when the frame had none), same timing.
    std::uint32_t surfaceTiles = 0;
    std::uint32_t surfaceEntries = 0;
    std::uint32_t surfaceFallbackTiles = 0;  // tiles with more candidate lights than the culling holds (or past the
                                             // pool, which then grows): shaded from their froxel lists, nothing lost
    ShadowStats shadows;
};

// Light evaluations per covered pixel of the last frame (facet bench lights): how many lights the path's shader
// looped over, against the exact count (lights whose range, and cone, contain the pixel's surface point).
struct LightEvaluationStats {
    double evaluatedPerPixel = 0.0;
    double exactPerPixel = 0.0;
    std::size_t pixels = 0;  // pixels with geometry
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
    // The last frame's depth buffer, top row first: reversed-Z (near / view distance; 0 where nothing was drawn).
    std::vector<float> readDepth() const;

    // Copies the last frame's display image to the default framebuffer (window presentation).
    void presentToDefaultFramebuffer() const;
    // The GL name of the last frame's display image (RGBA8 holding sRGB-encoded values, bottom row first), for a
    // UI that shows the frame in a panel; valid until the next resize.
    std::uint32_t displayTexture() const;

    // Rebuilds every shader variant compiled so far from RendererSettings::shaderDirectory (ShaderLibrary.hpp):
    // how many were rebuilt, or the first compile error, those that failed keeping their last good program.
    core::Expected<std::size_t> reloadShaders();

    // Tests' and benchmarks' read-backs of internal state: RendererDiagnostics.hpp.
private:
    friend struct RendererDiagnosticsAccess;
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace facet::render
