// Reflection of the engine's components: the one place their serialised names, units and ranges are written.
// The scene format, the editor and the glTF mapping all read these descriptions.
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Reflection.hpp>

namespace facet::ecs {

void registerEngineComponents() {
    constexpr float kDeg = 0.017453292f;
    reflect<Transform>("Transform", "Local translation, rotation and scale relative to the parent")
        .field("translation", &Transform::translation, {.unit = "m"})
        .field("rotation", &Transform::rotation)
        .field("scale", &Transform::scale);
    reflect<Camera>("Camera", "Perspective camera looking down local -Z; physical exposure")
        .field("verticalFov", &Camera::verticalFov, {.min = 0.01f * kDeg, .max = 179.0f * kDeg, .unit = "rad", .angle = true})
        .field("nearPlane", &Camera::nearPlane, {.min = 1e-6f, .max = 1e6f, .unit = "m"})
        .field("aperture", &Camera::aperture, {.min = 0.5f, .max = 128.0f, .unit = "f-stops"})
        .field("shutter", &Camera::shutter, {.min = 1e-6f, .max = 3600.0f, .unit = "s"})
        .field("iso", &Camera::iso, {.min = 1.0f, .max = 1e6f, .unit = "ISO"})
        .field("sensorHeight", &Camera::sensorHeight, {.min = 1e-4f, .max = 1.0f, .unit = "m"})
        .field("focusDistance", &Camera::focusDistance, {.min = 1e-3f, .max = 1e9f, .unit = "m"})
        .field("depthOfField", &Camera::depthOfField)
        .field("screenSpaceReflections", &Camera::screenSpaceReflections)
        .field("bloom", &Camera::bloom, {.min = 0.0f, .max = 1.0f, .unit = "share of radiance"})
        .field("antiAliasing", &Camera::antiAliasing, {"none", "fxaa", "taa"})
        .field("autoExposure", &Camera::autoExposure)
        .field("exposureCompensation", &Camera::exposureCompensation, {.min = -20.0f, .max = 20.0f, .unit = "EV"})
        .field("adaptationToBright", &Camera::adaptationToBright, {.min = 0.0f, .max = 100.0f, .unit = "EV/s"})
        .field("adaptationToDark", &Camera::adaptationToDark, {.min = 0.0f, .max = 100.0f, .unit = "EV/s"})
        .field("meteringLow", &Camera::meteringLow, {.min = 0.0f, .max = 1.0f, .unit = "fraction of pixels"})
        .field("meteringHigh", &Camera::meteringHigh, {.min = 0.0f, .max = 1.0f, .unit = "fraction of pixels"})
        .field("centreWeighted", &Camera::centreWeighted);
    reflect<Light>("Light", "Punctual light shining down local -Z (KHR_lights_punctual units)")
        .field("type", &Light::type, {"point", "spot", "directional"})
        .field("color", &Light::color, {.min = 0.0f, .color = true})
        .field("intensity", &Light::intensity, {.min = 0.0f, .unit = "cd | lux"})
        .field("range", &Light::range, {.min = 0.0f, .unit = "m"})
        .field("innerConeAngle", &Light::innerConeAngle, {.min = 0.0f, .max = 90.0f * kDeg, .unit = "rad", .angle = true})
        .field("outerConeAngle", &Light::outerConeAngle, {.min = 0.0f, .max = 90.0f * kDeg, .unit = "rad", .angle = true})
        .field("castsShadows", &Light::castsShadows)
        .field("falloff", &Light::falloff, {"inverse_square", "constant_linear_quadratic"})
        .field("attenuation", &Light::attenuation, {.min = 0.0f});
    reflect<Material>("Material", "glTF 2.0 metallic-roughness material")
        .field("baseColorFactor", &Material::baseColorFactor, {.min = 0.0f, .color = true})
        .field("metallic", &Material::metallic, {.min = 0.0f, .max = 1.0f})
        .field("roughness", &Material::roughness, {.min = 0.0f, .max = 1.0f})
        .field("emissive", &Material::emissive, {.min = 0.0f, .color = true})
        .field("emissiveStrength", &Material::emissiveStrength, {.min = 0.0f, .unit = "nits"})
        .field("baseColorTexture", &Material::baseColorTexture, {.srgb = true})
        .field("metallicRoughnessTexture", &Material::metallicRoughnessTexture)
        .field("normalTexture", &Material::normalTexture)
        .field("normalScale", &Material::normalScale)
        .field("occlusionTexture", &Material::occlusionTexture)
        .field("occlusionStrength", &Material::occlusionStrength, {.min = 0.0f, .max = 1.0f})
        .field("emissiveTexture", &Material::emissiveTexture, {.srgb = true})
        .field("baseColorTransform", &Material::baseColorTransform)
        .field("metallicRoughnessTransform", &Material::metallicRoughnessTransform)
        .field("normalTransform", &Material::normalTransform)
        .field("occlusionTransform", &Material::occlusionTransform)
        .field("emissiveTransform", &Material::emissiveTransform)
        .field("alphaMode", &Material::alphaMode, {"opaque", "mask", "blend"})
        .field("alphaCutoff", &Material::alphaCutoff, {.min = 0.0f, .max = 1.0f})
        .field("doubleSided", &Material::doubleSided);
    reflect<Environment>("Environment", "Distant light: an equirectangular HDR map or a procedural sky (IBL and background)")
        .field("map", &Environment::map)
        .field("intensity", &Environment::intensity, {.min = 0.0f, .max = 1e9f, .unit = "nits"})
        .field("rotation", &Environment::rotation, {.min = -kPi * 2, .max = kPi * 2, .angle = true})
        .field("zenith", &Environment::zenith, {.min = 0.0f, .max = 1e6f, .color = true})
        .field("horizon", &Environment::horizon, {.min = 0.0f, .max = 1e6f, .color = true})
        .field("ground", &Environment::ground, {.min = 0.0f, .max = 1e6f, .color = true})
        .field("sunDirection", &Environment::sunDirection, {.min = -1.0f, .max = 1.0f})
        .field("sunAngularRadius", &Environment::sunAngularRadius, {.min = 0.0f, .max = 0.5f, .angle = true})
        .field("sunRadiance", &Environment::sunRadiance, {.min = 0.0f, .max = 1e6f});
    reflect<MeshRenderer>("MeshRenderer", "Draws a mesh asset with the entity's Material")
        .field("mesh", &MeshRenderer::mesh)
        .field("castsShadows", &MeshRenderer::castsShadows);
    reflect<SdfShape>("SdfShape", "Signed distance field primitive, sphere traced; placed by Transform, shaded by Material")
        .field("primitive", &SdfShape::primitive, {"sphere", "box", "roundedBox", "torus", "capsule", "cylinder", "cone", "plane"})
        .field("size", &SdfShape::size, {.min = 1e-5f, .max = 1e5f, .unit = "m"})
        .field("rounding", &SdfShape::rounding, {.min = 0.0f, .max = 1e5f, .unit = "m"})
        .field("repeatX", &SdfShape::repeatX, {.min = 1, .max = 1024})
        .field("repeatY", &SdfShape::repeatY, {.min = 1, .max = 1024})
        .field("repeatZ", &SdfShape::repeatZ, {.min = 1, .max = 1024})
        .field("repeatSpacing", &SdfShape::repeatSpacing, {.min = 1e-5f, .max = 1e5f, .unit = "m"})
        .field("castsShadows", &SdfShape::castsShadows);
    reflect<SdfOp>("SdfOp", "Combines the entity's SDF children: union, subtraction, intersection, smooth variants")
        .field("operation", &SdfOp::operation, {"union", "subtract", "intersect", "smoothUnion", "smoothSubtract", "smoothIntersect"})
        .field("smoothness", &SdfOp::smoothness, {.min = 0.0f, .max = 1e5f, .unit = "m"})
        .field("repeatX", &SdfOp::repeatX, {.min = 1, .max = 1024})
        .field("repeatY", &SdfOp::repeatY, {.min = 1, .max = 1024})
        .field("repeatZ", &SdfOp::repeatZ, {.min = 1, .max = 1024})
        .field("repeatSpacing", &SdfOp::repeatSpacing, {.min = 1e-5f, .max = 1e5f, .unit = "m"})
        .field("castsShadows", &SdfOp::castsShadows);
    reflect<SceneInstance>("SceneInstance", "A glTF model imported under this entity when the scene loads")
        .field("source", &SceneInstance::source);
    reflect<Name>("Name", "Entity name (the scene format stores it as the entity's name)")
        .field("value", &Name::value)
        .runtimeOnly();
    reflect<InterpolateTransform>("InterpolateTransform",
                                  "Draws the entity between its last two fixed-step poses (smooth motion when frames outrun steps)");
}

}  // namespace facet::ecs
