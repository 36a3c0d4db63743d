#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/internal/clusters/ClusterCulling.hpp>

namespace facet::render::clusters {
namespace {

// Grows `buffer` to hold `bytes` (never shrinks within a run, so steady frames allocate nothing).
void ensure(gl::Buffer& buffer, std::size_t bytes) {
    bytes = std::max<std::size_t>(bytes, 16);
    if (buffer.size() < bytes) buffer = gl::Buffer::create(bytes, nullptr, true);
}
}  // namespace

void ClusterCulling::prepare(const RenderWorld& world, int width, int height, const ClusterSettings& settings) {
    if (countersPending_) readCounters();  // last frame's, when nobody read them: grows the pool if it overflowed
    width_ = width;
    height_ = height;
    sets_ = splitLights(world.lights);
    grid_ = makeGrid(width, height, settings, world.camera, world.lights, sets_);
    const ClusterUniforms u{{grid_.tilesX, grid_.tilesY, grid_.slices, grid_.maxPerCluster},
                            {grid_.nearPlane, grid_.farPlane, float(grid_.slices) / std::log(grid_.farPlane / grid_.nearPlane),
                             float(grid_.tileSize)},
                            {std::uint32_t(sets_.global.size()), std::uint32_t(sets_.ranged.size()), 0u, 0u},
                            {grid_.surfaceTilesX, std::uint32_t(grid_.surfaceTile), 0u, 0u}};
    // The pool holds what the frame lists; it grows (to twice the need) when a frame overflowed it.
    poolCapacity_ = std::max(poolCapacity_, std::uint32_t(std::clamp<std::uint64_t>(std::uint64_t(grid_.count()) * 4u, 1u << 16, 1u << 28)));
    ClusterUniforms withPool = u;
    withPool.clusterLights.z = poolCapacity_;
    ensure(uniforms_, sizeof withPool);
    uniforms_.update(0, sizeof withPool, &withPool);
    ensure(counts_, std::size_t(grid_.count()) * 8);
    ensure(indices_, std::size_t(poolCapacity_) * 4);
    ensure(global_, sets_.global.size() * 4);
    global_.update(0, sets_.global.size() * 4, sets_.global.data());
    ensure(ranged_, sets_.ranged.size() * 4);
    ranged_.update(0, sets_.ranged.size() * 4, sets_.ranged.data());
    ensure(stats_, 16);
    const std::uint32_t zero[4] = {0, 0, 0, 0};
    stats_.update(0, sizeof zero, zero);
    if (surfaceLists()) {
        surfacePoolCapacity_ = std::max(surfacePoolCapacity_,
                                        std::uint32_t(std::clamp<std::uint64_t>(std::uint64_t(grid_.surfaceTileCount()) * 8u, 1u << 16, 1u << 28)));
        ensure(surfaceRanges_, std::size_t(grid_.surfaceTileCount()) * 8);
        ensure(surfaceIndices_, std::size_t(surfacePoolCapacity_) * 4);
        ensure(surfaceStats_, 16);
        surfaceStats_.update(0, sizeof zero, zero);
    }
}

core::Expected<void> ClusterCulling::cullSurfaces(ShaderLibrary& shaders, const gl::Texture2D& depth) {
    if (!surfaceLists()) return {};
    static constexpr std::string_view kFiles[] = {"surface_cull.comp"};
    const std::vector<std::string> defines{"SURFACE_TILE " + std::to_string(grid_.surfaceTile)};
    auto program = shaders.program(kFiles, defines);
    if (!program) return std::unexpected(program.error());
    gl::bindUniformBuffer(ubo::Clusters, uniforms_);
    gl::bindStorageBuffer(ssbo::ClusterRanges, counts_);
    gl::bindStorageBuffer(ssbo::ClusterIndices, indices_);
    gl::bindStorageBuffer(ssbo::SurfaceRanges, surfaceRanges_);
    gl::bindStorageBuffer(ssbo::SurfaceIndices, surfaceIndices_);
    gl::bindStorageBuffer(ssbo::SurfaceStats, surfaceStats_);
    gl::bindTexture(unit::SceneDepth, depth);
    (*program)->use();
    (*program)->set(0, surfacePoolCapacity_);
    gl::dispatchCompute(grid_.surfaceTilesX, grid_.surfaceTilesY, 1);
    gl::storageBarrier();
    surfaceCountersPending_ = true;
    return {};
}

core::Expected<void> ClusterCulling::cull(ShaderLibrary& shaders) {
    static constexpr std::string_view kFiles[] = {"cluster_cull.comp"};
    const std::vector<std::string> capacity{"CLUSTER_CAPACITY " + std::to_string(grid_.maxPerCluster)};
    auto program = shaders.program(kFiles, capacity);
    if (!program) return std::unexpected(program.error());
    gl::bindUniformBuffer(ubo::Clusters, uniforms_);
    gl::bindStorageBuffer(ssbo::ClusterRanges, counts_);
    gl::bindStorageBuffer(ssbo::ClusterIndices, indices_);
    gl::bindStorageBuffer(ssbo::GlobalLights, global_);
    gl::bindStorageBuffer(ssbo::RangedLights, ranged_);
    gl::bindStorageBuffer(ssbo::ClusterStats, stats_);
    (*program)->use();
    (*program)->set(0, vec2(float(width_), float(height_)));
    gl::dispatchCompute((grid_.tilesX + 3) / 4, (grid_.tilesY + 3) / 4, (grid_.slices + 3) / 4);
    gl::storageBarrier();
    countersPending_ = true;
    return {};
}

void ClusterCulling::bind() const {
    gl::bindUniformBuffer(ubo::Clusters, uniforms_);
    gl::bindStorageBuffer(ssbo::ClusterRanges, counts_);
    gl::bindStorageBuffer(ssbo::ClusterIndices, indices_);
    gl::bindStorageBuffer(ssbo::GlobalLights, global_);
    if (surfaceLists()) {
        gl::bindStorageBuffer(ssbo::SurfaceRanges, surfaceRanges_);
        gl::bindStorageBuffer(ssbo::SurfaceIndices, surfaceIndices_);
    }
}

CullCounters ClusterCulling::readCounters() {
    std::uint32_t s[4] = {0, 0, 0, 0};
    stats_.read(0, sizeof s, s);
    if (s[3] > poolCapacity_) poolCapacity_ = std::uint32_t(std::min<std::uint64_t>(std::uint64_t(s[3]) * 2, 1u << 28));
    countersPending_ = false;
    last_ = {s[0], s[1], s[2], 0, 0, 0};
    if (surfaceCountersPending_) {
        std::uint32_t t[4] = {0, 0, 0, 0};
        surfaceStats_.read(0, sizeof t, t);
        if (t[3] > surfacePoolCapacity_) surfacePoolCapacity_ = std::uint32_t(std::min<std::uint64_t>(std::uint64_t(t[3]) * 2, 1u << 28));
        surfaceCountersPending_ = false;
        last_.surfaceTilesPastCapacity = t[0];
        last_.surfaceTilesPastPool = t[1];
        last_.listedSurfaceEntries = t[2];
    }
    return last_;
}

namespace {
// Per range (offset, count) of an index pool, its entries: the layout froxel and surface lists share. A range
// whose count is kSurfaceFallback reads as {kSurfaceFallback}.
std::vector<std::vector<std::uint32_t>> readPooledLists(const gl::Buffer& rangeBuffer, std::size_t count, const gl::Buffer& pool) {
    std::vector<glm::uvec2> ranges(count);
    std::vector<std::uint32_t> indices(pool.size() / 4);  // the buffer as allocated (the pool may grow later)
    rangeBuffer.read(0, ranges.size() * 8, ranges.data());
    pool.read(0, indices.size() * 4, indices.data());
    std::vector<std::vector<std::uint32_t>> lists(count);
    for (std::size_t c = 0; c < count; ++c) {
        if (ranges[c].y == kSurfaceFallback) {
            lists[c] = {kSurfaceFallback};
            continue;
        }
        const std::size_t begin = std::min<std::size_t>(ranges[c].x, indices.size());
        const std::size_t end = std::min<std::size_t>(begin + ranges[c].y, indices.size());
        lists[c].assign(indices.begin() + std::ptrdiff_t(begin), indices.begin() + std::ptrdiff_t(end));
    }
    return lists;
}
}  // namespace

std::vector<std::vector<std::uint32_t>> ClusterCulling::readLists() const { return readPooledLists(counts_, grid_.count(), indices_); }

std::vector<std::vector<std::uint32_t>> ClusterCulling::readSurfaceLists() const {
    if (!surfaceLists()) return {};
    std::vector<std::vector<std::uint32_t>> lists = readPooledLists(surfaceRanges_, grid_.surfaceTileCount(), surfaceIndices_);
    for (auto& list : lists) std::sort(list.begin(), list.end());  // the shader appends in whatever order invocations find them
    return lists;
}

std::size_t ClusterCulling::bytes() const {
    return uniforms_.size() + counts_.size() + indices_.size() + global_.size() + ranged_.size() + stats_.size() +
           surfaceRanges_.size() + surfaceIndices_.size() + surfaceStats_.size();
}

}  // namespace facet::render::clusters
