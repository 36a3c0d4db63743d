#pragma once
// The engine's component vocabulary: plain structs with defaults and public fields. Behaviour lives in systems.
// Units: metres, radians, seconds; light intensity as KHR_lights_punctual (candela for point and spot lights,
// lux for directional lights); colours are linear RGB. Conventions: right-handed, +Y up, -Z forward (glTF).
#include <cstdint>
#include <string>

#include <facet/core/AssetHandles.hpp>
#include <facet/core/Math.hpp>
#include <facet/ecs/ComponentType.hpp>
#include <facet/ecs/Entity.hpp>
#include <facet/ecs/TextureTransform.hpp>

namespace facet::ecs {

using facet::MeshHandle;     // owned by content::AssetCache
using facet::TextureHandle;  // owned by content::AssetCache

struct Name {
    std::string value;
    friend bool operator==(const Name&, const Name&) = default;
};

// Local transform relative to the parent (or the world for roots). World = T * R * S.
struct Transform {
    vec3 translation{0.0f};
    quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit quaternion (w, x, y, z)
    vec3 scale{1.0f};
    friend bool operator==(const Transform&, const Transform&) = default;
};

// Renders the entity between its last two fixed-step poses instead of at the last one: with fixed steps at
// 60 Hz and frames at 144 Hz a moving entity would otherwise stand still for one frame in two or three. The
// engine keeps the fields (runtime/src/TransformInterpolation.cpp); a scene only adds the component. Frame
// systems see the shown (blended) pose; a frame system that writes Transform moves the entity there without
// a blend (a teleport), so movement belongs in fixed systems.
struct InterpolateTransform {
    Transform previous, current, shown;  // the two fixed-step poses, and the blend written into Transform
    bool primed = false;                 // previous/current hold poses (false: the entity is new)
    bool blended = false;                // Transform holds `shown`, to be put back before the next step
    friend bool operator==(const InterpolateTransform&, const InterpolateTransform&) = default;
};

// Hierarchy links, maintained by the functions in Hierarchy.hpp (setParent, destroyRecursive): do not edit
// the fields directly. Children form a doubly linked sibling list, so reparenting is O(1).
struct Hierarchy {
    Entity parent;
    Entity firstChild;
    Entity prevSibling;
    Entity nextSibling;
    std::uint32_t childCount = 0;
    friend bool operator==(const Hierarchy&, const Hierarchy&) = default;
};

// Derived by updateWorldTransforms(); never serialized.
struct WorldTransform {
    mat4 matrix{1.0f};
    friend bool operator==(const WorldTransform&, const WorldTransform&) = default;
};

// Anti-aliasing of a camera's frame: none, FXAA on the tonemapped image (render/shaders/fxaa.frag), or TAA
// (temporal: a jittered projection accumulated over frames, render/shaders/taa/).
enum class AntiAliasing { None, Fxaa, Taa };

// Perspective camera looking down its local -Z with an infinite far plane (reversed-Z depth).
// Exposure follows the physical camera: EV100 = log2(N^2 / t * 100 / S) (Lagarde & de Rousiers 2014, sec. 5.1).
// The lens is a thin lens: focal length f = (sensorHeight / 2) / tan(verticalFov / 2), aperture diameter f / N,
// focused at focusDistance; depthOfField turns its blur on (off: a pinhole, everything sharp).
// screenSpaceReflections adds the reflections of what the camera sees to the environment's specular light.
struct Camera {
    float verticalFov = 0.8726646f;  // radians (50 degrees)
    float nearPlane = 0.05f;         // metres, > 0
    float aperture = 2.8f;           // f-number N
    float shutter = 1.0f / 60.0f;    // seconds t
    float iso = 800.0f;              // sensitivity S
    float sensorHeight = 0.024f;     // metres (24 mm: full frame)
    float focusDistance = 10.0f;     // metres from the lens to the plane in focus
    bool depthOfField = false;
    bool screenSpaceReflections = false;
    // The lens's glare: the share of the frame's radiance spread into bloom, in [0, 1] (0: none), shaped as the
    // eye's glare spread (render::BloomSettings::spread). A clean lens scatters a few percent; 0.04 is a
    // physically plausible choice (Jimenez 2014's composite weight); the eye itself scatters 0.2 over a 1280x720,
    // 50-degree frame (render::eyeGlareWeights' share).
    float bloom = 0.0f;
    AntiAliasing antiAliasing = AntiAliasing::None;
    // Automatic exposure (render/AutoExposure.hpp): meter the frame's luminance histogram instead of using
    // aperture, shutter and ISO for the exposure (they still set the depth of field). The exposure compensation
    // (EV, + brighter) shifts either exposure. Adaptation: EV per second towards a brighter scene and towards a
    // darker one (the eye adapts to light faster than to dark; 0: at once). Metering ignores the darkest meteringLow and the
    // brightest 1 - meteringHigh of the pixels; centreWeighted counts the middle of the frame 4x, a ring 2x.
    bool autoExposure = false;
    float exposureCompensation = 0.0f;
    float adaptationToBright = 3.0f;
    float adaptationToDark = 1.0f;
    float meteringLow = 0.1f;
    float meteringHigh = 0.9f;
    bool centreWeighted = false;
    friend bool operator==(const Camera&, const Camera&) = default;
};

enum class LightType { Point, Spot, Directional };
enum class LightFalloff {
    InverseSquare,           // I / d^2 times a smooth window reaching 0 at `range` (KHR_lights_punctual)
    ConstantLinearQuadratic  // I / (c + l d + q d^2), the classic OpenGL model, for artistic control
};

struct Light {
    LightType type = LightType::Point;
    vec3 color{1.0f};                 // linear RGB
    float intensity = 100.0f;         // candela (point, spot) or lux (directional)
    float range = 0.0f;               // metres; 0 means unlimited
    float innerConeAngle = 0.0f;      // radians, spot only; 0 <= inner < outer
    float outerConeAngle = 0.7853982f;  // radians, spot only; <= pi/2
    bool castsShadows = true;
    LightFalloff falloff = LightFalloff::InverseSquare;
    vec3 attenuation{1.0f, 0.0f, 1.0f};  // (constant, linear, quadratic), used by ConstantLinearQuadratic
    friend bool operator==(const Light&, const Light&) = default;
};

// Distant lighting for image-based lighting and the background: an equirectangular HDR image, or, when `map` is
// null, a procedural sky (zenith-to-horizon gradient over a ground colour, optional sun disc). Radiances are
// relative and scaled by `intensity` (nits). The first Environment entity in a scene is used; a scene without
// one has no ambient light and runs no IBL work.
struct Environment {
    TextureHandle map;              // linear equirectangular (.hdr, .exr)
    float intensity = 1.0f;         // nits per unit of map / sky value
    float rotation = 0.0f;          // radians about +Y
    vec3 zenith{0.25f, 0.45f, 0.9f};   // procedural sky
    vec3 horizon{0.8f, 0.85f, 0.9f};
    vec3 ground{0.3f, 0.27f, 0.24f};
    vec3 sunDirection{0.4f, 0.6f, -0.7f};  // towards the sun (normalised on use)
    float sunAngularRadius = 0.0f;  // radians; 0: no sun disc
    float sunRadiance = 0.0f;       // relative, like the colours above
    friend bool operator==(const Environment&, const Environment&) = default;
};

enum class AlphaMode { Opaque, Mask, Blend };

// glTF 2.0 metallic-roughness material. Texture handles may be null (then the factor alone applies).
struct Material {
    vec4 baseColorFactor{1.0f};  // linear RGBA
    float metallic = 1.0f;       // [0, 1]
    float roughness = 1.0f;      // perceptual roughness [0, 1]; alpha = roughness^2
    vec3 emissive{0.0f};         // linear RGB factor
    float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength multiplier (nits per unit emissive)
    TextureHandle baseColorTexture;         // sRGB
    TextureHandle metallicRoughnessTexture;  // linear: G = roughness, B = metallic
    TextureHandle normalTexture;             // linear tangent-space normal
    float normalScale = 1.0f;
    TextureHandle occlusionTexture;  // linear: R = occlusion
    float occlusionStrength = 1.0f;
    TextureHandle emissiveTexture;  // sRGB
    // UV set and KHR_texture_transform of each texture above.
    TextureTransform baseColorTransform, metallicRoughnessTransform, normalTransform, occlusionTransform,
        emissiveTransform;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    friend bool operator==(const Material&, const Material&) = default;
};

// Signed distance field shapes (sphere traced by the renderer, docs/architecture.md "SDF shapes"). A shape is
// placed by its entity's Transform (non-uniform scale allowed: the renderer bounds the step by the smallest
// scale) and shaded with its entity's Material. Sizes in metres, per primitive:
//   sphere: size.x radius | box: size half extents | roundedBox: size half extents, `rounding` edge radius |
//   torus: size.x ring radius, size.y tube radius | capsule: size.x radius, size.y half the segment length (along
//   local Y) | cylinder: size.x radius, size.y half height (Y) | cone: size.x base radius, size.y height (apex up
//   +Y from the base at y = 0) | plane: the local XZ plane, facing +Y (size unused).
// `repeat` copies the shape `repeatCount` times per axis, `repeatSpacing` apart, centred on the entity (finite
// domain repetition); each copy must fit its cell for the distance to stay a bound.
enum class SdfPrimitive { Sphere, Box, RoundedBox, Torus, Capsule, Cylinder, Cone, Plane };
struct SdfShape {
    SdfPrimitive primitive = SdfPrimitive::Sphere;
    vec3 size{0.5f};
    float rounding = 0.05f;
    int repeatX = 1, repeatY = 1, repeatZ = 1;
    vec3 repeatSpacing{1.0f};
    bool castsShadows = true;
    friend bool operator==(const SdfShape&, const SdfShape&) = default;
};

// Combines the SDF children of its entity (SdfShape or SdfOp children, in child order): the first child, then
// each later one by `operation`; smooth variants blend within `smoothness` metres (polynomial smooth min,
// Quilez), and their materials blend with the same weight. Repetition as for SdfShape, of the whole subtree.
enum class SdfOperation { Union, Subtract, Intersect, SmoothUnion, SmoothSubtract, SmoothIntersect };
struct SdfOp {
    SdfOperation operation = SdfOperation::Union;
    float smoothness = 0.1f;
    int repeatX = 1, repeatY = 1, repeatZ = 1;
    vec3 repeatSpacing{1.0f};
    bool castsShadows = true;
    friend bool operator==(const SdfOp&, const SdfOp&) = default;
};

// A glTF model placed as a sub-scene: loading the scene imports `source` (relative to the scene file) under this
// entity; saving writes only this reference, never the imported entities (which carry Instanced).
struct SceneInstance {
    std::string source;
    friend bool operator==(const SceneInstance&, const SceneInstance&) = default;
};

// Marks entities created by a SceneInstance (runtime-only; sparse, as it is only tested, never iterated hot).
struct Instanced {
    static constexpr Storage kStorage = Storage::Sparse;
    Entity instance;
};

struct MeshRenderer {
    MeshHandle mesh;
    bool castsShadows = true;  // casts stencil shadow volumes from shadow-casting lights
    friend bool operator==(const MeshRenderer&, const MeshRenderer&) = default;
};

}  // namespace facet::ecs
