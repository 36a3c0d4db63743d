#include <algorithm>
#include <functional>
#include <limits>
#include <optional>

#include <facet/core/Log.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/render/internal/sdf/SdfMath.hpp>

#include "ExtractSdf.hpp"

namespace facet::render {
namespace {

struct Bounds {
    vec3 min{std::numeric_limits<float>::max()}, max{-std::numeric_limits<float>::max()};
    bool unbounded = false;
    bool empty() const { return !unbounded && min.x > max.x; }
    void add(const Bounds& b) {
        unbounded |= b.unbounded;
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
};

// A local box (half extents about the origin for repetition) through a placement into render space.
Bounds transformBox(const vec3& lo, const vec3& hi, const mat4& toRender) {
    Bounds b;
    for (int i = 0; i < 8; ++i) {
        const vec3 c(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
        const vec3 r = vec3(toRender * vec4(c, 1.0f));
        b.min = glm::min(b.min, r);
        b.max = glm::max(b.max, r);
    }
    return b;
}

vec3 repeatExtent(int x, int y, int z, const vec3& spacing) {
    return vec3(float(x - 1), float(y - 1), float(z - 1)) * spacing * 0.5f;
}

GpuSdfMaterial materialOf(const ecs::Material* m) {
    GpuSdfMaterial g;
    const ecs::Material def;
    const ecs::Material& s = m ? *m : def;
    g.baseColor = s.baseColorFactor;
    g.emissive = vec4(s.emissive * s.emissiveStrength, 0.0f);
    g.params = vec4(s.metallic, s.roughness, 0.0f, 0.0f);
    return g;
}

class Compiler {
public:
    Compiler(const ecs::Registry& r, const vec3& origin, SdfScene& out, core::OnceLog* warnings)
        : r_(r), origin_(origin), out_(out), warnings_(warnings) {}

    bool isSdf(ecs::Entity e) const { return r_.has<ecs::SdfShape>(e) || r_.has<ecs::SdfOp>(e); }

    void compileRoot(ecs::Entity e) {
        const std::size_t depthBefore = out_.maxStackDepth;
        depth_ = 0;
        maxDepth_ = 0;
        const Mark start = mark();
        mat4 parent(1.0f);
        parent[3] = vec4(-origin_, 1.0f);  // the world origin in render space
        std::optional<Bounds> bounds = emit(e, parent);
        if (!bounds || bounds->empty()) {
            rollback(start);
            out_.maxStackDepth = depthBefore;
            return;
        }
        GpuSdfRoot root;
        const float big = std::numeric_limits<float>::max();
        root.boundsMin = bounds->unbounded ? vec4(-big, -big, -big, 1.0f) : vec4(bounds->min, 0.0f);
        root.boundsMax = bounds->unbounded ? vec4(big, big, big, 1.0f) : vec4(bounds->max, 0.0f);
        const bool casts = r_.has<ecs::SdfShape>(e) ? r_.get<ecs::SdfShape>(e).castsShadows : r_.get<ecs::SdfOp>(e).castsShadows;
        root.program = glm::uvec4(std::uint32_t(start.program), std::uint32_t(out_.program.size() - start.program),
                                  casts ? 1u : 0u, 0u);
        out_.roots.push_back(root);
        const ecs::WorldTransform* wt = r_.tryGet<ecs::WorldTransform>(e);
        out_.rootEntities.push_back(e.packed());
        out_.rootWorld.push_back(wt && r_.has<ecs::Transform>(e) ? wt->matrix : mat4(1.0f));
        out_.maxStackDepth = std::max(out_.maxStackDepth, maxDepth_);
    }

private:
    // Everything emit() appends, so that a subtree that cannot be drawn leaves no trace.
    struct Mark {
        std::size_t program, nodes, materials, depth, maxDepth;
    };
    Mark mark() const {
        return {out_.program.size(), out_.nodes.size(), out_.materials.size(), depth_, maxDepth_};
    }
    void rollback(const Mark& m) {
        out_.program.resize(m.program);
        out_.nodes.resize(m.nodes);
        out_.materials.resize(m.materials);
        depth_ = m.depth;
        maxDepth_ = m.maxDepth;
    }

    // Render-space placement of e (an entity without a Transform sits at its parent's), or nothing (with a
    // warning) when it cannot be traced.
    std::optional<mat4> placement(ecs::Entity e, const mat4& parent) const {
        const ecs::WorldTransform* wt = r_.tryGet<ecs::WorldTransform>(e);
        mat4 m = parent;
        if (wt && r_.has<ecs::Transform>(e)) {
            m = wt->matrix;
            m[3] = vec4(vec3(m[3]) - origin_, 1.0f);
        }
        if (!isFinite(m)) {
            core::warnOnce(warnings_, "sdf transform " + std::to_string(e.index), "SDF entity " + std::to_string(e.index) + " has a non-finite transform; its shape is not drawn");
            return std::nullopt;
        }
        if (!(sdf::smallestSingularValue(m) > 1e-12f)) {
            core::warnOnce(warnings_, "sdf scale " + std::to_string(e.index), "SDF entity " + std::to_string(e.index) + " has a zero scale; its shape is not drawn");
            return std::nullopt;
        }
        return m;
    }

    std::uint32_t addNode(const mat4& toRender, std::uint32_t kind) {
        GpuSdfNode n;
        n.toRender = toRender;
        n.toLocal = glm::inverse(toRender);
        n.repeat = vec4(1.0f, 1.0f, 1.0f, sdf::smallestSingularValue(toRender));
        n.info.x = kind;
        out_.nodes.push_back(n);
        return std::uint32_t(out_.nodes.size() - 1);
    }

    void push(std::uint32_t opcode, std::uint32_t node) { out_.program.emplace_back(opcode, node); }

    std::optional<Bounds> emit(ecs::Entity e, const mat4& parent) {
        const auto m = placement(e, parent);
        if (!m) return std::nullopt;
        if (const ecs::SdfShape* s = r_.tryGet<ecs::SdfShape>(e)) {
            const std::uint32_t kind = std::uint32_t(s->primitive);
            const std::uint32_t n = addNode(*m, kind);
            GpuSdfNode& node = out_.nodes[n];
            node.params = vec4(s->size, s->rounding);
            node.repeat = vec4(s->repeatSpacing, node.repeat.w);
            node.info.z = sdf::packRepeatCounts(s->repeatX, s->repeatY, s->repeatZ);
            node.info.y = std::uint32_t(out_.materials.size());
            out_.materials.push_back(materialOf(r_.tryGet<ecs::Material>(e)));
            push(kSdfLeaf, n);
            maxDepth_ = std::max(maxDepth_, ++depth_);
            Bounds b;
            vec3 lo, hi;
            if (!sdf::primitiveBounds(kind, s->size, lo, hi)) {
                b.unbounded = true;
                return b;
            }
            const vec3 rep = repeatExtent(s->repeatX, s->repeatY, s->repeatZ, s->repeatSpacing);
            return transformBox(lo - rep, hi + rep, *m);
        }
        const ecs::SdfOp& op = r_.get<ecs::SdfOp>(e);
        std::vector<ecs::Entity> children;
        for (ecs::Entity c : ecs::childrenOf(r_, e))
            if (isSdf(c)) children.push_back(c);
        std::reverse(children.begin(), children.end());  // childrenOf lists the latest attached first
        if (children.empty()) {
            core::warnOnce(warnings_, "sdf op " + std::to_string(e.index), "SdfOp entity " + std::to_string(e.index) + " has no SdfShape or SdfOp children; nothing to draw");
            return std::nullopt;
        }
        const Mark start = mark();
        const std::uint32_t kind = kSdfOperationBase + std::uint32_t(op.operation);
        const std::uint32_t n = addNode(*m, kind);
        out_.nodes[n].params = vec4(op.smoothness, 0.0f, 0.0f, 0.0f);
        out_.nodes[n].repeat = vec4(op.repeatSpacing, out_.nodes[n].repeat.w);
        out_.nodes[n].info.z = sdf::packRepeatCounts(op.repeatX, op.repeatY, op.repeatZ);
        const bool repeated = op.repeatX > 1 || op.repeatY > 1 || op.repeatZ > 1;
        if (repeated) push(kSdfPushPoint, n);
        Bounds total;
        std::size_t emitted = 0;
        const std::uint32_t base = std::uint32_t(op.operation) % 3;
        for (std::size_t k = 0; k < children.size(); ++k) {
            std::optional<Bounds> b = emit(children[k], *m);
            // A subtraction without its first operand, or an intersection missing any, would draw something
            // else entirely (B alone, the rest unbounded by it): the whole operation is dropped instead.
            if (!b && ((base == 1 && k == 0) || base == 2)) {
                rollback(start);
                return std::nullopt;
            }
            if (!b) continue;
            if (emitted == 0) {
                total = *b;
            } else {
                push(kSdfCombine, n);
                --depth_;
                const std::uint32_t o = base;
                if (o == 0) {
                    total.add(*b);  // union: both
                } else if (o == 2 && !b->unbounded) {
                    // intersection: inside both
                    if (total.unbounded) total = *b;
                    else {
                        total.min = glm::max(total.min, b->min);
                        total.max = glm::min(total.max, b->max);
                    }
                }  // subtraction: inside the first
            }
            ++emitted;
        }
        if (repeated) push(kSdfPopPoint, n);
        if (emitted == 0) {
            rollback(start);
            return std::nullopt;
        }
        if (!total.unbounded && !total.empty()) {
            // Smooth blends reach up to k beyond their inputs; repetition copies the subtree across the cells.
            const float grow = op.operation >= ecs::SdfOperation::SmoothUnion ? op.smoothness : 0.0f;
            total.min -= vec3(grow);
            total.max += vec3(grow);
            if (repeated) {
                // Back to the operation's space, widen by the cells, forward again (conservative for rotations).
                const Bounds local = transformBox(total.min, total.max, glm::inverse(*m));
                const vec3 rep = repeatExtent(op.repeatX, op.repeatY, op.repeatZ, op.repeatSpacing);
                total = transformBox(local.min - rep, local.max + rep, *m);
            }
        }
        return total;
    }

    const ecs::Registry& r_;
    vec3 origin_;
    SdfScene& out_;
    core::OnceLog* warnings_;
    std::size_t depth_ = 0, maxDepth_ = 0;
};

}  // namespace

void extractSdf(const ecs::Registry& registry, const vec3& origin, SdfScene& out, core::OnceLog* warnings) {
    Compiler compiler(registry, origin, out, warnings);
    std::vector<ecs::Entity> roots;
    auto consider = [&](ecs::Entity e) {
        const ecs::Entity parent = ecs::parentOf(registry, e);
        if (parent.isNull() || !compiler.isSdf(parent)) roots.push_back(e);
    };
    registry.each<ecs::SdfShape>([&](ecs::Entity e, const ecs::SdfShape&) { consider(e); });
    registry.each<ecs::SdfOp>([&](ecs::Entity e, const ecs::SdfOp&) {
        if (!registry.has<ecs::SdfShape>(e)) consider(e);
    });
    std::sort(roots.begin(), roots.end(), [](ecs::Entity a, ecs::Entity b) { return a.index < b.index; });
    for (ecs::Entity e : roots) compiler.compileRoot(e);
}

}  // namespace facet::render
