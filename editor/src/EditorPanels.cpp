// The editor's panels (the viewport's are in ViewportPanel.cpp). They tile the window: the menu bar and file bar
// on top, the hierarchy over the history on the left, the inspector on the right, the viewport in between.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <unordered_set>

#include <facet/ecs/Hierarchy.hpp>

#include <facet/editor/EditorApp.hpp>
#include "Inspector.hpp"
#include "SceneEdits.hpp"

namespace facet::editor {
namespace {

constexpr ImGuiWindowFlags kPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;
constexpr const char* kEntityPayload = "FACET_ENTITY";

std::string nameOf(const ecs::Registry& r, ecs::Entity e) {
    const ecs::Name* n = r.tryGet<ecs::Name>(e);
    return n && !n->value.empty() ? n->value : "entity " + std::to_string(e.index);
}

bool contains(const std::string& text, const std::string& needle) {
    if (needle.empty()) return true;
    auto lower = [](std::string s) {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        return s;
    };
    return lower(text).find(lower(needle)) != std::string::npos;
}

// The entities the filter shows: those whose name matches and their ancestors (one pass per frame).
std::unordered_set<std::uint64_t> filtered(const ecs::Registry& r, const std::string& filter) {
    std::unordered_set<std::uint64_t> shown;
    r.eachEntity([&](ecs::Entity e) {
        if (!contains(nameOf(r, e), filter)) return;
        for (ecs::Entity a = e; !a.isNull() && shown.insert(a.packed()).second; a = ecs::parentOf(r, a)) {
        }
    });
    return shown;
}

// Levels opened by default; deeper ones open on a click (a 100,000-deep chain is not drawn, or recursed, at once).
constexpr int kOpenLevels = 12;

}  // namespace

void EditorApp::drawUi(double dt) {
    handleShortcuts();
    drawMenu();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float menu = ImGui::GetFrameHeight();
    const float bar = ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().WindowPadding.y * 2.0f;
    const float top = menu + bar;
    const float left = std::max(220.0f, display.x * 0.2f), right = std::max(260.0f, display.x * 0.25f);
    const float body = display.y - top;

    ImGui::SetNextWindowPos(ImVec2(0, menu));
    ImGui::SetNextWindowSize(ImVec2(display.x, bar));
    ImGui::Begin("File bar", nullptr, kPanel | ImGuiWindowFlags_NoTitleBar);
    drawFileBar();
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(left, body * 0.62f));
    ImGui::Begin("Hierarchy", nullptr, kPanel);
    drawHierarchy();
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(0, top + body * 0.62f));
    ImGui::SetNextWindowSize(ImVec2(left, body * 0.38f));
    ImGui::Begin("History", nullptr, kPanel);
    drawHistory();
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(display.x - right, top));
    ImGui::SetNextWindowSize(ImVec2(right, body));
    ImGui::Begin("Inspector", nullptr, kPanel);
    drawInspector();
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(left, top));
    ImGui::SetNextWindowSize(ImVec2(display.x - left - right, body));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 2));
    ImGui::Begin("Viewport", nullptr, kPanel | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::PopStyleVar();
    drawViewport(dt);
    ImGui::End();

    drawDialogs();
    // A drag (gizmo, field) is one undo step until nothing is being dragged any more.
    if (!ImGui::IsAnyItemActive() && !gizmo_.dragging()) history_->closeMerge();
}

void EditorApp::handleShortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;  // typing into a field: keys are text
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (io.KeyCtrl && pressed(GLFW_KEY_Z)) io.KeyShift ? redo() : undo();
    if (io.KeyCtrl && pressed(GLFW_KEY_Y)) redo();
    if (io.KeyCtrl && pressed(GLFW_KEY_S)) saveScene(pathBuffer_);
    if (io.KeyCtrl && pressed(GLFW_KEY_D) && !playing()) duplicateSelection();
    if (pressed(GLFW_KEY_DELETE) && !playing()) deleteSelection();
    if (!io.KeyCtrl && pressed(GLFW_KEY_F)) frameSelection();
    if (!io.KeyCtrl && !ImGui::IsMouseDown(ImGuiMouseButton_Right)) {  // right button held: WASD fly
        if (pressed(GLFW_KEY_W)) gizmo_.mode = GizmoMode::Translate;
        if (pressed(GLFW_KEY_E)) gizmo_.mode = GizmoMode::Rotate;
        if (pressed(GLFW_KEY_R)) gizmo_.mode = GizmoMode::Scale;
        if (pressed(GLFW_KEY_Q)) gizmo_.space = gizmo_.space == GizmoSpace::World ? GizmoSpace::Local : GizmoSpace::World;
    }
    if (io.KeyCtrl && pressed(GLFW_KEY_Q)) requestQuit();
}

void EditorApp::drawMenu() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open", nullptr, false, pathBuffer_[0] != 0)) openScene(pathBuffer_);
        if (ImGui::MenuItem("Save", "Ctrl+S")) saveScene(pathBuffer_);
        if (ImGui::BeginMenu("Open recent", !recent_.empty())) {
            std::optional<std::string> picked;  // opened after the loop: opening reorders the list
            for (const std::string& r : recent_)
                if (ImGui::MenuItem(r.c_str())) picked = r;
            if (picked) {
                std::strncpy(pathBuffer_, picked->c_str(), sizeof pathBuffer_ - 1);
                openScene(*picked);
            }
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, history_->canUndo() && !playing())) undo();
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, history_->canRedo() && !playing())) redo();
        ImGui::Separator();
        if (ImGui::MenuItem("New entity", nullptr, false, !playing())) createEntity("Entity");
        if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, !selection_.empty() && !playing())) duplicateSelection();
        if (ImGui::MenuItem("Delete", "Del", false, !selection_.empty() && !playing())) deleteSelection();
        ImGui::EndMenu();
    }
    ImGui::Separator();
    ImGui::TextUnformatted(title().c_str());
    ImGui::EndMainMenuBar();
}

void EditorApp::drawFileBar() {
    ImGui::SetNextItemWidth(std::max(160.0f, ImGui::GetContentRegionAvail().x * 0.35f));
    ImGui::InputTextWithHint("##path", "scene.json, model.glb or a built-in scene", pathBuffer_, sizeof pathBuffer_);
    remember("file.path");
    auto button = [&](const char* label, const char* id) {
        ImGui::SameLine();
        const bool clicked = ImGui::Button(label);
        remember(id);
        return clicked;
    };
    const std::string path = pathBuffer_;
    if (button("Open", "file.open")) openScene(path);
    if (button("Save", "file.save")) saveScene(path);
    if (button("Import", "file.import")) importGltf(path, false);
    if (button("Reference", "file.reference")) importGltf(path, true);
    if (button("Export", "file.export")) exportGltf(path, false);
    if (button("Export selection", "file.export_selection")) exportGltf(path, true);
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    if (button(playing() ? "Stop" : "Play", "play")) playing() ? stop() : play();
    ImGui::SameLine();
    ImGui::TextDisabled("%s", status_.c_str());
}

void EditorApp::drawHierarchy() {
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputTextWithHint("##filter", "filter by name", filterBuffer_, sizeof filterBuffer_);
    remember("hierarchy.filter");
    if (ImGui::SmallButton("+ Entity") && !playing()) createEntity("Entity");
    remember("hierarchy.create");
    ImGui::Separator();
    ImGui::BeginChild("tree");
    const std::string filter = filterBuffer_;
    const std::unordered_set<std::uint64_t> shown = filter.empty() ? std::unordered_set<std::uint64_t>{} : filtered(registry(), filter);
    std::vector<ecs::Entity> roots;
    registry().eachEntity([&](ecs::Entity e) {
        if (ecs::parentOf(registry(), e).isNull()) roots.push_back(e);
    });
    for (ecs::Entity e : roots) drawHierarchyNode(e, filter.empty() ? nullptr : &shown, 0);
    // Dropping below the tree makes the dragged entity a root.
    ImGui::Dummy(ImVec2(ImGui::GetContentRegionAvail().x, std::max(ImGui::GetContentRegionAvail().y, 20.0f)));
    remember("hierarchy.root_drop");
    if (ImGui::BeginDragDropTarget()) {
        if (const ImGuiPayload* p = ImGui::AcceptDragDropPayload(kEntityPayload)) {
            ecs::Entity dragged;
            std::memcpy(&dragged, p->Data, sizeof dragged);
            if (!playing()) reparent(dragged, ecs::kNullEntity);
        }
        ImGui::EndDragDropTarget();
    }
    ImGui::EndChild();
}

void EditorApp::drawHierarchyNode(ecs::Entity e, const std::unordered_set<std::uint64_t>* shown, int depth) {
    ecs::Registry& r = registry();
    if (shown && !shown->count(e.packed())) return;
    const std::vector<ecs::Entity> children = ecs::childrenOf(r, e);
    const std::vector<ecs::Entity> selected = selection();
    const bool isSelected = std::find(selected.begin(), selected.end(), e) != selected.end();
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (depth < kOpenLevels) flags |= ImGuiTreeNodeFlags_DefaultOpen;
    if (children.empty()) flags |= ImGuiTreeNodeFlags_Leaf;
    if (isSelected) flags |= ImGuiTreeNodeFlags_Selected;
    const std::string name = nameOf(r, e);
    const std::string id = "hierarchy." + name;
    bool open = false;
    if (renaming_ == history_->recordedId(e)) {
        open = ImGui::TreeNodeEx(reinterpret_cast<void*>(std::uintptr_t(e.packed())), flags, "%s", "");
        ImGui::SameLine();
        if (renameFocus_) ImGui::SetKeyboardFocusHere();  // once: asked every frame it would never let go
        renameFocus_ = false;
        if (ImGui::InputText("##rename", renameBuffer_, sizeof renameBuffer_,
                             ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
            EditRecorder rec(*history_, r, "Rename");
            rec.touch(e);
            if (r.has<ecs::Name>(e)) r.patch<ecs::Name>(e, [&](ecs::Name& n) { n.value = renameBuffer_; });
            else r.emplace<ecs::Name>(e, ecs::Name{renameBuffer_});
            rec.commit();
            renaming_ = ecs::kNullEntity;
        } else if (ImGui::IsItemDeactivated()) {
            renaming_ = ecs::kNullEntity;  // Escape or a click elsewhere: no change
        }
        remember("hierarchy.rename");
    } else {
        open = ImGui::TreeNodeEx(reinterpret_cast<void*>(std::uintptr_t(e.packed())), flags, "%s", name.c_str());
        remember(id);
        if (ImGui::IsItemClicked(ImGuiMouseButton_Left) && !ImGui::IsItemToggledOpen()) select(e, ImGui::GetIO().KeyCtrl);
        if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && !playing()) {
            renaming_ = history_->recordedId(e);
            renameFocus_ = true;
            std::strncpy(renameBuffer_, name.c_str(), sizeof renameBuffer_ - 1);
        }
        if (ImGui::BeginDragDropSource()) {
            ImGui::SetDragDropPayload(kEntityPayload, &e, sizeof e);
            ImGui::Text("%s", name.c_str());
            ImGui::EndDragDropSource();
        }
        if (ImGui::BeginDragDropTarget()) {
            if (const ImGuiPayload* p = ImGui::AcceptDragDropPayload(kEntityPayload)) {
                ecs::Entity dragged;
                std::memcpy(&dragged, p->Data, sizeof dragged);
                if (!playing() && !reparent(dragged, e)) status_ = "cannot parent an entity under its own descendant";
            }
            ImGui::EndDragDropTarget();
        }
        if (ImGui::BeginPopupContextItem()) {
            if (!isSelected) select(e);
            if (ImGui::MenuItem("Create child", nullptr, false, !playing())) createEntity("Entity", e);
            if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, !playing())) duplicateSelection();
            if (ImGui::MenuItem("Delete", "Del", false, !playing())) deleteSelection();
            ImGui::EndPopup();
        }
    }
    if (open) {
        for (ecs::Entity c : children) drawHierarchyNode(c, shown, depth + 1);
        ImGui::TreePop();
    }
}

void EditorApp::drawInspector() {
    const std::vector<ecs::Entity> selected = selection();
    if (selected.empty()) {
        ImGui::TextDisabled("Select an entity in the hierarchy or the viewport.");
        return;
    }
    ecs::Registry& r = registry();
    const ecs::Entity e = selected.front();
    if (selected.size() > 1) ImGui::TextDisabled("%zu selected; showing the first", selected.size());
    ImGui::Text("%s", nameOf(r, e).c_str());
    // The gizmo's settings live here: mode (W E R), space (Q) and snapping.
    int mode = int(gizmo_.mode);
    ImGui::RadioButton("Move", &mode, 0);
    remember("gizmo.translate");
    ImGui::SameLine();
    ImGui::RadioButton("Rotate", &mode, 1);
    remember("gizmo.rotate");
    ImGui::SameLine();
    ImGui::RadioButton("Scale", &mode, 2);
    remember("gizmo.scale");
    gizmo_.mode = GizmoMode(mode);
    bool local = gizmo_.space == GizmoSpace::Local;
    ImGui::Checkbox("Local", &local);
    gizmo_.space = local ? GizmoSpace::Local : GizmoSpace::World;
    ImGui::SameLine();
    ImGui::Checkbox("Snap", &gizmo_.snap.enabled);
    if (gizmo_.snap.enabled) {
        ImGui::DragFloat("grid (m)", &gizmo_.snap.grid, 0.01f, 0.001f, 100.0f);
        ImGui::DragFloat("angle (deg)", &gizmo_.snap.angleDegrees, 0.5f, 0.1f, 180.0f);
        ImGui::DragFloat("scale step", &gizmo_.snap.scale, 0.01f, 0.001f, 10.0f);
    }
    ImGui::Separator();
    if (playing()) ImGui::TextDisabled("Playing: edits are discarded on Stop.");
    // The widgets write into the components as they draw, so the state before them is taken every frame (one
    // copy of the selected entity's components); it is recorded only when a widget changed something.
    EditRecorder rec(*history_, r, "");
    rec.touch(e);
    const InspectorResult result = inspectEntity(r, e, assets(), [&](const std::string& id) { remember(id); });
    if (!result.error.empty()) showError(result.error);
    if (result.edited && !playing()) rec.commit(result.label, result.mergeKey);
}

void EditorApp::drawHistory() {
    const auto& edits = history_->edits();
    if (ImGui::Selectable("(opened)", history_->applied() == 0) && !playing()) history_->jumpTo(0);
    for (std::size_t i = 0; i < edits.size(); ++i) {
        ImGui::PushID(int(i));
        const bool applied = i < history_->applied();
        if (!applied) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
        if (ImGui::Selectable(edits[i].label.c_str(), i + 1 == history_->applied()) && !playing()) history_->jumpTo(i + 1);
        if (!applied) ImGui::PopStyleColor();
        remember("history." + std::to_string(i));
        ImGui::PopID();
    }
}

void EditorApp::requestQuit() {
    if (history_->dirty()) confirmQuit_ = true;
    else app_->engine().registry().context<runtime::AppControl>().quit(0);
}

void EditorApp::drawDialogs() {
    if (!error_.empty()) ImGui::OpenPopup("Error");
    if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(ImGui::GetIO().DisplaySize.x * 0.6f);
        ImGui::TextUnformatted(error_.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::Button("OK")) {
            error_.clear();
            ImGui::CloseCurrentPopup();
        }
        remember("error.ok");
        ImGui::EndPopup();
    }
    if (confirmQuit_) ImGui::OpenPopup("Unsaved changes");
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s has unsaved changes.", title().c_str());
        auto quit = [&] {
            quitting_ = true;
            confirmQuit_ = false;
            app_->engine().registry().context<runtime::AppControl>().quit(0);
            ImGui::CloseCurrentPopup();
        };
        if (ImGui::Button("Save and quit") && saveScene(pathBuffer_)) quit();
        remember("quit.save");
        ImGui::SameLine();
        if (ImGui::Button("Quit without saving")) quit();
        remember("quit.discard");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            confirmQuit_ = false;
            ImGui::CloseCurrentPopup();
        }
        remember("quit.cancel");
        ImGui::EndPopup();
    }
}

}  // namespace facet::editor
