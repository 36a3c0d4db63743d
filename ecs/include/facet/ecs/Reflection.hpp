#pragma once
// Component reflection: each component type is described once (its name, its fields with type, unit and range
// hints, its default), and that single description drives the JSON scene format, the editor's inspector and
// (later) the glTF mapping. Adding a component is one reflect<T>() block:
//
//   ecs::reflect<Health>("Health", "Hit points")
//       .field("hp", &Health::hp, {.min = 0, .max = 1000, .unit = "points"});
//
// The engine's own components are described in ecs/src/EngineComponents.cpp and registered on first use of the
// reflection tables. Registration is not thread-safe: do it at start-up, before loading scenes.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <facet/core/AssetHandles.hpp>
#include <facet/core/Math.hpp>
#include <facet/ecs/ComponentType.hpp>
#include <facet/ecs/TextureTransform.hpp>

namespace facet::ecs {

enum class FieldKind { Float, Bool, Int, Vec3, Vec4, Quat, Enum, String, Mesh, Texture, TextureTransform };

struct FieldHints {
    float min = -std::numeric_limits<float>::max();  // valid range (inclusive) for numbers and vector components
    float max = std::numeric_limits<float>::max();
    const char* unit = "";  // "m", "rad", "cd", "lux", "s", ... for display
    bool color = false;     // a linear RGB(A) colour (editor: colour picker)
    bool angle = false;     // radians (editor: degrees)
    bool srgb = false;      // textures: colour data, sampled as sRGB
};

struct FieldInfo {
    std::string name;
    FieldKind kind = FieldKind::Float;
    std::size_t offset = 0;
    FieldHints hints;
    std::vector<std::string> enumNames;  // FieldKind::Enum: value i is named enumNames[i]
};

struct ComponentInfo {
    std::string name;
    std::string description;
    ComponentId id = 0;
    bool serialized = true;  // false: runtime-only (derived state, bookkeeping)
    std::vector<FieldInfo> fields;
};

namespace detail {
ComponentInfo& addReflected(ComponentInfo info);
template <class F>
constexpr FieldKind fieldKindOf() {
    if constexpr (std::is_same_v<F, float>) return FieldKind::Float;
    else if constexpr (std::is_same_v<F, bool>) return FieldKind::Bool;
    else if constexpr (std::is_same_v<F, int> || std::is_same_v<F, std::uint32_t>) return FieldKind::Int;
    else if constexpr (std::is_same_v<F, vec3>) return FieldKind::Vec3;
    else if constexpr (std::is_same_v<F, vec4>) return FieldKind::Vec4;
    else if constexpr (std::is_same_v<F, quat>) return FieldKind::Quat;
    else if constexpr (std::is_same_v<F, std::string>) return FieldKind::String;
    else if constexpr (std::is_same_v<F, MeshHandle>) return FieldKind::Mesh;
    else if constexpr (std::is_same_v<F, TextureHandle>) return FieldKind::Texture;
    else if constexpr (std::is_same_v<F, TextureTransform>) return FieldKind::TextureTransform;
    else static_assert(sizeof(F) == 0, "unsupported field type: enums need their value names");
}
}  // namespace detail

template <class T>
class ComponentBuilder {
public:
    explicit ComponentBuilder(ComponentInfo& info) : info_(info) {}

    template <class F>
    ComponentBuilder& field(std::string name, F T::*member, FieldHints hints = {}) {
        static_assert(!std::is_enum_v<F>, "give enum fields their value names: field(name, &T::f, {\"a\", \"b\"})");
        info_.fields.push_back({std::move(name), detail::fieldKindOf<F>(), offsetOf(member), hints, {}});
        return *this;
    }
    template <class E>
        requires std::is_enum_v<E>
    ComponentBuilder& field(std::string name, E T::*member, std::vector<std::string> valueNames, FieldHints hints = {}) {
        static_assert(sizeof(E) == sizeof(int), "enum fields are stored as int");
        info_.fields.push_back({std::move(name), FieldKind::Enum, offsetOf(member), hints, std::move(valueNames)});
        return *this;
    }
    ComponentBuilder& runtimeOnly() {
        info_.serialized = false;
        return *this;
    }

private:
    template <class F>
    static std::size_t offsetOf(F T::*member) {
        static const T probe{};  // a real object, so taking a member's address is well defined
        return std::size_t(reinterpret_cast<const unsigned char*>(&(probe.*member)) -
                           reinterpret_cast<const unsigned char*>(&probe));
    }
    ComponentInfo& info_;
};

// Describes component T (re-describing a type replaces its description).
template <class T>
ComponentBuilder<T> reflect(std::string name, std::string description = {}) {
    static_assert(std::is_default_constructible_v<T> && std::is_copy_constructible_v<T>,
                  "reflected components need a default and a copy constructor");
    ComponentInfo info;
    info.name = std::move(name);
    info.description = std::move(description);
    info.id = componentId<T>();
    return ComponentBuilder<T>(detail::addReflected(std::move(info)));
}

// Every described component, in registration order (the engine's first).
const std::vector<ComponentInfo>& reflectedComponents();
const ComponentInfo* findReflected(std::string_view name);
const ComponentInfo* findReflected(ComponentId id);

// Field access on a component value of the field's component type.
template <class F>
F& fieldRef(void* component, const FieldInfo& f) {
    return *reinterpret_cast<F*>(static_cast<unsigned char*>(component) + f.offset);
}
template <class F>
const F& fieldRef(const void* component, const FieldInfo& f) {
    return *reinterpret_cast<const F*>(static_cast<const unsigned char*>(component) + f.offset);
}

}  // namespace facet::ecs

namespace facet::ecs {

// Calls visit(value) with the field as its C++ type (float, bool, int, vec3, vec4, quat, std::string, MeshHandle,
// TextureHandle, TextureTransform; enums as int): the one switch over field kinds that readers, writers and widgets share.
template <class Component, class V>
decltype(auto) visitField(const FieldInfo& f, Component* component, V&& visit) {
    switch (f.kind) {
        case FieldKind::Float: return visit(fieldRef<float>(component, f));
        case FieldKind::Bool: return visit(fieldRef<bool>(component, f));
        case FieldKind::Int:
        case FieldKind::Enum: return visit(fieldRef<int>(component, f));
        case FieldKind::Vec3: return visit(fieldRef<vec3>(component, f));
        case FieldKind::Vec4: return visit(fieldRef<vec4>(component, f));
        case FieldKind::Quat: return visit(fieldRef<quat>(component, f));
        case FieldKind::String: return visit(fieldRef<std::string>(component, f));
        case FieldKind::Mesh: return visit(fieldRef<MeshHandle>(component, f));
        case FieldKind::Texture: return visit(fieldRef<TextureHandle>(component, f));
        case FieldKind::TextureTransform: return visit(fieldRef<TextureTransform>(component, f));
    }
    return visit(fieldRef<float>(component, f));  // unreachable for valid kinds
}

}  // namespace facet::ecs
