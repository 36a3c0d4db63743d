// Surface light lists: one work group per SURFACE_TILE^2-pixel screen tile rebuilds the tile's surface points
// from depth and lists every ranged light that reaches at least one of them (its range and cone, the exact
// per-point test), drawn from the froxel lists of the clusters those points lie in. Opaque shading then loops
// over lights that light some pixel of its tile instead of everything that touches a froxel's box: at 16,384
// small lights, 22 evaluations per pixel become 4 (facet bench lights). The CPU mirror is cullSurfacesOnCpu
// (render/src/clusters/ClusterGrid.hpp). The tile lies in one froxel column (the froxel tile size is a multiple
// of SURFACE_TILE), so its clusters differ only by slice; froxel lists are ascending, so a light that several
// of the tile's slices list is taken from the first of them only (binary search in the earlier ones).
#include "frame.glsl"
#include "clusters.glsl"

layout(local_size_x = SURFACE_TILE, local_size_y = SURFACE_TILE) in;
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(std430, binding = SSBO_SURFACE_RANGES) writeonly buffer SurfaceRanges { uvec2 surfaceRangesOut[]; };
layout(std430, binding = SSBO_SURFACE_INDICES) writeonly buffer SurfaceIndices { uint surfaceIndicesOut[]; };
// tiles past the candidate capacity, tiles past the pool, listed entries, pool head
layout(std430, binding = SSBO_SURFACE_STATS) buffer SurfaceStats { uint surfaceStats[4]; };
// Candidates per tile held in shared memory (44 bytes each: 11 KiB, inside GL's 32 KiB guarantee).
const uint SURFACE_CAPACITY = 256u;
layout(location = 0) uniform uint uSurfacePoolCapacity;

const uint THREADS = uint(SURFACE_TILE * SURFACE_TILE);
shared vec3 points[THREADS];
shared uint pointCount;
shared vec3 pointsMin, pointsMax;
shared uint occupiedSlices[4];  // bit per depth slice holding a point of the tile (slices <= 128)
shared uvec2 ranges[128];  // froxel (offset, count) of each occupied slice, in slice order
shared uint rangeCount;
shared uint candidateLight[SURFACE_CAPACITY];
shared vec4 candidateSphere[SURFACE_CAPACITY];  // view-space centre, range^2
shared vec4 candidateCone[SURFACE_CAPACITY];    // spot axis (view space), cos of the outer angle (-2: point)
shared uint candidateReached[SURFACE_CAPACITY];
shared uint candidateCount;
shared uint found[SURFACE_CAPACITY];
shared uint foundCount, foundTotal, poolOffset;

// Whether `light` is in cluster range r (ascending indices).
bool listed(uvec2 r, uint light) {
    uint lo = r.x, hi = r.x + r.y;
    while (lo < hi) {
        uint mid = (lo + hi) >> 1u;
        uint v = clusterIndices[mid];
        if (v == light) return true;
        if (v < light) lo = mid + 1u;
        else hi = mid;
    }
    return false;
}

uint clusterOfSlice(uvec2 froxel, uint slice) { return (slice * uClusterGrid.y + froxel.y) * uClusterGrid.x + froxel.x; }

void main() {
    uint t = gl_LocalInvocationIndex;
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = textureSize(uDepth, 0);
    if (t == 0u) {
        pointCount = 0u;
        foundCount = 0u;
        foundTotal = 0u;
        candidateCount = 0u;
        for (int i = 0; i < 4; ++i) occupiedSlices[i] = 0u;
    }
    memoryBarrierShared();  // shared writes visible to the whole group (explicit for GLSL 4.50)
    barrier();
    if (all(lessThan(pixel, size))) {
        float depth = texelFetch(uDepth, pixel, 0).r;
        if (depth > 0.0) {  // reversed-Z: 0 is the cleared far value (sky)
            vec3 p = surfacePoint(pixel, vec2(size), depth);
            points[atomicAdd(pointCount, 1u)] = p;
            uint slice = clusterOf(vec2(pixel) + 0.5, -p.z) / (uClusterGrid.x * uClusterGrid.y);
            atomicOr(occupiedSlices[slice >> 5u], 1u << (slice & 31u));
        }
    }
    memoryBarrierShared();  // shared writes visible to the whole group (explicit for GLSL 4.50)
    barrier();
    uvec2 froxel = min(uvec2(gl_WorkGroupID.xy * uint(SURFACE_TILE)) / uint(uClusterParams.w), uClusterGrid.xy - 1u);
    uint tile = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
    // The occupied slices' froxel ranges, compacted once (typically 1-4 of up to 128 slices), and the bounds
    // of the tile's points: a candidate whose sphere misses them reaches none of the points.
    if (t == 0u) {
        vec3 lo = vec3(1e30), hi = vec3(-1e30);
        for (uint i = 0u; i < pointCount; ++i) {
            lo = min(lo, points[i]);
            hi = max(hi, points[i]);
        }
        pointsMin = lo;
        pointsMax = hi;
        uint m = 0u;
        for (uint w = 0u; w < 4u; ++w)
            for (uint bits = occupiedSlices[w]; bits != 0u; bits &= bits - 1u)
                ranges[m++] = clusterRanges[clusterOfSlice(froxel, w * 32u + uint(findLSB(bits)))];
        rangeCount = m;
    }
    memoryBarrierShared();  // shared writes visible to the whole group (explicit for GLSL 4.50)
    barrier();
    // Candidates: the occupied slices' froxel lights, each once, staged with their view-space sphere and cone.
    uint m = rangeCount;
    for (uint j = 0u; j < m; ++j) {
        uvec2 r = ranges[j];
        for (uint k = t; k < r.y; k += THREADS) {
            uint light = clusterIndices[r.x + k];
            bool earlier = false;
            for (uint e = 0u; e < j && !earlier; ++e) earlier = listed(ranges[e], light);
            if (earlier) continue;
            GpuLight l = lights[light];
            vec3 center = (uView * vec4(l.positionRange.xyz, 1.0)).xyz;
            float range2 = l.positionRange.w * l.positionRange.w * (1.0 + 1e-4);
            vec3 toBox = clamp(center, pointsMin, pointsMax) - center;
            if (dot(toBox, toBox) >= range2) continue;
            uint at = atomicAdd(candidateCount, 1u);
            if (at >= uint(SURFACE_CAPACITY)) continue;  // the tile falls back to its froxel lists below
            // A hair wider than the shading's window (exactly zero from the range on): float noise between this
            // reconstruction and the shaded position must not drop a light that contributes.
            bool spot = uint(l.directionType.w) == LIGHT_SPOT;
            candidateLight[at] = light;
            candidateSphere[at] = vec4(center, range2);
            candidateCone[at] = spot ? vec4(normalize(mat3(uView) * l.directionType.xyz), clamp(-l.spotFalloff.y / l.spotFalloff.x, -1.0, 1.0) - 1e-4)
                                     : vec4(0.0, 0.0, 0.0, -2.0);
            candidateReached[at] = 0u;
        }
    }
    memoryBarrierShared();  // shared writes visible to the whole group (explicit for GLSL 4.50)
    barrier();
    // Every point against every candidate: the same trip count in every invocation.
    uint candidates = min(candidateCount, uint(SURFACE_CAPACITY));
    if (t < pointCount) {
        vec3 p = points[t];
        for (uint c = 0u; c < candidates; ++c) {
            vec3 d = p - candidateSphere[c].xyz;
            float d2 = dot(d, d);
            vec4 cone = candidateCone[c];
            if (d2 < candidateSphere[c].w && (cone.w < -1.5 || d2 == 0.0 || dot(d, cone.xyz) > cone.w * sqrt(d2)))
                candidateReached[c] = 1u;  // every writer stores the same value
        }
    }
    memoryBarrierShared();  // shared writes visible to the whole group (explicit for GLSL 4.50)
    barrier();
    // found[] has a slot per candidate, so it cannot overflow.
    for (uint c = t; c < candidates; c += THREADS)
        if (candidateReached[c] != 0u) found[atomicAdd(foundCount, 1u)] = candidateLight[c];
    memoryBarrierShared();  // shared writes visible to the whole group (explicit for GLSL 4.50)
    barrier();
    if (t == 0u) {
        // More candidates than fit, or a full pool (it grows for the next frame): the tile's pixels shade from
        // their froxel lists (SURFACE_FALLBACK), which hold every light the tile's list would have.
        uint count = foundCount;
        uint offset = count > 0u && candidateCount <= uint(SURFACE_CAPACITY) ? atomicAdd(surfaceStats[3], count) : 0u;
        bool fallback = candidateCount > uint(SURFACE_CAPACITY) || offset + count > uSurfacePoolCapacity;
        surfaceRangesOut[tile] = fallback ? uvec2(0u, SURFACE_FALLBACK) : uvec2(offset, count);
        poolOffset = offset;
        foundTotal = fallback ? 0u : count;
        if (candidateCount > uint(SURFACE_CAPACITY)) atomicAdd(surfaceStats[0], 1u);
        else if (fallback) atomicAdd(surfaceStats[1], 1u);
        else atomicAdd(surfaceStats[2], count);
    }
    memoryBarrierShared();  // shared writes visible to the whole group (explicit for GLSL 4.50)
    barrier();
    for (uint k = t; k < foundTotal; k += THREADS) surfaceIndicesOut[poolOffset + k] = found[k];
}
