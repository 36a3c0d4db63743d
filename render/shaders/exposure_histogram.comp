// Automatic exposure's luminance histogram (render/AutoExposure.hpp): every pixel of the pre-exposed HDR frame,
// divided by the exposure it was shaded with, adds its metering weight to the bin of its log2 luminance and
// weight x its position within the bin (in 1/256ths) to the bin's offset sum. Each 16x16 group bins into shared
// memory first, then adds its bins to the global histogram, so the global atomics are one per bin and group.
// Pixels of zero or non-finite luminance carry no information and are skipped. Must match the CPU
// luminanceHistogram() (AutoExposureMetering.cpp), which the tests compare it with.
#include "layouts.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(binding = UNIT_EXPOSURE_HDR) uniform sampler2D uHdr;
layout(std430, binding = SSBO_EXPOSURE_HISTOGRAM) buffer Histogram {
    uint counts[256];
    uint offsets[256];
};
layout(location = 0) uniform vec4 uRange;  // min log2 luminance, bins / (max - min), bins, 1 / exposure
layout(location = 1) uniform int uCentreWeighted;

shared uint sCounts[256];
shared uint sOffsets[256];

uint meteringWeight(ivec2 p, ivec2 size) {
    if (uCentreWeighted == 0) return 1u;
    vec2 d = abs((vec2(p) + 0.5) / vec2(size) - 0.5) * 2.0;
    float r = max(d.x, d.y);
    return r < 1.0 / 3.0 ? 4u : r < 2.0 / 3.0 ? 2u : 1u;
}

void main() {
    uint local = gl_LocalInvocationIndex;
    sCounts[local] = 0u;
    sOffsets[local] = 0u;
    barrier();
    ivec2 size = textureSize(uHdr, 0);
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    int bins = int(uRange.z);
    if (all(lessThan(p, size))) {
        vec3 c = texelFetch(uHdr, p, 0).rgb * uRange.w;
        float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
        if (l > 0.0 && !isinf(l) && !isnan(l)) {
            float t = clamp((log2(l) - uRange.x) * uRange.y, 0.0, float(bins) - 1.0 / 256.0);
            int bin = int(t);
            uint w = meteringWeight(p, size);
            atomicAdd(sCounts[bin], w);
            atomicAdd(sOffsets[bin], w * uint((t - float(bin)) * 256.0));
        }
    }
    barrier();
    if (int(local) < bins && sCounts[local] != 0u) {
        atomicAdd(counts[local], sCounts[local]);
        atomicAdd(offsets[local], sOffsets[local]);
    }
}
