#pragma once
// One list of every serialised field per component: name, reference and valid range. The scene reader and writer
// both walk these lists, so a field is declared once. (The ECS issue replaces this with general reflection.)
#include <array>
#include <limits>
#include <string_view>
#include <tuple>

#include <facet/content/AssetCache.hpp>
#include <facet/ecs/Components.hpp>

namespace facet::content::fields {

struct Range {
    float min = -std::numeric_limits<float>::max();
    float max = std::numeric_limits<float>::max();
};
inline constexpr Range kAny{};
inline constexpr Range kUnit{0.0f, 1.0f};
inline constexpr Range kNonNegative{0.0f, std::numeric_limits<float>::max()};

template <class E>
struct EnumNames;  // specialised below: static constexpr std::array<std::string_view, N> names

template <>
struct EnumNames<ecs::LightType> {
    static constexpr std::array<std::string_view, 3> names{"point", "spot", "directional"};
};
template <>
struct EnumNames<ecs::LightFalloff> {
    static constexpr std::array<std::string_view, 2> names{"inverse_square", "constant_linear_quadratic"};
};
template <>
struct EnumNames<ecs::AlphaMode> {
    static constexpr std::array<std::string_view, 3> names{"opaque", "mask", "blend"};
};

struct MeshRef {
    ecs::MeshHandle& handle;
};
struct TextureRef {
    ecs::TextureHandle& handle;
    ColorSpace colorSpace;
};

// The components the scene format knows, in the order they are written.
using SceneComponents = std::tuple<ecs::Transform, ecs::Camera, ecs::Light, ecs::Material, ecs::MeshRenderer>;

template <class T>
constexpr std::string_view componentName();
template <> constexpr std::string_view componentName<ecs::Transform>() { return "Transform"; }
template <> constexpr std::string_view componentName<ecs::Camera>() { return "Camera"; }
template <> constexpr std::string_view componentName<ecs::Light>() { return "Light"; }
template <> constexpr std::string_view componentName<ecs::Material>() { return "Material"; }
template <> constexpr std::string_view componentName<ecs::MeshRenderer>() { return "MeshRenderer"; }

constexpr float kDegree = 0.017453292f;

template <class V>
void describe(V& v, ecs::Transform& c) {
    v("translation", c.translation, kAny);
    v("rotation", c.rotation, kAny);
    v("scale", c.scale, kAny);
}

template <class V>
void describe(V& v, ecs::Camera& c) {
    v("verticalFov", c.verticalFov, Range{0.01f * kDegree, 179.0f * kDegree});
    v("nearPlane", c.nearPlane, Range{1e-6f, 1e6f});
    v("aperture", c.aperture, Range{0.5f, 128.0f});
    v("shutter", c.shutter, Range{1e-6f, 3600.0f});
    v("iso", c.iso, Range{1.0f, 1e6f});
}

template <class V>
void describe(V& v, ecs::Light& c) {
    v("type", c.type);
    v("color", c.color, kNonNegative);
    v("intensity", c.intensity, kNonNegative);
    v("range", c.range, kNonNegative);
    v("innerConeAngle", c.innerConeAngle, Range{0.0f, 90.0f * kDegree});
    v("outerConeAngle", c.outerConeAngle, Range{0.0f, 90.0f * kDegree});
    v("castsShadows", c.castsShadows);
    v("falloff", c.falloff);
    v("attenuation", c.attenuation, kNonNegative);
}

template <class V>
void describe(V& v, ecs::Material& c) {
    v("baseColorFactor", c.baseColorFactor, kNonNegative);
    v("metallic", c.metallic, kUnit);
    v("roughness", c.roughness, kUnit);
    v("emissive", c.emissive, kNonNegative);
    v("emissiveStrength", c.emissiveStrength, kNonNegative);
    v("baseColorTexture", TextureRef{c.baseColorTexture, ColorSpace::Srgb});
    v("metallicRoughnessTexture", TextureRef{c.metallicRoughnessTexture, ColorSpace::Linear});
    v("normalTexture", TextureRef{c.normalTexture, ColorSpace::Linear});
    v("normalScale", c.normalScale, kAny);
    v("occlusionTexture", TextureRef{c.occlusionTexture, ColorSpace::Linear});
    v("occlusionStrength", c.occlusionStrength, kUnit);
    v("emissiveTexture", TextureRef{c.emissiveTexture, ColorSpace::Srgb});
    v("alphaMode", c.alphaMode);
    v("alphaCutoff", c.alphaCutoff, kUnit);
    v("doubleSided", c.doubleSided);
}

template <class V>
void describe(V& v, ecs::MeshRenderer& c) {
    v("mesh", MeshRef{c.mesh});
}

}  // namespace facet::content::fields
