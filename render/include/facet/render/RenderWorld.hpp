#pragma once
// RenderWorld: everything one frame needs, copied out of the ECS by render/extract/ and read (only) by passes.
// Struct-of-arrays, rebuilt every frame, never cached. A pass can be tested with a hand-built RenderWorld.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <facet/core/AssetHandles.hpp>
#include <facet/core/Math.hpp>
#include <facet/render/GpuLayouts.hpp>

namespace facet::render {

struct RenderCamera {
    mat4 view{1.0f};        // render space -> view (right-handed, looking down -Z); a rotation only
    mat4 projection{1.0f};  // reversed-Z, infinite far plane
    vec3 position{0.0f};    // render space: always the origin (camera-relative rendering)
    float nearPlane = 0.05f;
    float verticalFov = 0.87f;  // radians
    float ev100 = 0.0f;
    float exposure = 1.0f;  // 1 / (1.2 * 2^EV100): scene luminance (nits) -> [0, 1]-ish display-referred
    // The thin lens (ecs::Camera): 0 lensRadius is a pinhole. Radius = f / (2 N) with the focal length from the
    // sensor height and the field of view; the field of view holds at the focus distance (no focus breathing).
    float lensRadius = 0.0f;      // metres
    float focusDistance = 10.0f;  // metres
    bool reflections = false;     // screen-space reflections (ecs::Camera::screenSpaceReflections)
    float bloom = 0.0f;           // bloom strength (ecs::Camera::bloom)
    bool fxaa = false;            // FXAA on the tonemapped frame (ecs::Camera::antiAliasing)
    bool taa = false;             // temporal anti-aliasing (ecs::Camera::antiAliasing)
    // Automatic exposure (ecs::Camera's fields, render/AutoExposure.hpp); `exposure` above is the physical one,
    // with the compensation applied, which the renderer uses when autoExposure is off.
    bool autoExposure = false;
    float exposureCompensation = 0.0f;  // EV
    float adaptationToBright = 3.0f, adaptationToDark = 1.0f;  // EV per second
    float meteringLow = 0.1f, meteringHigh = 0.9f;
    bool centreWeighted = false;
};

// A light of the render world, in render space, as the renderer's CPU side reads it; the GPU sees it only as
// GpuLight, packed at upload (packLight).
enum class LightKind : std::uint8_t { Point = gpu::LightPoint, Spot = gpu::LightSpot, Directional = gpu::LightDirectional };
struct RenderLight {
    LightKind kind = LightKind::Point;
    vec3 position{0.0f};                // points and spots
    float range = 0.0f;                 // 0: unlimited
    vec3 direction{0.0f, 0.0f, -1.0f};  // unit direction of travel (spots and directional lights)
    vec3 radiance{0.0f};                // colour * intensity (cd or lux), finite
    // Spots: KHR_lights_punctual's smooth cone, cos(angle) * coneScale + coneOffset (0 at the outer angle, 1 at
    // the inner one).
    float coneScale = 1.0f;
    float coneOffset = 0.0f;
    bool constantLinearQuadratic = false;  // 1 / (c + l d + q d^2) falloff instead of inverse square
    vec3 attenuation{0.0f};                // c, l, q
    float cosOuterCone() const { return -coneOffset / coneScale; }
};

// A Light component's terms, for makeLight (directions and cone angles as the component documents them).
struct LightParams {
    LightKind kind = LightKind::Point;
    vec3 position{0.0f};
    vec3 direction{0.0f, 0.0f, -1.0f};
    vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;
    float innerCone = 0.0f, outerCone = 0.785398f;
    bool constantLinearQuadratic = false;
    vec3 attenuation{0.0f};
};
RenderLight makeLight(const LightParams& params);


enum class RenderAlphaMode : std::uint8_t { Opaque, Mask, Blend };

struct RenderMaterial {
    vec4 baseColor{1.0f};
    vec3 emissive{0.0f};  // colour * strength, nits
    float metallic = 1.0f;
    float roughness = 1.0f;
    float normalScale = 1.0f;
    float occlusionStrength = 1.0f;
    float alphaCutoff = 0.5f;
    RenderAlphaMode alphaMode = RenderAlphaMode::Opaque;
    bool doubleSided = false;
    TextureHandle baseColorTexture, metallicRoughnessTexture, normalTexture, occlusionTexture, emissiveTexture;
    // Per texture slot (the order above), its UV transform as two rows: (a, b, tx, uvSet) and (c, d, ty, 0).
    std::array<vec4, 10> uvTransforms{vec4(1, 0, 0, 0), vec4(0, 1, 0, 0), vec4(1, 0, 0, 0), vec4(0, 1, 0, 0), vec4(1, 0, 0, 0), vec4(0, 1, 0, 0), vec4(1, 0, 0, 0), vec4(0, 1, 0, 0), vec4(1, 0, 0, 0), vec4(0, 1, 0, 0)};
};

// One entry per mesh instance; all arrays have size() entries.
struct DrawList {
    std::vector<mat4> model;          // 64 B: object -> world
    std::vector<mat3> normalMatrix;   // 36 B: cofactor of model's upper 3x3 (see normalMatrixOf)
    std::vector<std::uint8_t> mirrored;  // 1 B: det < 0, so triangles wind clockwise on screen
    std::vector<MeshHandle> mesh;     //  8 B
    std::vector<std::uint32_t> material;  // 4 B: index into RenderWorld::materials
    std::vector<std::uint8_t> castsShadows;  // 1 B: draws stencil shadow volumes (ecs::MeshRenderer::castsShadows)
    // 8 B: the drawn entity (ecs::Entity::packed; 0: none), by which the renderer finds its previous frame's
    // matrix for motion vectors (temporal anti-aliasing).
    std::vector<std::uint64_t> entity;
    std::size_t size() const { return mesh.size(); }
    void clear();
    void push(const mat4& m, MeshHandle h, std::uint32_t materialIndex, bool castsShadows = true, std::uint64_t entity = 0);
};

// The scene's distant light (ecs::Environment), with the sky parameters that the bake depends on. Intensity and
// rotation are applied while shading, so changing them never re-bakes.
struct RenderEnvironment {
    TextureHandle map;  // null: procedural sky
    vec3 zenith{0.0f}, horizon{0.0f}, ground{0.0f};
    vec3 sunDirection{0.0f, 1.0f, 0.0f};  // unit, towards the sun
    float sunCosRadius = 1.0f;             // cos of the sun's angular radius (1: no sun)
    float sunRadiance = 0.0f;
    float intensity = 1.0f;  // shading-time
    float rotation = 0.0f;   // shading-time, radians about +Y
    // Whether `other` needs a new bake (everything except intensity and rotation).
    bool sameBakeAs(const RenderEnvironment& other) const {
        return map == other.map && zenith == other.zenith && horizon == other.horizon && ground == other.ground &&
               sunDirection == other.sunDirection && sunCosRadius == other.sunCosRadius && sunRadiance == other.sunRadiance;
    }
};

// Signed distance fields (ecs::SdfShape, ecs::SdfOp), compiled at extraction into one postfix program per root
// (an SDF entity without an SDF parent) over a node array, as the GPU reads them (std430, render/shaders/include/
// sdf.glsl). A root's instructions, run with a point, leave its distance on a stack: kSdfLeaf pushes a shape's
// distance, kSdfCombine pops two and pushes the op's result, kSdfPushPoint / kSdfPopPoint bracket an op whose
// subtree is repeated (the point is folded into its cell for the children).
inline constexpr std::uint32_t kSdfLeaf = gpu::SdfLeaf, kSdfCombine = gpu::SdfCombine, kSdfPushPoint = gpu::SdfPushPoint,
                               kSdfPopPoint = gpu::SdfPopPoint;
inline constexpr std::uint32_t kSdfOperationBase = gpu::SdfOperationBase;
// GpuSdfNode, GpuSdfRoot, GpuSdfMaterial: facet/render/GpuLayouts.hpp. GpuSdfNode::info.x: primitives 0..7
// (ecs::SdfPrimitive order), operations 16..21 (ecs::SdfOperation order); GpuSdfNode::repeat.w: the distance
// scale, the smallest singular value of toRender's linear part; GpuSdfNode::info.z: repeat counts (count - 1, 10
// bits per axis); GpuSdfRoot::boundsMin.w: 1 when unbounded (a plane: the ray is not clipped), program: first
// instruction, instruction count, casts shadows.
struct SdfScene {
    std::vector<GpuSdfNode> nodes;
    std::vector<glm::uvec2> program;  // (opcode, node)
    std::vector<GpuSdfRoot> roots;
    std::vector<GpuSdfMaterial> materials;
    std::size_t maxStackDepth = 0;    // distances on the stack at once, over all roots
    // Per root, CPU only: its entity (ecs::Entity::packed) and world matrix, by which TAA finds the roots that
    // moved since the previous frame (their children move with them; a child moving alone is not seen).
    std::vector<std::uint64_t> rootEntities;
    std::vector<mat4> rootWorld;
    bool empty() const { return roots.empty(); }
};

// Camera-relative rendering: every position in a RenderWorld (draw matrices, lights, the camera) is relative to
// `origin`, the camera's world position, subtracted on the CPU where both are exact floats. The GPU then works
// with small numbers near the viewer, so a scene 1e5 m from the world origin renders as stably as one at it
// (a float at 1e5 m has 8 mm steps; view-space maths on such values would jitter by that much).
struct RenderWorld {
    vec3 origin{0.0f};  // world position of render space's origin (the camera)
    float deltaSeconds = 1.0f / 60.0f;  // simulated time since the previous frame (automatic exposure adapts by it)
    // The view does not continue the previous frame's (a cut, a scene load): temporal history is dropped.
    bool cameraCut = false;
    RenderCamera camera;
    std::optional<RenderEnvironment> environment;
    std::vector<RenderLight> lights;
    // Per light (same order): whether it casts stencil shadows. The renderer writes each shadowed light's slot
    // in the frame's shadow mask into its GPU copy (GpuLight::colorIntensity.w), never into this world.
    std::vector<std::uint8_t> lightCastsShadows;
    std::vector<RenderMaterial> materials;
    DrawList draws;
    SdfScene sdf;
};

// Normal transform for `model`: finite for singular matrices and outward-facing under mirroring.
mat3 normalMatrixOf(const mat4& model);

// Physical exposure (Lagarde & de Rousiers 2014, "Moving Frostbite to PBR", sec. 5.1):
//   EV100 = log2(N^2 / t * 100 / S),   exposure = 1 / (1.2 * 2^EV100)   (saturation-based sensitivity)
float ev100FromCamera(float aperture, float shutterSeconds, float iso);
float exposureFromEv100(float ev100);
// Focal length (metres) of a lens that covers `sensorHeight` with vertical field of view `verticalFov`.
float focalLength(float sensorHeight, float verticalFov);

// The circle of confusion of the camera's thin lens, as the reference tracer models it (render/reference/src/
// CameraRays.hpp): a point at view depth z blurs into a disk of radius lensRadius |1 / focus - 1 / z| /
// tan(fov / 2) in NDC, times height / 2 in pixels (the field of view holds at the focus distance). Signed: > 0
// behind the focus plane, < 0 in front. `scale` is lensRadius / tan(fov / 2) * height / 2.
struct CircleOfConfusion {
    float scale = 0.0f;
    float inverseFocus = 0.0f;
    float radius(float viewDepth) const { return scale * (inverseFocus - 1.0f / viewDepth); }
    static CircleOfConfusion of(const RenderCamera& camera, int height);
};

// Reversed-Z perspective with an infinite far plane: depth = near / -z_view (1 at the near plane, 0 at infinity).
mat4 reversedZInfinitePerspective(float verticalFov, float aspect, float nearPlane);

// The GPU record of `light`; `shadowSlot` is 1 + its shadow mask slot, or 0 when it is unshadowed.
GpuLight packLight(const RenderLight& light, std::uint32_t shadowSlot = 0);

}  // namespace facet::render
