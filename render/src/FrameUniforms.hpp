#pragma once
// CPU mirror of the std140 FrameData block in render/shaders/include/frame.glsl.
#include <cstdint>

#include <facet/core/Math.hpp>

namespace facet::render {

struct FrameUniforms {
    mat4 view;
    mat4 projection;
    mat4 viewProjection;
    vec4 cameraPositionExposure;  // xyz position, w exposure
    glm::uvec4 counts;            // x light count, y shading flags (kShading*)
};
static_assert(sizeof(FrameUniforms) == 3 * 64 + 16 + 16);

inline constexpr std::uint32_t kShadingNoMultiscatter = 1u;  // frame.glsl's SHADING_NO_MULTISCATTER

// CPU mirror of the std140 EnvironmentData block in render/shaders/include/environment.glsl.
struct EnvironmentUniforms {
    vec4 sh[9];
    vec4 params;  // intensity, cos(rotation), sin(rotation), max specular lod
};
static_assert(sizeof(EnvironmentUniforms) == 10 * 16);

// Binding points shared with the shaders.
inline constexpr std::uint32_t kFrameUniformBinding = 0;
inline constexpr std::uint32_t kEnvironmentUniformBinding = 1;
// Texture units with a fixed meaning in every pass (material maps use 0-4).
inline constexpr std::uint32_t kSpecularEnvironmentUnit = 5;
inline constexpr std::uint32_t kSourceEnvironmentUnit = 6;
inline constexpr std::uint32_t kDfgUnit = 7;
inline constexpr std::uint32_t kIrradianceEnvironmentUnit = 15;  // only bound when the bake kept the cube
inline constexpr std::uint32_t kSceneDepthUnit = 11;  // scene depth, for passes that rebuild positions from it
inline constexpr std::uint32_t kLightStorageBinding = 0;
// Material maps (include/material.glsl).
inline constexpr std::uint32_t kBaseColorMapUnit = 0, kMetallicRoughnessMapUnit = 1, kNormalMapUnit = 2, kOcclusionMapUnit = 3,
                               kEmissiveMapUnit = 4;
// The tonemap pass's HDR input (tonemap.frag).
inline constexpr std::uint32_t kTonemapInputUnit = 0;
// The deferred lighting pass's G-buffer (deferred_lighting.frag); depth is kSceneDepthUnit.
inline constexpr std::uint32_t kGBufferBaseColorUnit = 8, kGBufferNormalUnit = 9, kGBufferMaterialUnit = 10;
// Which pixels SDFs drew, for SDF shading and SDF shadow rays (sdf_shade.frag, sdf_shadow.frag): the forward
// paths' root ids and normals, or on the deferred path the G-buffer's material (alpha 1 on SDF pixels) and
// normal at their G-buffer units.
inline constexpr std::uint32_t kSdfIdUnit = 13, kSdfNormalUnit = 9;
inline constexpr std::uint32_t kSdfGBufferIdUnit = kGBufferMaterialUnit;
static_assert(kSdfNormalUnit == kGBufferNormalUnit, "sdf_shadow.frag reads normals at one unit on every path");

}  // namespace facet::render
