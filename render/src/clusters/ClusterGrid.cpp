#include <algorithm>
#include <cmath>

#include <facet/render/internal/clusters/ClusterGrid.hpp>

namespace facet::render::clusters {
namespace {
float cosOuterOf(const RenderLight& l) { return l.cosOuterCone(); }
bool isRanged(const RenderLight& l) { return l.kind != LightKind::Directional && l.range > 0.0f; }
}  // namespace

LightSets splitLights(const std::vector<RenderLight>& lights) {
    LightSets s;
    for (std::uint32_t i = 0; i < lights.size(); ++i) (isRanged(lights[i]) ? s.ranged : s.global).push_back(i);
    return s;
}

Grid makeGrid(int width, int height, const ClusterSettings& settings, const RenderCamera& camera,
              const std::vector<RenderLight>& lights, const LightSets& sets) {
    Grid g;
    g.width = std::max(width, 1);
    g.height = std::max(height, 1);
    g.tileSize = std::max(settings.tileSize, 4);
    g.tilesX = std::uint32_t((g.width + g.tileSize - 1) / g.tileSize);
    g.tilesY = std::uint32_t((g.height + g.tileSize - 1) / g.tileSize);
    g.slices = std::uint32_t(std::clamp(settings.slices, 1, 128));
    g.maxPerCluster = std::max<std::uint32_t>(settings.maxLightsPerCluster, 1);
    // Surface tiles must lie inside one froxel column (surface_cull.comp reads one column's slices).
    const int surfaceTile = settings.surfaceTileSize;
    if ((surfaceTile == 8 || surfaceTile == 16) && g.tileSize % surfaceTile == 0 && !sets.ranged.empty()) {
        g.surfaceTile = surfaceTile;
        g.surfaceTilesX = std::uint32_t((g.width + surfaceTile - 1) / surfaceTile);
        g.surfaceTilesY = std::uint32_t((g.height + surfaceTile - 1) / surfaceTile);
    }
    g.nearPlane = camera.nearPlane;
    float farthest = 2.0f * g.nearPlane;
    for (std::uint32_t i : sets.ranged) {
        const vec3 p = vec3(camera.view * vec4(lights[i].position, 1.0f));
        farthest = std::max(farthest, -p.z + lights[i].range);
    }
    g.farPlane = farthest;
    return g;
}

std::uint32_t clusterAt(const Grid& g, float x, float y, float d) {
    const auto tileX = std::min(std::uint32_t(std::max(x, 0.0f) / float(g.tileSize)), g.tilesX - 1);
    const auto tileY = std::min(std::uint32_t(std::max(y, 0.0f) / float(g.tileSize)), g.tilesY - 1);
    const float s = std::log(std::max(d, g.nearPlane) / g.nearPlane) / std::log(g.farPlane / g.nearPlane) * float(g.slices);
    return g.index(tileX, tileY, std::min(std::uint32_t(std::max(s, 0.0f)), g.slices - 1));
}

Aabb clusterBounds(const Grid& g, const mat4& projection, std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    // Slice k spans view distances near * (far / near)^(k / slices) .. ^((k + 1) / slices).
    const float ratio = g.farPlane / g.nearPlane;
    const float d0 = g.nearPlane * std::pow(ratio, float(z) / float(g.slices));
    const float d1 = g.nearPlane * std::pow(ratio, float(z + 1) / float(g.slices));
    const float x0 = float(int(x) * g.tileSize) / float(g.width) * 2.0f - 1.0f;
    const float x1 = std::min(float(int(x + 1) * g.tileSize) / float(g.width), 1.0f) * 2.0f - 1.0f;
    const float y0 = float(int(y) * g.tileSize) / float(g.height) * 2.0f - 1.0f;
    const float y1 = std::min(float(int(y + 1) * g.tileSize) / float(g.height), 1.0f) * 2.0f - 1.0f;
    Aabb box{vec3(std::numeric_limits<float>::max()), vec3(-std::numeric_limits<float>::max())};
    for (float d : {d0, d1})
        for (float nx : {x0, x1})
            for (float ny : {y0, y1}) {
                const vec3 p(nx * d / projection[0][0], ny * d / projection[1][1], -d);
                box.min = glm::min(box.min, p);
                box.max = glm::max(box.max, p);
            }
    return box;
}

bool lightMayTouch(const RenderLight& l, const mat4& view, const Aabb& box) {
    const vec3 c = vec3(view * vec4(l.position, 1.0f));
    const float range = l.range;
    const vec3 closest = glm::clamp(c, box.min, box.max);
    const vec3 toBox = closest - c;
    if (glm::dot(toBox, toBox) > range * range) return false;
    if (l.kind != LightKind::Spot) return true;
    // Spot: cone against the box's bounding sphere.
    const vec3 axis = glm::normalize(mat3(view) * l.direction);
    const vec3 center = (box.min + box.max) * 0.5f;
    const float radius = glm::length(box.max - center);
    const vec3 v = center - c;
    const float lenSq = glm::dot(v, v);
    const float along = glm::dot(v, axis);
    const float cosA = std::clamp(cosOuterOf(l), -1.0f, 1.0f), sinA = std::sqrt(std::max(0.0f, 1.0f - cosA * cosA));
    const float closestDistance = cosA * std::sqrt(std::max(lenSq - along * along, 0.0f)) - along * sinA;
    return !(closestDistance > radius || along > radius + range || along < -radius);
}

bool lightReaches(const RenderLight& l, const mat4& view, const vec3& p) {
    const vec3 c = vec3(view * vec4(l.position, 1.0f));
    const vec3 d = p - c;
    const float range = l.range;
    if (glm::dot(d, d) >= range * range) return false;  // the range window is exactly zero from `range` on
    if (l.kind != LightKind::Spot) return true;
    const vec3 axis = glm::normalize(mat3(view) * l.direction);
    const float len = glm::length(d);
    return len == 0.0f || glm::dot(d / len, axis) > cosOuterOf(l);
}

std::vector<std::vector<std::uint32_t>> cullOnCpu(const Grid& g, const RenderCamera& camera,
                                                  const std::vector<RenderLight>& lights, const LightSets& sets) {
    std::vector<std::vector<std::uint32_t>> out(g.count());
    for (std::uint32_t z = 0; z < g.slices; ++z)
        for (std::uint32_t y = 0; y < g.tilesY; ++y)
            for (std::uint32_t x = 0; x < g.tilesX; ++x) {
                const Aabb box = clusterBounds(g, camera.projection, x, y, z);
                auto& list = out[g.index(x, y, z)];
                for (std::uint32_t i : sets.ranged)
                    if (lightMayTouch(lights[i], camera.view, box)) list.push_back(i);
            }
    return out;
}

vec3 surfacePoint(const mat4& projection, int width, int height, int x, int y, float depth) {
    const float distance = projection[3][2] / depth;  // reversed-Z infinite: depth = near / distance
    const float ndcX = (float(x) + 0.5f) / float(width) * 2.0f - 1.0f, ndcY = (float(y) + 0.5f) / float(height) * 2.0f - 1.0f;
    return vec3(ndcX * distance / projection[0][0], ndcY * distance / projection[1][1], -distance);
}

std::vector<std::vector<std::uint32_t>> cullSurfacesOnCpu(const Grid& g, int tileSize, const RenderCamera& camera,
                                                          const std::vector<RenderLight>& lights,
                                                          const std::vector<std::vector<std::uint32_t>>& lists,
                                                          const std::vector<float>& depth) {
    const int tilesX = (g.width + tileSize - 1) / tileSize, tilesY = (g.height + tileSize - 1) / tileSize;
    std::vector<std::vector<std::uint32_t>> out(std::size_t(tilesX) * std::size_t(tilesY));
    std::vector<vec3> points;
    std::vector<std::uint32_t> candidates;
    for (int ty = 0; ty < tilesY; ++ty)
        for (int tx = 0; tx < tilesX; ++tx) {
            points.clear();
            candidates.clear();
            for (int y = ty * tileSize; y < std::min((ty + 1) * tileSize, g.height); ++y)
                for (int x = tx * tileSize; x < std::min((tx + 1) * tileSize, g.width); ++x) {
                    const float d = depth[std::size_t(y) * std::size_t(g.width) + std::size_t(x)];
                    if (d <= 0.0f) continue;
                    const vec3 p = surfacePoint(camera.projection, g.width, g.height, x, y, d);
                    points.push_back(p);
                    const auto& list = lists[clusterAt(g, float(x) + 0.5f, float(y) + 0.5f, -p.z)];
                    candidates.insert(candidates.end(), list.begin(), list.begin() + std::ptrdiff_t(std::min<std::size_t>(list.size(), g.maxPerCluster)));
                }
            std::sort(candidates.begin(), candidates.end());
            candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
            auto& list = out[std::size_t(ty) * std::size_t(tilesX) + std::size_t(tx)];
            if (points.empty()) continue;
            // As the shader: candidates whose (1e-4 wider) sphere meets the points' bounds, within its capacity.
            vec3 lo = points.front(), hi = points.front();
            for (const vec3& p : points) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            std::erase_if(candidates, [&](std::uint32_t i) {
                const vec3 c = vec3(camera.view * vec4(lights[i].position, 1.0f));
                const vec3 toBox = glm::clamp(c, lo, hi) - c;
                return glm::dot(toBox, toBox) >= lights[i].range * lights[i].range * (1.0f + 1e-4f);
            });
            if (candidates.size() > kSurfaceCandidates) {
                list = {kSurfaceFallback};
                continue;
            }
            for (std::uint32_t i : candidates)
                if (std::any_of(points.begin(), points.end(), [&](const vec3& p) { return lightReaches(lights[i], camera.view, p); }))
                    list.push_back(i);
        }
    return out;
}

}  // namespace facet::render::clusters
