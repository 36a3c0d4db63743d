// Light culling: one invocation per cluster builds the cluster's view-space AABB and lists every ranged light
// whose range sphere meets it and, for spots, whose cone meets its bounding sphere. The same tests as
// render/src/clusters/ClusterGrid.cpp. Lists past the capacity are truncated and counted, never silently.
#define CLUSTER_CULL
#include "frame.glsl"
#include "clusters.glsl"

// One invocation per cluster in a (tiles x, tiles y, slices) grid: the dispatch stays within GL's 65,535 work
// groups per axis at any target size.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
// dropped entries, overflowing clusters (capacity or pool), listed entries, pool head
layout(std430, binding = SSBO_CLUSTER_STATS) buffer CullStats { uint stats[4]; };
#ifndef CLUSTER_CAPACITY
#define CLUSTER_CAPACITY 256
#endif
layout(location = 0) uniform vec2 uTargetSize;  // pixels

vec3 viewPoint(float ndcX, float ndcY, float d) {
    // + an off-centre projection's shift (TAA's jitter), as frame.glsl's surfacePoint.
    return vec3((ndcX + uProjection[2][0]) * d / uProjection[0][0], (ndcY + uProjection[2][1]) * d / uProjection[1][1], -d);
}

bool mayTouch(GpuLight l, vec3 boxMin, vec3 boxMax) {
    vec3 c = (uView * vec4(l.positionRange.xyz, 1.0)).xyz;
    float range = l.positionRange.w;
    vec3 toBox = clamp(c, boxMin, boxMax) - c;
    if (dot(toBox, toBox) > range * range) return false;
    if (uint(l.directionType.w) != LIGHT_SPOT) return true;
    vec3 axis = normalize(mat3(uView) * l.directionType.xyz);
    vec3 center = (boxMin + boxMax) * 0.5;
    float radius = length(boxMax - center);
    vec3 v = center - c;
    float along = dot(v, axis);
    float cosA = clamp(-l.spotFalloff.y / l.spotFalloff.x, -1.0, 1.0);
    float sinA = sqrt(max(0.0, 1.0 - cosA * cosA));
    float closest = cosA * sqrt(max(dot(v, v) - along * along, 0.0)) - along * sinA;
    return !(closest > radius || along > radius + range || along < -radius);
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (any(greaterThanEqual(id, uClusterGrid.xyz))) return;
    uint x = id.x, y = id.y, z = id.z;
    uint cluster = (z * uClusterGrid.y + y) * uClusterGrid.x + x;
    float ratio = uClusterParams.y / uClusterParams.x;
    float d0 = uClusterParams.x * pow(ratio, float(z) / float(uClusterGrid.z));
    float d1 = uClusterParams.x * pow(ratio, float(z + 1u) / float(uClusterGrid.z));
    vec2 size = uTargetSize;
    float x0 = float(x) * uClusterParams.w / size.x * 2.0 - 1.0;
    float x1 = min(float(x + 1u) * uClusterParams.w / size.x, 1.0) * 2.0 - 1.0;
    float y0 = float(y) * uClusterParams.w / size.y * 2.0 - 1.0;
    float y1 = min(float(y + 1u) * uClusterParams.w / size.y, 1.0) * 2.0 - 1.0;
    vec3 boxMin = vec3(1e30), boxMax = vec3(-1e30);
    for (int i = 0; i < 8; ++i) {
        vec3 p = viewPoint((i & 1) == 0 ? x0 : x1, (i & 2) == 0 ? y0 : y1, (i & 4) == 0 ? d0 : d1);
        boxMin = min(boxMin, p);
        boxMax = max(boxMax, p);
    }
    uint found[CLUSTER_CAPACITY];
    uint count = 0u, total = 0u;
    for (uint i = 0u; i < uClusterLights.y; ++i) {
        uint light = rangedLights[i];
        if (!mayTouch(lights[light], boxMin, boxMax)) continue;
        if (count < CLUSTER_CAPACITY) found[count++] = light;
        ++total;
    }
    uint offset = count > 0u ? atomicAdd(stats[3], count) : 0u;
    uint stored = offset >= uClusterLights.z ? 0u : min(count, uClusterLights.z - offset);
    for (uint k = 0u; k < stored; ++k) clusterIndices[offset + k] = found[k];
    clusterRanges[cluster] = uvec2(offset, stored);
    if (stored < total) {
        atomicAdd(stats[0], total - stored);
        atomicAdd(stats[1], 1u);
    }
    atomicAdd(stats[2], stored);
}
