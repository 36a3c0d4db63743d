// The viewport panel: the scene rendered by the runtime's renderer at the panel's size from the editor camera,
// picking (the reference tracer's ray query over the same render world), the gizmo, selection boxes and the
// light and camera gizmos, the camera controls and the frame statistics.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <facet/ecs/Hierarchy.hpp>
#include <facet/reference/RayQuery.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>

#include <facet/editor/EditorApp.hpp>
#include "SceneEdits.hpp"

namespace facet::editor {
namespace {

render::ExtractSettings viewSettings(const EditorCamera& camera, float aspect, core::OnceLog* warnings) {
    render::ExtractSettings settings;
    settings.aspect = aspect;
    settings.warnings = warnings;
    settings.view = render::ExtractSettings::View{camera.world(), camera.verticalFov, camera.nearPlane};
    return settings;
}

// What the ray query depends on: the draws (matrices, meshes, entities) and the SDF programs (FNV-1a).
std::uint64_t pickSignature(const render::RenderWorld& w) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    };
    mix(w.draws.model.data(), w.draws.model.size() * sizeof(mat4));
    mix(w.draws.mesh.data(), w.draws.mesh.size() * sizeof(MeshHandle));
    mix(w.draws.entity.data(), w.draws.entity.size() * sizeof(std::uint64_t));
    mix(w.sdf.nodes.data(), w.sdf.nodes.size() * sizeof(w.sdf.nodes[0]));
    mix(w.sdf.program.data(), w.sdf.program.size() * sizeof(w.sdf.program[0]));
    mix(w.sdf.rootEntities.data(), w.sdf.rootEntities.size() * sizeof(std::uint64_t));
    return h;
}

}  // namespace

core::Expected<void> EditorApp::renderViewport(int width, int height) {
    render::Renderer& renderer = app_->renderer();
    if (width != renderer.width() || height != renderer.height())
        if (auto r = renderer.resize(width, height); !r) return r;
    const render::RenderWorld world = render::extractRenderWorld(
        registry(), viewSettings(camera_, float(width) / float(height), &app_->engine().frameWarnings()));
    auto stats = renderer.render(world, assets());
    if (!stats) return std::unexpected(stats.error());
    lastStats_ = *stats;
    for (const auto& p : stats->passes)
        if (p.gpuMs >= 0.0) lastGpuMs_[p.name] = p.gpuMs;  // pipelined results arrive a few frames late
    return {};
}

void EditorApp::pick(glm::vec2 pixel, bool add) {
    // The render world the frame draws, traced: what is seen is what is picked, meshes and SDFs alike. It is
    // extracted with its origin at the world's (a view at the identity), so that it does not change with the
    // camera, and the ray query (a BVH over its triangles: about 0.45 s per million on the 2-core machine,
    // facet_pick_bench) is built again only when the extracted draws or SDF trees differ from the last pick's.
    render::ExtractSettings atOrigin;
    atOrigin.warnings = &app_->engine().frameWarnings();
    atOrigin.view = render::ExtractSettings::View{glm::mat4(1.0f), camera_.verticalFov, camera_.nearPlane};
    auto world = std::make_unique<render::RenderWorld>(render::extractRenderWorld(registry(), atOrigin));
    const std::uint64_t signature = pickSignature(*world) ^ assets().id();
    if (!pickQuery_ || signature != pickSignature_) {
        pickWorld_ = std::move(world);  // the query points into the world's materials: it lives as long
        pickQuery_ = std::make_unique<reference::RayQuery>(*pickWorld_, assets());
        pickSignature_ = signature;
        ++pickBuilds_;
    }
    const Ray ray = camera_.ray(pixel, viewport_.size);
    const auto hit = pickQuery_->cast(glm::dvec3(ray.origin - pickWorld_->origin), glm::dvec3(ray.direction));
    if (!hit || hit->entity == 0) {
        if (!add) selection_.clear();
        return;
    }
    const ecs::Entity e{std::uint32_t(hit->entity & 0xffffffffu), std::uint32_t(hit->entity >> 32)};
    select(e, add);
}

void EditorApp::drawViewport(double dt) {
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int width = std::max(int(avail.x), 16), height = std::max(int(avail.y), 16);
    if (pendingPath_) {
        render::RendererSettings next = app_->settings().renderer;
        next.path = *pendingPath_;
        next.width = width;
        next.height = height;
        pendingPath_.reset();
        if (auto made = app_->replaceRenderer(next); !made) showError("render path: " + made.error().toString());
        lastGpuMs_.clear();
    }
    if (auto rendered = renderViewport(width, height); !rendered) showError("render: " + rendered.error().toString());
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    viewport_ = ViewportRect{{origin.x, origin.y}, {float(width), float(height)}};
    // The display image's rows run bottom-up: flip V.
    ImGui::Image(reinterpret_cast<ImTextureID>(std::uintptr_t(app_->renderer().displayTexture())), ImVec2(float(width), float(height)),
                 ImVec2(0, 1), ImVec2(1, 0));
    remember("viewport");
    viewportHovered_ = ImGui::IsItemHovered();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    drawSelectionOverlays(draw);

    // The gizmo first: a press on a handle is the gizmo's, not a pick.
    bool gizmoBusy = false;
    const std::vector<ecs::Entity> selected = selection();
    if (!selected.empty() && !playing()) {
        const ecs::Entity e = selected.front();
        if (const ecs::Transform* local = registry().tryGet<ecs::Transform>(e)) {
            const glm::mat4 parentWorld = parentWorldOf(registry(), e);
            const bool wasDragging = gizmo_.dragging();
            const auto moved = gizmo_.update(camera_, viewport_, parentWorld, *local, draw, viewportHovered_);
            if (moved) setTransform(registry(), *history_, e, *moved, "gizmo:" + std::to_string(history_->recordedId(e).packed()));
            gizmoBusy = gizmo_.hovered() || gizmo_.dragging() || wasDragging;
        }
    }
    if (viewportHovered_ && !gizmoBusy) viewportInput(dt);

    // Statistics over the image's top-left corner.
    ImGui::SetCursorScreenPos(ImVec2(origin.x + 6, origin.y + 4));
    ImGui::Text("%dx%d | %zu draws | %zu lights | %zu variants | %s%s", width, height, lastStats_.drawCount, lastStats_.lightCount,
                lastStats_.shaderVariants, gizmo_.space == GizmoSpace::World ? "world" : "local", gizmo_.snap.enabled ? " snap" : "");
    // The render path, over the image's top-right corner: a new renderer on the chosen path.
    const float comboWidth = 110.0f;
    ImGui::SetCursorScreenPos(ImVec2(origin.x + float(width) - comboWidth - 6, origin.y + 4));
    ImGui::SetNextItemWidth(comboWidth);
    const char* paths[] = {"Forward", "Forward+", "Deferred"};
    const int path = int(app_->settings().renderer.path);
    const bool open = ImGui::BeginCombo("##path", paths[path]);
    remember("viewport.path");
    if (open) {
        for (int i = 0; i < 3; ++i) {
            // Switched next frame: this frame's draw list still shows the current renderer's image.
            if (ImGui::Selectable(paths[i], i == path) && i != path) pendingPath_ = render::RenderPath(i);
            remember(std::string("viewport.path.") + paths[i]);
        }
        ImGui::EndCombo();
    }
    if (options_.timings) {
        ImGui::SetCursorScreenPos(ImVec2(origin.x + 6, origin.y + 4 + ImGui::GetTextLineHeightWithSpacing()));
        double gpu = 0.0;
        for (const auto& [name, ms] : lastGpuMs_) gpu += ms;
        ImGui::Text("cpu %.2f ms | gpu %.2f ms over %zu passes", lastStats_.cpuMs, gpu, lastGpuMs_.size());
    }
}

void EditorApp::viewportInput(double dt) {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse = glm::vec2(io.MousePos.x, io.MousePos.y) - viewport_.origin;
    const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyAlt) pick(mouse, io.KeyCtrl);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) || (io.KeyAlt && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)))
        camera_.orbit(delta);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) camera_.pan(delta, viewport_.size.y);
    if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        // Fly: WASD (and E/Q up and down) while the right button is held, faster with Shift.
        const float speed = float(dt) * std::max(camera_.distance, 1.0f) * (io.KeyShift ? 3.0f : 1.0f);
        glm::vec3 move(0.0f);
        if (io.KeysDown[GLFW_KEY_W]) move.z -= speed;
        if (io.KeysDown[GLFW_KEY_S]) move.z += speed;
        if (io.KeysDown[GLFW_KEY_A]) move.x -= speed;
        if (io.KeysDown[GLFW_KEY_D]) move.x += speed;
        if (io.KeysDown[GLFW_KEY_E]) move.y += speed;
        if (io.KeysDown[GLFW_KEY_Q]) move.y -= speed;
        camera_.fly(move);
    }
}

void EditorApp::drawSelectionOverlays(ImDrawList* draw) {
    const ecs::Registry& r = registry();
    auto line = [&](glm::vec3 a, glm::vec3 b, ImU32 colour) {
        glm::vec2 pa, pb;
        if (!camera_.project(a, viewport_.size, pa) || !camera_.project(b, viewport_.size, pb)) return;
        pa += viewport_.origin;
        pb += viewport_.origin;
        draw->AddLine(ImVec2(pa.x, pa.y), ImVec2(pb.x, pb.y), colour, 1.5f);
    };
    auto circle = [&](glm::vec3 centre, glm::vec3 u, glm::vec3 v, float radius, ImU32 colour) {
        constexpr int kSegments = 48;
        for (int i = 0; i < kSegments; ++i) {
            const float a0 = 6.2831853f * float(i) / kSegments, a1 = 6.2831853f * float(i + 1) / kSegments;
            line(centre + (u * std::cos(a0) + v * std::sin(a0)) * radius, centre + (u * std::cos(a1) + v * std::sin(a1)) * radius, colour);
        }
    };
    const ImU32 outline = IM_COL32(255, 160, 30, 255), lightColour = IM_COL32(255, 230, 120, 200), cameraColour = IM_COL32(200, 200, 255, 200);
    for (ecs::Entity e : selection()) {
        if (const auto box = worldBox(r, assets(), e)) {
            const auto& c = *box;
            for (int i = 0; i < 8; ++i)
                for (int bit = 1; bit < 8; bit <<= 1)
                    if (!(i & bit)) line(c[std::size_t(i)], c[std::size_t(i | bit)], outline);
        }
        const ecs::WorldTransform* w = r.tryGet<ecs::WorldTransform>(e);
        if (!w) continue;
        const glm::vec3 p(w->matrix[3]);
        const glm::vec3 x = glm::normalize(glm::vec3(w->matrix[0])), y = glm::normalize(glm::vec3(w->matrix[1]));
        const glm::vec3 forward = -glm::normalize(glm::vec3(w->matrix[2]));
        if (const ecs::Light* l = r.tryGet<ecs::Light>(e)) {
            const float reach = l->range > 0.0f ? l->range : 1.0f;  // unlimited: a 1 m marker
            if (l->type == ecs::LightType::Point) {
                circle(p, x, y, reach, lightColour);
                circle(p, x, forward, reach, lightColour);
                circle(p, y, forward, reach, lightColour);
            } else if (l->type == ecs::LightType::Spot) {
                const float radius = reach * std::tan(l->outerConeAngle);
                const glm::vec3 end = p + forward * reach;
                circle(end, x, y, radius, lightColour);
                for (int i = 0; i < 4; ++i) {
                    const float a = 1.5707963f * float(i);
                    line(p, end + (x * std::cos(a) + y * std::sin(a)) * radius, lightColour);
                }
            } else {
                line(p, p + forward * 2.0f, lightColour);
                circle(p, x, y, 0.25f, lightColour);
            }
        }
        if (const ecs::Camera* cam = r.tryGet<ecs::Camera>(e)) {
            // The frustum to 2 m, at the viewport's aspect (the game's window decides the real one).
            const float depth = 2.0f, h = depth * std::tan(cam->verticalFov * 0.5f), wv = h * viewport_.size.x / viewport_.size.y;
            const glm::vec3 centre = p + forward * depth;
            const glm::vec3 corners[4] = {centre + x * wv + y * h, centre - x * wv + y * h, centre - x * wv - y * h, centre + x * wv - y * h};
            for (int i = 0; i < 4; ++i) {
                line(p, corners[i], cameraColour);
                line(corners[i], corners[(i + 1) % 4], cameraColour);
            }
        }
    }
}

}  // namespace facet::editor
