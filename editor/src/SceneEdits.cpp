#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unordered_set>

#include <glm/gtc/quaternion.hpp>

#include <facet/content/GltfExporter.hpp>
#include <facet/core/Math.hpp>
#include <facet/content/GltfImporter.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Prefab.hpp>

#include "SceneEdits.hpp"

namespace facet::editor {
namespace {

glm::mat4 worldOf(const ecs::Registry& r, ecs::Entity e) {
    const ecs::WorldTransform* w = r.tryGet<ecs::WorldTransform>(e);
    return w ? w->matrix : glm::mat4(1.0f);
}

bool isAncestor(const ecs::Registry& r, ecs::Entity ancestor, ecs::Entity e) {
    for (ecs::Entity p = ecs::parentOf(r, e); !p.isNull(); p = ecs::parentOf(r, p))
        if (p == ancestor) return true;
    return false;
}

// The roots among `entities`: those with no ancestor in the list (each subtree once).
std::vector<ecs::Entity> topmost(const ecs::Registry& r, const std::vector<ecs::Entity>& entities) {
    std::vector<ecs::Entity> roots;
    for (ecs::Entity e : entities) {
        if (!r.valid(e)) continue;
        const bool inner = std::any_of(entities.begin(), entities.end(), [&](ecs::Entity o) { return o != e && isAncestor(r, o, e); });
        if (!inner && std::find(roots.begin(), roots.end(), e) == roots.end()) roots.push_back(e);
    }
    return roots;
}

}  // namespace

ecs::Transform decompose(const glm::mat4& m) {
    ecs::Transform t;
    t.translation = glm::vec3(m[3]);
    glm::vec3 cols[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
    for (int i = 0; i < 3; ++i) t.scale[i] = glm::length(cols[i]);
    if (glm::determinant(glm::mat3(m)) < 0.0f) t.scale.x = -t.scale.x;
    for (int i = 0; i < 3; ++i)
        if (t.scale[i] != 0.0f) cols[i] /= t.scale[i];
    t.rotation = glm::normalize(glm::quat_cast(glm::mat3(cols[0], cols[1], cols[2])));
    return t;
}

ecs::Entity createEntity(ecs::Registry& registry, History& history, const std::string& name, ecs::Entity parent) {
    EditRecorder rec(history, registry, "Create " + name);
    const ecs::Entity e = registry.create();
    registry.emplace<ecs::Name>(e, ecs::Name{name});
    registry.emplace<ecs::Transform>(e);
    if (registry.valid(parent)) ecs::setParent(registry, e, parent);
    rec.created(e);
    rec.commit();
    return e;
}

void deleteSubtrees(ecs::Registry& registry, History& history, const std::vector<ecs::Entity>& roots) {
    const auto top = topmost(registry, roots);
    if (top.empty()) return;
    EditRecorder rec(history, registry, top.size() == 1 ? "Delete" : "Delete " + std::to_string(top.size()) + " entities");
    for (ecs::Entity root : top) rec.touchSubtree(root);
    for (ecs::Entity root : top) ecs::destroyRecursive(registry, root);
    rec.commit();
}

std::vector<ecs::Entity> duplicateSubtrees(ecs::Registry& registry, History& history, const std::vector<ecs::Entity>& roots) {
    const auto top = topmost(registry, roots);
    std::vector<ecs::Entity> copies;
    if (top.empty()) return copies;
    EditRecorder rec(history, registry, "Duplicate");
    for (ecs::Entity root : top) {
        const ecs::Entity copy = ecs::instantiate(registry, root, ecs::parentOf(registry, root));
        if (copy.isNull()) continue;
        if (ecs::Name* n = registry.tryGet<ecs::Name>(copy)) n->value += " copy";
        for (ecs::Entity e : subtreeInOrder(registry, copy)) rec.created(e);
        copies.push_back(copy);
    }
    rec.commit();
    return copies;
}

bool reparentKeepingWorld(ecs::Registry& registry, History& history, ecs::Entity child, ecs::Entity parent) {
    if (!registry.valid(child) || (!parent.isNull() && !registry.valid(parent))) return false;
    if (parent == child || (!parent.isNull() && isAncestor(registry, child, parent))) return false;
    if (ecs::parentOf(registry, child) == parent) return true;
    ecs::updateWorldTransforms(registry);
    const glm::mat4 world = worldOf(registry, child);
    // The frame the child's transform will be relative to: the new parent's, or its nearest transformed ancestor's.
    const glm::mat4 parentWorld = parent.isNull() ? glm::mat4(1.0f)
                                  : registry.has<ecs::WorldTransform>(parent) ? worldOf(registry, parent)
                                                                               : parentWorldOf(registry, parent);
    if (std::abs(glm::determinant(glm::mat3(parentWorld))) < 1e-12f) return false;  // a zero-scale parent: no local transform keeps the pose
    EditRecorder rec(history, registry, "Reparent");
    rec.touch(child);
    if (!ecs::setParent(registry, child, parent)) return false;
    if (registry.has<ecs::Transform>(child)) registry.patch<ecs::Transform>(child, [&](ecs::Transform& t) { t = decompose(glm::inverse(parentWorld) * world); });
    rec.commit();
    ecs::updateWorldTransforms(registry);
    return true;
}

void setTransform(ecs::Registry& registry, History& history, ecs::Entity e, const ecs::Transform& t, const std::string& mergeKey) {
    if (!registry.valid(e)) return;
    EditRecorder rec(history, registry, "Transform", mergeKey);
    rec.touch(e);
    if (registry.has<ecs::Transform>(e)) registry.patch<ecs::Transform>(e, [&](ecs::Transform& v) { v = t; });
    else registry.emplace<ecs::Transform>(e, t);
    rec.commit();
}

core::Expected<ecs::Entity> importModel(ecs::Registry& registry, content::AssetCache& assets, History& history,
                                        const std::string& path, bool asReference, const std::string& scenePath) {
    auto imported = content::importGltf(path, registry, assets);
    if (!imported) return std::unexpected(imported.error());
    EditRecorder rec(history, registry, std::string(asReference ? "Reference " : "Import ") + std::filesystem::path(path).filename().string());
    const ecs::Entity root = registry.create();
    registry.emplace<ecs::Name>(root, ecs::Name{std::filesystem::path(path).stem().string()});
    registry.emplace<ecs::Transform>(root);
    if (asReference) {
        // The source as the scene file will name it: relative to the scene's directory (the working directory
        // while the scene is unsaved).
        const std::filesystem::path base = scenePath.empty() ? std::filesystem::current_path()
                                                             : std::filesystem::absolute(scenePath).parent_path();
        const std::string source = std::filesystem::absolute(path).lexically_relative(base).generic_string();
        registry.emplace<ecs::SceneInstance>(root, ecs::SceneInstance{source});
        for (ecs::Entity e : imported->entities) registry.emplace<ecs::Instanced>(e, ecs::Instanced{root});
    }
    for (ecs::Entity r : imported->roots) ecs::setParent(registry, r, root);
    for (ecs::Entity e : subtreeInOrder(registry, root)) rec.created(e);
    rec.commit();
    ecs::updateWorldTransforms(registry);
    return root;
}

core::Expected<void> exportSubtrees(const std::string& path, const ecs::Registry& registry, const content::AssetCache& assets,
                                    const std::vector<ecs::Entity>& roots) {
    const auto top = topmost(registry, roots);
    if (top.empty()) return core::fail(path, "", "nothing selected to export");
    // A scratch registry with copies of the subtrees (the same asset handles: one cache serves both).
    ecs::Registry scratch;
    for (ecs::Entity root : top) {
        std::unordered_map<std::uint64_t, ecs::Entity> copyOf;
        ecs::forEachInSubtree(registry, root, [&](ecs::Entity src) {
            const ecs::Entity copy = scratch.create();
            copyOf[src.packed()] = copy;
            ecs::copyComponents(registry, src, scratch, copy);
            if (src == root) {
                const ecs::Transform t = decompose(worldOf(registry, root));
                if (scratch.has<ecs::Transform>(copy)) scratch.get<ecs::Transform>(copy) = t;
                else scratch.emplace<ecs::Transform>(copy, t);
            } else {
                ecs::setParent(scratch, copy, copyOf.at(ecs::parentOf(registry, src).packed()));
            }
        });
    }
    ecs::updateWorldTransforms(scratch);
    return content::exportGltf(path, scratch, assets);
}

std::vector<ecs::Entity> allEntities(const ecs::Registry& registry) {
    std::vector<ecs::Entity> all;
    registry.eachEntity([&](ecs::Entity e) { all.push_back(e); });
    return all;
}

std::vector<EntityChange> captureWorld(const ecs::Registry& registry, const History& history) {
    std::vector<EntityChange> world;
    // Parents before children, so re-created subtrees link in order.
    ecs::forEachByDepth(registry, [&](ecs::Entity e, std::uint32_t) {
        world.push_back(EntityChange{history.recordedId(e), history.capture(e), std::nullopt});
    });
    std::unordered_set<std::uint64_t> seen;
    for (const EntityChange& c : world) seen.insert(c.entity.packed());
    registry.eachEntity([&](ecs::Entity e) {  // entities outside the hierarchy
        const ecs::Entity id = history.recordedId(e);
        if (seen.insert(id.packed()).second) world.push_back(EntityChange{id, history.capture(e), std::nullopt});
    });
    return world;
}

void restoreWorld(ecs::Registry& registry, History& history, const std::vector<EntityChange>& world) {
    std::unordered_set<std::uint64_t> kept;
    for (const EntityChange& c : world)
        if (const ecs::Entity e = history.resolve(c.entity); !e.isNull()) kept.insert(e.packed());
    std::vector<ecs::Entity> spawned;
    registry.eachEntity([&](ecs::Entity e) {
        if (!kept.count(e.packed())) spawned.push_back(e);
    });
    for (ecs::Entity e : spawned)
        if (registry.valid(e)) registry.destroy(e);
    history.apply(world, false);
}

std::optional<std::array<glm::vec3, 8>> worldBox(const ecs::Registry& registry, const content::AssetCache& assets, ecs::Entity e) {
    glm::vec3 lo, hi;
    if (const ecs::MeshRenderer* m = registry.tryGet<ecs::MeshRenderer>(e)) {
        const content::MeshAsset* mesh = assets.mesh(m->mesh);
        if (!mesh || mesh->data.positions.empty()) return std::nullopt;
        const content::Bounds b = mesh->data.bounds();
        lo = b.min;
        hi = b.max;
    } else if (const ecs::SdfShape* s = registry.tryGet<ecs::SdfShape>(e)) {
        // The primitive's extent in its own frame (sphere: radius size.x; the others fit in +-max(size)).
        const float r = s->primitive == ecs::SdfPrimitive::Sphere ? s->size.x : std::max({s->size.x, s->size.y, s->size.z});
        const glm::vec3 extent = s->primitive == ecs::SdfPrimitive::Box || s->primitive == ecs::SdfPrimitive::RoundedBox ? s->size : glm::vec3(r);
        const glm::vec3 cells = glm::vec3(s->repeatX - 1, s->repeatY - 1, s->repeatZ - 1) * s->repeatSpacing * 0.5f;
        lo = -extent - cells;
        hi = extent + cells;
    } else {
        return std::nullopt;
    }
    const glm::mat4 w = worldOf(registry, e);
    std::array<glm::vec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        corners[std::size_t(i)] = glm::vec3(w * glm::vec4(c, 1.0f));
    }
    return corners;
}

std::optional<std::pair<glm::vec3, float>> boundingSphere(const ecs::Registry& registry, const content::AssetCache& assets,
                                                          const std::vector<ecs::Entity>& entities) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (ecs::Entity root : entities)
        ecs::forEachInSubtree(registry, root, [&](ecs::Entity e) {
            if (registry.has<ecs::Light>(e) && !registry.has<ecs::MeshRenderer>(e)) return;  // a light's position is not its extent
            if (const auto box = worldBox(registry, assets, e)) {
                for (const glm::vec3& c : *box) lo = glm::min(lo, c), hi = glm::max(hi, c);
                any = true;
            } else if (registry.has<ecs::WorldTransform>(e) && e == root) {
                const glm::vec3 p(worldOf(registry, e)[3]);
                lo = glm::min(lo, p - 0.5f), hi = glm::max(hi, p + 0.5f);
                any = true;
            }
        });
    if (!any || !isFinite(lo) || !isFinite(hi)) return std::nullopt;
    return std::make_pair((lo + hi) * 0.5f, std::max(glm::length(hi - lo) * 0.5f, 0.05f));
}

EditorCamera cameraFromScene(const ecs::Registry& registry) {
    EditorCamera camera;
    std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
    registry.each<ecs::Camera, ecs::WorldTransform>([&](ecs::Entity e, const ecs::Camera& c, const ecs::WorldTransform& w) {
        if (e.index >= best) return;
        best = e.index;
        const glm::vec3 eye(w.matrix[3]);
        const glm::vec3 forward = glm::normalize(-glm::vec3(w.matrix[2]));
        if (!isFinite(eye) || !isFinite(forward)) return;  // extraction skips it too
        camera.yaw = std::atan2(-forward.x, -forward.z);
        camera.pitch = std::asin(std::clamp(forward.y, -1.0f, 1.0f));
        camera.distance = std::isfinite(c.focusDistance) ? std::clamp(c.focusDistance, 0.5f, 100.0f) : 8.0f;
        camera.target = eye + forward * camera.distance;
        if (std::isfinite(c.verticalFov) && c.verticalFov > 0.0f && c.verticalFov < 3.1f) camera.verticalFov = c.verticalFov;
        if (std::isfinite(c.nearPlane) && c.nearPlane > 0.0f) camera.nearPlane = c.nearPlane;
    });
    return camera;
}

}  // namespace facet::editor
