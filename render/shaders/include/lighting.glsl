// Punctual light evaluation shared by every render path (needs frame.glsl and brdf.glsl first).
// Point and spot lights are in candela: illuminance at distance d, perpendicular to the light, is I / d^2.
// Directional lights are in lux. (KHR_lights_punctual; Lagarde & de Rousiers 2014, sec. 4.)

// HAS_POINT_LIGHTS, HAS_SPOT_LIGHTS, HAS_DIRECTIONAL_LIGHTS name the light kinds the frame has, so only their
// code is compiled; a shader that names none gets all three.
#if !defined(HAS_POINT_LIGHTS) && !defined(HAS_SPOT_LIGHTS) && !defined(HAS_DIRECTIONAL_LIGHTS)
#define HAS_POINT_LIGHTS
#define HAS_SPOT_LIGHTS
#define HAS_DIRECTIONAL_LIGHTS
#endif

// Smooth window that takes a light to exactly zero at its range (Karis 2013, "Real Shading in UE4").
float rangeWindow(float distanceSquared, float range) {
    if (range <= 0.0) return 1.0;
    float ratio2 = distanceSquared / (range * range);
    float w = clamp(1.0 - ratio2 * ratio2, 0.0, 1.0);
    return w * w;
}

// Illuminance (lux, per colour channel) that light `i` delivers perpendicular to the direction `l` (unit, from P
// towards the light) at world position P. The cosine at the receiver is not included.
vec3 incidentIlluminance(GpuLight light, vec3 P, out vec3 l) {
    uint type = uint(light.directionType.w);
#ifdef HAS_DIRECTIONAL_LIGHTS
    if (type == LIGHT_DIRECTIONAL) {
        l = -light.directionType.xyz;
        return light.colorIntensity.rgb;
    }
#endif
    vec3 toLight = light.positionRange.xyz - P;
    float d2 = max(dot(toLight, toLight), 1e-30);
    l = toLight * inversesqrt(d2);
    // Minimum distance for the falloff, so a light that touches a surface stays finite: a thousandth of the
    // light's range, which scales with the scene (a fixed 1 cm, as Filament uses, would flatten the falloff of
    // a millimetre-sized scene), or 1 cm for lights without a range.
    float range = light.positionRange.w;
    float minD2 = range > 0.0 ? 1e-6 * range * range : 1e-4;
    float falloff;
    if (uint(light.spotFalloff.z) == FALLOFF_CLQ) {
        float d = sqrt(d2);
        vec3 k = light.attenuation.xyz;
        falloff = 1.0 / max(k.x + k.y * d + k.z * d2, 1e-4);
    } else {
        falloff = 1.0 / max(d2, minD2);
    }
    falloff *= rangeWindow(d2, light.positionRange.w);
#ifdef HAS_SPOT_LIGHTS
    if (type == LIGHT_SPOT) {
        float cd = dot(light.directionType.xyz, -l);
        float cone = clamp(cd * light.spotFalloff.x + light.spotFalloff.y, 0.0, 1.0);
        falloff *= cone * cone;
    }
#endif
    // Capped so that absurd intensities at tiny distances stay finite (an Inf here would become NaN in 0 * Inf).
    return min(light.colorIntensity.rgb * falloff, vec3(1e30));
}
