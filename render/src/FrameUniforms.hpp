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

}  // namespace facet::render
