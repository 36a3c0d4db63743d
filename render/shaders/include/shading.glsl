// Radiance leaving a surface point towards the viewer from every light (every light, or the cluster's lights
// with CLUSTERED) and, with HAS_IBL, the environment; shared by the forward and deferred lighting passes.
// Specular is multiplied by the multiscatter energy compensation 1 + f0 (1 / E(1) - 1), E(1) = A + B from the
// DFG table (Fdez-Aguera 2019, "A Multiple-Scattering Microfacet Model for Real-Time Image-based Lighting";
// Kulla and Conty 2017), for punctual and image-based light alike. DEBUG_LAMBERT returns only the Lambert term
// E * albedo / pi of the punctual lights (falloff tests). Needs frame.glsl, brdf.glsl, lighting.glsl, and
// environment.glsl / clusters.glsl / shadows.glsl (HAS_SHADOW_MASK: stencil-shadowed lights) for their variants;
// HAS_SSR (opaque surfaces of a frame with screen-space reflections) blends the reflections into the IBL;
// SSR_SPLIT (the same, when the reflections are traced from this frame's lit colour, after shading) shades with
// the IBL alone and leaves what the later composite needs in ssrSpecularAlbedo and ssrEnvironmentSpecular.
// (A, B) of the split sum and the diffuse Fresnel weight C at (n.v, perceptual roughness)
layout(binding = UNIT_DFG) uniform sampler2D uDfg;
#ifdef HAS_SSR
// Screen-space reflections of this frame's opaque pixels (ssr/trace.frag): pre-exposed radiance, confidence.
layout(binding = UNIT_REFLECTIONS) uniform sampler2D uReflections;
#endif
#ifdef SSR_SPLIT
// For ssr/composite.frag, which adds a (specularAlbedo SSR - environmentSpecular) once the reflections exist:
// the same IBL (1 - a) + SSR a inside the split sum as HAS_SSR, after the fact. Written by the shading passes
// to their SSR_SPLIT targets (ssrSplitOutputs).
vec3 ssrSpecularAlbedo = vec3(0.0);
vec3 ssrEnvironmentSpecular = vec3(0.0);
#endif

// The DFG table's texel i holds n.v or roughness i / (size - 1), both ends included (dfg.comp).
vec3 sampleDfg(float NoV, float roughness) {
    float size = float(textureSize(uDfg, 0).x);
    return textureLod(uDfg, (vec2(NoV, roughness) * (size - 1.0) + 0.5) / size, 0.0).rgb;
}

vec3 shadeSurface(vec3 P, vec3 n, vec3 baseColor, float metallic, float roughness, float occlusion, vec2 fragCoord) {
    vec3 v = normalize(uCameraPositionExposure.xyz - P);
    vec3 diffuseColor = baseColor * (1.0 - metallic);
    vec3 f0 = mix(vec3(0.04), baseColor, metallic);
    float NoV = max(dot(n, v), MIN_N_DOT_V);
    float clampedRoughness = clampRoughness(roughness);
    vec3 dfg = sampleDfg(NoV, clampedRoughness);
    vec3 energyCompensation = (uCounts.y & SHADING_NO_MULTISCATTER) != 0u ? vec3(1.0)
                                                                          : 1.0 + f0 * (1.0 / max(dfg.x + dfg.y, 1e-4) - 1.0);

    vec3 radiance = vec3(0.0);
#if defined(CLUSTERED) && defined(SURFACE_LISTS)
    // The lights reaching some surface point of this pixel's tile (opaque surfaces), then the unlimited ones;
    // the froxel's lights where the tile fell back to them.
    uvec2 clusterRange = surfaceRanges[surfaceTileOf(fragCoord)];
    bool froxels = clusterRange.y == SURFACE_FALLBACK;
    if (froxels) clusterRange = clusterRanges[clusterOf(fragCoord, -(uView * vec4(P, 1.0)).z)];
    uint clusterCount = clusterRange.y;
    uint lightCount = clusterCount + uClusterLights.x;
#elif defined(CLUSTERED)
    // The lights listed for this point's cluster, then the unlimited ones.
    uint cluster = clusterOf(fragCoord, -(uView * vec4(P, 1.0)).z);
    uvec2 clusterRange = clusterRanges[cluster];
    uint clusterCount = clusterRange.y;
    uint lightCount = clusterCount + uClusterLights.x;
#else
    uint lightCount = uCounts.x;
#endif
    for (uint k = 0u; k < lightCount; ++k) {
#if defined(CLUSTERED) && defined(SURFACE_LISTS)
        uint i = k < clusterCount ? (froxels ? clusterIndices[clusterRange.x + k] : surfaceIndices[clusterRange.x + k])
                                  : globalLights[k - clusterCount];
#elif defined(CLUSTERED)
        uint i = k < clusterCount ? clusterIndices[clusterRange.x + k] : globalLights[k - clusterCount];
#else
        uint i = k;
#endif
        float visibility = 1.0;
#ifdef HAS_SHADOW_MASK
        visibility = shadowVisibility(lights[i], fragCoord);
        if (visibility <= 0.0) continue;
#endif
        vec3 l;
        vec3 E = incidentIlluminance(lights[i], P, l) * visibility;
        float NoL = clamp(dot(n, l), 0.0, 1.0);
        if (NoL <= 0.0) continue;
#ifdef DEBUG_LAMBERT
        radiance += diffuseColor * (1.0 / PI) * E * NoL;
#else
        BrdfLobes f = evaluateBrdf(n, v, l, roughness, f0, diffuseColor);
        radiance += (f.diffuse + f.specular * energyCompensation) * E * NoL;
#endif
    }
#if defined(HAS_IBL) && !defined(DEBUG_LAMBERT)
    // Directional albedo of the specular lobe: single scattering E(f0) = f0 A + B, times the compensation.
    vec3 specularAlbedo = (f0 * dfg.x + dfg.y) * energyCompensation;
    vec3 irradiance = diffuseIrradiance(toEnvironment(n));
    vec3 r = reflect(-v, n);
    // The prefiltered lobe is looked up in the lobe's dominant direction, which leans from the mirror direction
    // towards the normal as the roughness grows (Lagarde and de Rousiers 2014, "Moving Frostbite to PBR", sec.
    // 4.9.3, with alpha): the split sum's n = v = r assumption made rough metals up to 1.46x too bright against
    // the reference tracer (studio, roughness 1; 1.21x warehouse, 1.09x at roughness 0.6); with it 1.21x, 1.00x,
    // 1.03x (IblAgainstReferenceTest). Filament's mix(r, n, alpha^2) closed less of it.
    {
        float alpha = clampedRoughness * clampedRoughness, smoothness = 1.0 - alpha;
        r = normalize(mix(n, r, smoothness * (sqrt(smoothness) + alpha)));
    }
    vec3 prefiltered = textureLod(uSpecularEnvironment, toEnvironment(r), clampedRoughness * uEnvironmentParams.w).rgb;
    // Diffuse is the BRDF's own (1 - F(v.h)) Lambert lobe integrated over the incident directions, (1 - f0) C,
    // as the punctual lights evaluate it per direction: weighting by 1 - E_spec instead (energy-conserving,
    // Fdez-Aguera 2019) made dielectrics 2-4% brighter at roughness 1 and 2% darker at 0.3 than the glTF BRDF
    // the reference tracer integrates (IblAgainstReferenceTest).
    vec3 diffuseLight = diffuseColor * irradiance * (1.0 / PI) * (vec3(1.0) - f0) * dfg.z;
#ifdef HAS_SSR
    // Screen-space reflections replace the environment's specular light by their confidence a (ssr/trace.frag):
    // IBL (1 - a) + SSR a, inside the same split sum (the directional albedo and its multiscatter compensation
    // weigh both), so a miss degrades to the IBL smoothly. The SSR radiance already holds its occlusion.
    vec4 ssr = texelFetch(uReflections, ivec2(fragCoord) >> int(uCounts.z), 0);
    vec3 specularLight = mix(prefiltered * (occlusion * uEnvironmentParams.x), ssr.rgb / uCameraPositionExposure.w, ssr.a);
    radiance += diffuseLight * (occlusion * uEnvironmentParams.x) + specularLight * specularAlbedo;
#else
    radiance += (diffuseLight + prefiltered * specularAlbedo) * occlusion * uEnvironmentParams.x;
#ifdef SSR_SPLIT
    ssrSpecularAlbedo = specularAlbedo;
    ssrEnvironmentSpecular = prefiltered * specularAlbedo * (occlusion * uEnvironmentParams.x);
#endif
#endif
#elif defined(SSR_SPLIT) && !defined(DEBUG_LAMBERT)
    ssrSpecularAlbedo = (f0 * dfg.x + dfg.y) * energyCompensation;  // no environment: a miss reflects black
#elif defined(HAS_SSR) && !defined(DEBUG_LAMBERT)
    // No environment: the reflections alone (a miss reflects black, as the IBL-less frame does).
    vec4 ssr = texelFetch(uReflections, ivec2(fragCoord) >> int(uCounts.z), 0);
    radiance += ssr.rgb / uCameraPositionExposure.w * ssr.a * (f0 * dfg.x + dfg.y) * energyCompensation;
#endif
    return radiance;
}

const float MAX_PRE_EXPOSED = 64512.0;  // largest fp16 below 65504 that rounding cannot push to Inf

vec3 preExpose(vec3 radiance) { return min(radiance * uCameraPositionExposure.w, vec3(MAX_PRE_EXPOSED)); }

#ifdef SSR_SPLIT
layout(location = 1) out vec4 outSsrSpecularAlbedo;
layout(location = 2) out vec4 outSsrEnvironmentSpecular;  // pre-exposed
void writeSsrSplit() {
    outSsrSpecularAlbedo = vec4(ssrSpecularAlbedo, 0.0);
    outSsrEnvironmentSpecular = vec4(preExpose(ssrEnvironmentSpecular), 0.0);
}
#endif
