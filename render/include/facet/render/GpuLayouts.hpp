#pragma once
// GPU data layouts and binding points, declared once. Every struct the shaders read from a uniform or storage
// buffer is listed here as fields of vec4, uvec4 and mat4 only, so that its C++ layout, std140 and std430 are
// the same bytes (checked below); every binding point and texture unit is a name in one table. The shaders get
// both as generated GLSL: `#include "layouts.glsl"` (ShaderLibrary; render/src/GpuLayouts.cpp writes it), so a
// field or binding changes in this file alone.
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include <facet/core/Math.hpp>

namespace facet::render {

// ---- Binding points -------------------------------------------------------------------------------------------
// X(Name, index). GLSL sees each as a macro: UBO_NAME, SSBO_NAME, UNIT_NAME (CamelCase to UPPER_SNAKE). Indices
// may repeat where two passes never bind both (a unit's meaning is fixed per pass, not per frame).
#define FACET_UNIFORM_BLOCKS(X) \
    X(Frame, 0)                 \
    X(Environment, 1)           \
    X(Clusters, 2)

#define FACET_STORAGE_BUFFERS(X) \
    X(Lights, 0)                 \
    X(ClusterRanges, 1)          \
    X(ClusterIndices, 2)         \
    X(GlobalLights, 3)           \
    X(RangedLights, 4)           \
    X(ClusterStats, 5)           \
    X(SdfNodes, 6)               \
    X(SdfProgram, 7)             \
    X(SdfRoots, 8)               \
    X(SdfMaterials, 9)           \
    X(SurfaceRanges, 10)         \
    X(SurfaceIndices, 11)        \
    X(SurfaceStats, 12)          \
    X(Draws, 13)                 \
    X(DrawOrder, 14)             \
    X(Materials, 15)             \
    X(ExposureHistogram, 16)     \
    X(ComputeInput, 0)           \
    X(ComputeOutput, 1)

#define FACET_TEXTURE_UNITS(X)     \
    X(BaseColorMap, 0)             \
    X(MetallicRoughnessMap, 1)     \
    X(NormalMap, 2)                \
    X(OcclusionMap, 3)             \
    X(EmissiveMap, 4)              \
    X(SpecularEnvironment, 5)      \
    X(SourceEnvironment, 6)        \
    X(Dfg, 7)                      \
    X(GBufferBaseColor, 8)         \
    X(GBufferNormal, 9)            \
    X(GBufferMaterial, 10)         \
    X(SceneDepth, 11)              \
    X(ShadowMask, 12)              \
    X(SdfIds, 13)                  \
    X(SdfShadows, 14)              \
    X(IrradianceEnvironment, 15)   \
    X(Reflections, 16)             \
    X(TonemapInput, 0)             \
    X(DofColor, 0)                 \
    X(DofNear, 1)                  \
    X(DofFar, 2)                   \
    X(DofHalfDepth, 3)             \
    X(SsrHiZ, 0)                   \
    X(SsrSurface, 1)               \
    X(SsrHistory, 2)               \
    X(SsrTraced, 2)                \
    X(SsrSpecularAlbedo, 0)        \
    X(SsrEnvironmentSpecular, 1)   \
    X(PyramidFiner, 0)             \
    X(BloomSource, 0)              \
    X(BloomCoarser, 1)             \
    X(PyramidOutput, 1)            \
    X(SdfNormals, 9)               \
    X(SdfGBufferIds, 10)           \
    X(ExposureHdr, 0)              \
    X(TaaCurrent, 0)               \
    X(TaaMotion, 1)                \
    X(TaaHistory, 2)               \
    X(TaaHistoryDepth, 3)          \
    X(BakeSource, 0)               \
    X(BakeOutput, 0)

#define FACET_BINDING_ENUM(name, index) name = index,
namespace ubo {
enum : std::uint32_t { FACET_UNIFORM_BLOCKS(FACET_BINDING_ENUM) };
}
namespace ssbo {
enum : std::uint32_t { FACET_STORAGE_BUFFERS(FACET_BINDING_ENUM) };
}
namespace unit {
enum : std::uint32_t { FACET_TEXTURE_UNITS(FACET_BINDING_ENUM) };
}
#undef FACET_BINDING_ENUM
// SDF shading and SDF shadow rays read the SDF pixels' normals at one unit on every path: the forward paths'
// SDF normal target, or the G-buffer's normals; on the deferred path the G-buffer material (alpha 1 on SDF
// pixels) stands in for the ids.
static_assert(unit::SdfNormals == unit::GBufferNormal && unit::SdfGBufferIds == unit::GBufferMaterial);

// ---- Constants shared with the shaders ------------------------------------------------------------------------
// X(Name, value): GLSL `const uint NAME = value u;`. Light kinds (GpuLight::directionType.w, as LightKind), falloff
// modes (GpuLight::spotFalloff.z), shading flags (FrameUniforms::counts.y), SDF opcodes (SdfScene::program).
#define FACET_GPU_CONSTANTS(X)   \
    X(LightPoint, 0)             \
    X(LightSpot, 1)              \
    X(LightDirectional, 2)       \
    X(FalloffInverseSquare, 0)   \
    X(FalloffClq, 1)             \
    X(ShadingNoMultiscatter, 1)  \
    X(SdfLeaf, 0)                \
    X(SdfCombine, 1)             \
    X(SdfPushPoint, 2)           \
    X(SdfPopPoint, 3)            \
    X(SdfOperationBase, 16)

namespace gpu {
#define FACET_CONSTANT_ENUM(name, value) name = value,
enum : std::uint32_t { FACET_GPU_CONSTANTS(FACET_CONSTANT_ENUM) };
#undef FACET_CONSTANT_ENUM
}  // namespace gpu

// ---- Structs --------------------------------------------------------------------------------------------------
// F(type, name, extent, init): extent is empty or an array size in brackets; init the C++ default (empty: zero).
// The GLSL struct has the same name and fields in the same order.
namespace layout {
using facet::mat4;
using facet::vec4;
using glm::uvec4;
template <class T>
inline constexpr bool kVec4Aligned = std::is_same_v<T, vec4> || std::is_same_v<T, uvec4> || std::is_same_v<T, mat4>;
inline const vec4 kUnitMetallicRoughness{1.0f, 1.0f, 0.0f, 0.0f};
}  // namespace layout

// A light (lights[], SSBO Lights): render-space position and range (0: unlimited); unit direction of travel and
// type (LIGHT_POINT, LIGHT_SPOT, LIGHT_DIRECTIONAL); linear colour * intensity (cd, or lux for directional) and
// 1 + its shadow mask slot (0: unshadowed); spot cone scale, cone offset and falloff mode (FALLOFF_*); the
// constant, linear and quadratic coefficients of FALLOFF_CLQ.
#define FACET_GPU_LIGHT(F)     \
    F(vec4, positionRange, , )   \
    F(vec4, directionType, , )   \
    F(vec4, colorIntensity, , )  \
    F(vec4, spotFalloff, , )     \
    F(vec4, attenuation, , )

// A mesh draw (draws[], SSBO Draws; the vertex stage finds its draw as draws[drawOrder[uDrawBase +
// gl_InstanceID]]): object -> render space; the normal matrix's columns (xyz; w of the first: the determinant's
// sign, -1 for mirrored transforms, which flips the bitangent); x: its material (materials[]).
#define FACET_GPU_DRAW(F) \
    F(mat4, model, , )      \
    F(vec4, normal0, , )    \
    F(vec4, normal1, , )    \
    F(vec4, normal2, , )    \
    F(uvec4, info, , )

// A mesh material (materials[], SSBO Materials): linear base colour and alpha; emission in nits (rgb) and the
// alpha cutoff (w); metallic, perceptual roughness, normal scale, occlusion strength.
#define FACET_GPU_MATERIAL(F) \
    F(vec4, baseColor, , )      \
    F(vec4, emissiveCutoff, , ) \
    F(vec4, params, , )

// SDF programs (RenderWorld.hpp SdfScene documents the fields): node, root and material records.
#define FACET_GPU_SDF_NODE(F) \
    F(mat4, toLocal, , 1.0f)        \
    F(mat4, toRender, , 1.0f)       \
    F(vec4, params, , )         \
    F(vec4, repeat, , 1.0f)         \
    F(uvec4, info, , )
#define FACET_GPU_SDF_ROOT(F) \
    F(vec4, boundsMin, , )      \
    F(vec4, boundsMax, , )      \
    F(uvec4, program, , )
#define FACET_GPU_SDF_MATERIAL(F)      \
    F(vec4, baseColor, , 1.0f)         \
    F(vec4, emissive, , )              \
    F(vec4, params, , layout::kUnitMetallicRoughness)

// Uniform blocks (std140), declared in GLSL with members named u + the field's name capitalised
// (FrameUniforms::viewProjection is uViewProjection).
// Frame: the camera (view is a rotation: render space is camera-relative); camera position (render space) and
// exposure (1 / (1.2 * 2^EV100)); x: light count, y: shading flags (SHADING_*), z: the screen-space reflections'
// resolution shift (0 full, 1 half: shading reads texel fragCoord >> z).
#define FACET_FRAME_UNIFORMS(F)         \
    F(mat4, view, , )                     \
    F(mat4, projection, , )               \
    F(mat4, viewProjection, , )           \
    F(vec4, cameraPositionExposure, , )   \
    F(uvec4, counts, , )
// Environment: irradiance SH (rgb, environment units); x intensity (nits per unit), y and z cos and sin of the
// rotation about +Y, w the specular cube's max lod.
#define FACET_ENVIRONMENT_UNIFORMS(F) \
    F(vec4, sh, [9], )                  \
    F(vec4, environmentParams, , )
// Clusters (render/src/clusters/): tiles x, tiles y, slices, list capacity per cluster; near, far,
// slices / log(far / near), tile size in pixels; global light count, ranged light count, index pool capacity;
// surface light lists: tiles per row, tile size (0: none).
#define FACET_CLUSTER_UNIFORMS(F) \
    F(uvec4, clusterGrid, , )       \
    F(vec4, clusterParams, , )      \
    F(uvec4, clusterLights, , )     \
    F(uvec4, surfaceTiles, , )

#define FACET_LAYOUT_FIELD(type, name, extent, init) layout::type name extent{init};
#define FACET_LAYOUT_CHECK(type, name, extent, init) static_assert(layout::kVec4Aligned<layout::type>);
#define FACET_GPU_STRUCT(Name, FIELDS, bytes) \
    struct Name {                             \
        FIELDS(FACET_LAYOUT_FIELD)            \
    };                                        \
    FIELDS(FACET_LAYOUT_CHECK)                \
    static_assert(sizeof(Name) == (bytes) && alignof(Name) <= 16 && std::is_trivially_copyable_v<Name>, \
                  #Name " is not laid out as its GLSL twin");

FACET_GPU_STRUCT(GpuLight, FACET_GPU_LIGHT, 80)
FACET_GPU_STRUCT(GpuDraw, FACET_GPU_DRAW, 128)
FACET_GPU_STRUCT(GpuMaterial, FACET_GPU_MATERIAL, 48)
FACET_GPU_STRUCT(GpuSdfNode, FACET_GPU_SDF_NODE, 176)
FACET_GPU_STRUCT(GpuSdfRoot, FACET_GPU_SDF_ROOT, 48)
FACET_GPU_STRUCT(GpuSdfMaterial, FACET_GPU_SDF_MATERIAL, 48)
FACET_GPU_STRUCT(FrameUniforms, FACET_FRAME_UNIFORMS, 224)
FACET_GPU_STRUCT(EnvironmentUniforms, FACET_ENVIRONMENT_UNIFORMS, 160)
FACET_GPU_STRUCT(ClusterUniforms, FACET_CLUSTER_UNIFORMS, 64)

// The GLSL of this file (render/src/GpuLayouts.cpp): binding macros, struct declarations and the uniform blocks
// (FrameData, EnvironmentData, ClusterData at UBO_FRAME, UBO_ENVIRONMENT, UBO_CLUSTERS).
const std::string& gpuLayoutsGlsl();

}  // namespace facet::render
