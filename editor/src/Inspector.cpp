#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include "Inspector.hpp"

namespace facet::editor {
namespace {

float dragSpeed(const ecs::FieldHints& h) {
    const bool bounded = h.max < 1e30f && h.min > -1e30f;
    return bounded ? (h.max - h.min) / 500.0f : 0.01f;
}

std::string label(const ecs::FieldInfo& f) {
    return f.hints.unit && *f.hints.unit ? f.name + " (" + f.hints.unit + ")" : f.name;
}

bool vectorWidget(const ecs::FieldInfo& f, float* v, int n) {
    const std::string l = label(f);
    if (f.hints.color) return n == 3 ? ImGui::ColorEdit3(l.c_str(), v, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)
                                     : ImGui::ColorEdit4(l.c_str(), v, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
    const float lo = f.hints.min, hi = f.hints.max;
    return n == 3 ? ImGui::DragFloat3(l.c_str(), v, dragSpeed(f.hints), lo, hi)
                  : ImGui::DragFloat4(l.c_str(), v, dragSpeed(f.hints), lo, hi);
}


constexpr const char* kBuiltinMeshes[] = {"sphere", "cube", "plane", "torus", "cylinder"};

std::string meshLabel(const content::AssetCache& assets, MeshHandle h) {
    const content::MeshAsset* m = assets.mesh(h);
    if (!m) return "(none)";
    const std::string name = !m->builtinName.empty() ? "builtin:" + m->builtinName
                             : !m->file.empty()      ? m->file.filename().string()
                                                     : "mesh " + std::to_string(h.index) + " (in memory)";
    return name + " (" + std::to_string(m->data.triangleCount()) + " triangles)";
}

std::string textureLabel(const content::AssetCache& assets, TextureHandle h) {
    const content::TextureAsset* t = assets.texture(h);
    if (!t) return "(none)";
    const std::string name = !t->file.empty() ? t->file.filename().string() : t->procedural ? "procedural" : "texture " + std::to_string(h.index);
    return name + " (" + std::to_string(t->image.width) + "x" + std::to_string(t->image.height) + (t->placeholder ? ", missing)" : ")");
}

// A file path typed into the picker: loaded with its own directory as the content root (so any file the user
// names can be read, as opening a scene can).
template <class Handle, class Load>
bool loadTyped(const char* id, const char* hint, Handle& h, std::string& error, Load load) {
    static std::map<ImGuiID, std::array<char, 512>> buffers;  // per picker, kept between frames
    auto& buffer = buffers[ImGui::GetID(id)];
    ImGui::SetNextItemWidth(-1.0f);
    if (!ImGui::InputTextWithHint(id, hint, buffer.data(), buffer.size(), ImGuiInputTextFlags_EnterReturnsTrue) || !buffer[0])
        return false;
    const std::filesystem::path path = std::filesystem::absolute(buffer.data());
    auto loaded = load(path.filename().string(), path.parent_path());
    if (!loaded) {
        error = loaded.error().toString();
        return false;
    }
    h = *loaded;
    return true;
}

using Remember = std::function<void(const std::string&)>;

bool meshPicker(const std::string& label, MeshHandle& h, content::AssetCache& assets, std::string& error,
                const Remember& remember, const std::string& id) {
    bool changed = false;
    const bool open = ImGui::BeginCombo(label.c_str(), meshLabel(assets, h).c_str(), ImGuiComboFlags_HeightLarge);
    if (remember) remember(id);
    if (open) {
        for (const char* name : kBuiltinMeshes) {
            const std::string uri = std::string("builtin:") + name;
            const bool picked = ImGui::Selectable(uri.c_str());
            if (remember) remember(id + "." + uri);
            if (picked) {
                auto loaded = assets.loadMesh(uri, {});
                if (loaded) h = *loaded, changed = true;
                else error = loaded.error().toString();
            }
        }
        ImGui::Separator();
        for (std::size_t i = 0; i < assets.meshCount(); ++i) {
            const MeshHandle m{std::uint32_t(i), 0};
            if (!assets.mesh(m)->builtinName.empty()) continue;  // listed above
            if (ImGui::Selectable((meshLabel(assets, m) + "##" + std::to_string(i)).c_str(), m == h)) h = m, changed = true;
        }
        ImGui::EndCombo();
    }
    changed |= loadTyped("##meshfile", "or a mesh file (.obj .ply .stl .off), Enter", h, error,
                         [&](const std::string& uri, const std::filesystem::path& root) { return assets.loadMesh(uri, root); });
    return changed;
}

bool texturePicker(const std::string& label, TextureHandle& h, bool srgb, content::AssetCache& assets, std::string& error,
                   const Remember& remember, const std::string& id) {
    bool changed = false;
    const content::ColorSpace space = srgb ? content::ColorSpace::Srgb : content::ColorSpace::Linear;
    const bool open = ImGui::BeginCombo(label.c_str(), textureLabel(assets, h).c_str(), ImGuiComboFlags_HeightLarge);
    if (remember) remember(id);
    if (open) {
        if (ImGui::Selectable("(none)", h.isNull())) h = TextureHandle{}, changed = true;
        for (std::size_t i = 0; i < assets.textureCount(); ++i) {
            const TextureHandle t{std::uint32_t(i), 0};
            if (assets.texture(t)->colorSpace != space) continue;  // a colour map is not a data map
            if (ImGui::Selectable((textureLabel(assets, t) + "##" + std::to_string(i)).c_str(), t == h)) h = t, changed = true;
        }
        ImGui::EndCombo();
    }
    changed |= loadTyped("##texturefile", "or an image file (.png .jpg .hdr .exr), Enter", h, error,
                         [&](const std::string& uri, const std::filesystem::path& root) { return assets.loadTexture(uri, root, space); });
    return changed;
}

}  // namespace

const char* inspectComponent(const ecs::ComponentInfo& info, void* c, content::AssetCache& assets,
                             const std::function<void(const std::string&)>& remember, std::string& error) {
    const char* changedField = nullptr;
    for (const ecs::FieldInfo& f : info.fields) {
        bool changed = false;
        ImGui::PushID(f.name.c_str());
        const std::string l = label(f);
        const std::string fieldId = "inspector." + info.name + "." + f.name;
        switch (f.kind) {
            case ecs::FieldKind::Float: {
                float& v = ecs::fieldRef<float>(c, f);
                if (f.hints.angle)
                    changed |= ImGui::SliderAngle(f.name.c_str(), &v, glm::degrees(f.hints.min), glm::degrees(f.hints.max));
                else
                    changed |= ImGui::DragFloat(l.c_str(), &v, dragSpeed(f.hints), f.hints.min, f.hints.max, "%.4g");
                break;
            }
            case ecs::FieldKind::Bool: changed |= ImGui::Checkbox(l.c_str(), &ecs::fieldRef<bool>(c, f)); break;
            case ecs::FieldKind::Int: {
                // The hints' range, when bounded (ImGui clamps to it while dragging and typing).
                const bool bounded = f.hints.max < 1e9f && f.hints.min > -1e9f;
                const int lo = bounded ? int(f.hints.min) : 0, hi = bounded ? int(f.hints.max) : 0;
                changed |= ImGui::DragInt(l.c_str(), &ecs::fieldRef<int>(c, f), bounded ? std::max((f.hints.max - f.hints.min) / 200.0f, 0.05f) : 0.2f,
                                          lo, hi, "%d", bounded ? ImGuiSliderFlags_AlwaysClamp : 0);
                break;
            }
            case ecs::FieldKind::Vec3: changed |= vectorWidget(f, &ecs::fieldRef<vec3>(c, f).x, 3); break;
            case ecs::FieldKind::Vec4: changed |= vectorWidget(f, &ecs::fieldRef<vec4>(c, f).x, 4); break;
            case ecs::FieldKind::Quat: {
                quat& q = ecs::fieldRef<quat>(c, f);
                vec3 euler = glm::degrees(glm::eulerAngles(q));
                if (ImGui::DragFloat3((f.name + " (deg, XYZ)").c_str(), &euler.x, 0.5f)) {
                    q = glm::normalize(quat(glm::radians(euler)));
                    changed = true;
                }
                break;
            }
            case ecs::FieldKind::Enum: {
                int& v = ecs::fieldRef<int>(c, f);
                const char* preview = v >= 0 && std::size_t(v) < f.enumNames.size() ? f.enumNames[std::size_t(v)].c_str() : "?";
                if (ImGui::BeginCombo(l.c_str(), preview)) {
                    for (std::size_t i = 0; i < f.enumNames.size(); ++i)
                        if (ImGui::Selectable(f.enumNames[i].c_str(), int(i) == v)) {
                            v = int(i);
                            changed = true;
                        }
                    ImGui::EndCombo();
                }
                break;
            }
            case ecs::FieldKind::String: {
                std::string& s = ecs::fieldRef<std::string>(c, f);
                char buf[256] = {};
                std::strncpy(buf, s.c_str(), sizeof buf - 1);
                if (ImGui::InputText(l.c_str(), buf, sizeof buf)) {
                    s = buf;
                    changed = true;
                }
                break;
            }
            case ecs::FieldKind::Mesh:
                changed |= meshPicker(l, ecs::fieldRef<MeshHandle>(c, f), assets, error, remember, fieldId + ".pick");
                break;
            case ecs::FieldKind::Texture:
                changed |= texturePicker(l, ecs::fieldRef<TextureHandle>(c, f), f.hints.srgb, assets, error, remember, fieldId + ".pick");
                break;
            case ecs::FieldKind::TextureTransform: {
                ecs::TextureTransform& t = ecs::fieldRef<ecs::TextureTransform>(c, f);
                if (ImGui::TreeNode(l.c_str())) {
                    changed |= ImGui::DragFloat2("offset", &t.offset.x, 0.01f);
                    changed |= ImGui::SliderAngle("rotation", &t.rotation, -180.0f, 180.0f);
                    changed |= ImGui::DragFloat2("scale", &t.scale.x, 0.01f);
                    changed |= ImGui::SliderInt("UV set", &t.texCoord, 0, 1);
                    ImGui::TreePop();
                }
                break;
            }
        }
        if (remember) remember(fieldId);
        ImGui::PopID();
        if (changed) changedField = f.name.c_str();
    }
    return changedField;
}

InspectorResult inspectEntity(ecs::Registry& registry, ecs::Entity e, content::AssetCache& assets,
                              const std::function<void(const std::string&)>& remember) {
    InspectorResult result;
    // Adding first, at the top, where it is in reach however long the components below are.
    std::string added;
    if (ImGui::BeginCombo("##add", "Add component", ImGuiComboFlags_HeightLargest)) {
        for (const ecs::ComponentInfo& info : ecs::reflectedComponents())
            if (!registry.getRaw(e, info.id)) {
                if (ImGui::Selectable(info.name.c_str())) {
                    registry.emplaceRaw(e, info.id);
                    added = "Add " + info.name;
                }
                remember("inspector.add." + info.name);
            }
        ImGui::EndCombo();
    }
    remember("inspector.add");
    if (!added.empty()) return InspectorResult{true, added, {}, {}};  // storage moved: draw the components next frame
    for (const ecs::ComponentInfo& info : ecs::reflectedComponents()) {
        void* c = registry.getRaw(e, info.id);
        if (!c) continue;
        ImGui::PushID(info.name.c_str());
        if (ImGui::CollapsingHeader(info.name.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
            if (!info.description.empty()) ImGui::TextDisabled("%s", info.description.c_str());
            if (const char* field = inspectComponent(info, c, assets, remember, result.error)) {
                registry.markChanged(e, info.id);
                result.edited = true;
                result.label = info.name + "." + field;
                result.mergeKey = "field:" + std::to_string(e.packed()) + ":" + result.label;
            }
            if (ImGui::SmallButton("Remove component")) {
                registry.removeRaw(e, info.id);
                ImGui::PopID();
                return InspectorResult{true, "Remove " + info.name, {}, {}};  // storage moved: stop drawing this entity this frame
            }
            remember("inspector." + info.name + ".remove");
        }
        ImGui::PopID();
    }
    return result;
}

}  // namespace facet::editor
