#include <imgui.h>

#include <cmath>

#include "Inspector.hpp"

namespace facet::editor {
namespace {

template <class E, std::size_t N>
bool enumCombo(const char* label, E& value, const char* const (&names)[N]) {
    int i = static_cast<int>(value);
    const bool changed = ImGui::Combo(label, &i, names, int(N));
    if (changed) value = static_cast<E>(i);
    return changed;
}

void textureLabel(const char* label, TextureHandle h, const content::AssetCache& assets) {
    const content::TextureAsset* t = assets.texture(h);
    ImGui::Text("%s: %s", label, t ? t->file.filename().c_str() : "(none)");
}

}  // namespace

bool inspect(ecs::Transform& t) {
    bool changed = ImGui::DragFloat3("translation (m)", &t.translation.x, 0.01f);
    vec3 euler = glm::degrees(glm::eulerAngles(t.rotation));
    if (ImGui::DragFloat3("rotation (deg, XYZ)", &euler.x, 0.5f)) {
        t.rotation = glm::normalize(quat(glm::radians(euler)));
        changed = true;
    }
    changed |= ImGui::DragFloat3("scale", &t.scale.x, 0.01f, -1000.0f, 1000.0f);
    return changed;
}

bool inspect(ecs::Camera& c) {
    float fovDeg = glm::degrees(c.verticalFov);
    bool changed = false;
    if (ImGui::SliderFloat("vertical fov (deg)", &fovDeg, 1.0f, 170.0f)) {
        c.verticalFov = glm::radians(fovDeg);
        changed = true;
    }
    changed |= ImGui::DragFloat("near plane (m)", &c.nearPlane, 0.001f, 1e-4f, 100.0f, "%.4f");
    changed |= ImGui::DragFloat("aperture (f-stops)", &c.aperture, 0.05f, 0.5f, 64.0f);
    changed |= ImGui::DragFloat("shutter (s)", &c.shutter, 0.0005f, 1e-5f, 30.0f, "%.5f");
    changed |= ImGui::DragFloat("ISO", &c.iso, 10.0f, 25.0f, 409600.0f);
    return changed;
}

bool inspect(ecs::Light& l) {
    static const char* const kTypes[] = {"point", "spot", "directional"};
    static const char* const kFalloff[] = {"inverse square", "constant-linear-quadratic"};
    bool changed = enumCombo("type", l.type, kTypes);
    changed |= ImGui::ColorEdit3("color (linear)", &l.color.x, ImGuiColorEditFlags_Float);
    changed |= ImGui::DragFloat(l.type == ecs::LightType::Directional ? "intensity (lux)" : "intensity (cd)", &l.intensity,
                                1.0f, 0.0f, 1e9f);
    changed |= ImGui::DragFloat("range (m, 0 = unlimited)", &l.range, 0.05f, 0.0f, 1e6f);
    if (l.type == ecs::LightType::Spot) {
        changed |= ImGui::SliderAngle("inner cone", &l.innerConeAngle, 0.0f, 90.0f);
        changed |= ImGui::SliderAngle("outer cone", &l.outerConeAngle, 0.0f, 90.0f);
        l.innerConeAngle = std::min(l.innerConeAngle, l.outerConeAngle);
    }
    changed |= ImGui::Checkbox("casts shadows", &l.castsShadows);
    changed |= enumCombo("falloff", l.falloff, kFalloff);
    if (l.falloff == ecs::LightFalloff::ConstantLinearQuadratic)
        changed |= ImGui::DragFloat3("constant, linear, quadratic", &l.attenuation.x, 0.01f, 0.0f, 100.0f);
    return changed;
}

bool inspect(ecs::Material& m, const content::AssetCache& assets) {
    static const char* const kAlpha[] = {"opaque", "mask", "blend"};
    bool changed = ImGui::ColorEdit4("base color (linear)", &m.baseColorFactor.x, ImGuiColorEditFlags_Float);
    changed |= ImGui::SliderFloat("metallic", &m.metallic, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("roughness", &m.roughness, 0.0f, 1.0f);
    changed |= ImGui::ColorEdit3("emissive", &m.emissive.x, ImGuiColorEditFlags_Float);
    changed |= ImGui::DragFloat("emissive strength (nits)", &m.emissiveStrength, 0.1f, 0.0f, 1e6f);
    changed |= enumCombo("alpha mode", m.alphaMode, kAlpha);
    if (m.alphaMode == ecs::AlphaMode::Mask) changed |= ImGui::SliderFloat("alpha cutoff", &m.alphaCutoff, 0.0f, 1.0f);
    changed |= ImGui::Checkbox("double sided", &m.doubleSided);
    changed |= ImGui::DragFloat("normal scale", &m.normalScale, 0.01f, -10.0f, 10.0f);
    changed |= ImGui::SliderFloat("occlusion strength", &m.occlusionStrength, 0.0f, 1.0f);
    textureLabel("base color map", m.baseColorTexture, assets);
    textureLabel("metallic-roughness map", m.metallicRoughnessTexture, assets);
    textureLabel("normal map", m.normalTexture, assets);
    textureLabel("occlusion map", m.occlusionTexture, assets);
    textureLabel("emissive map", m.emissiveTexture, assets);
    return changed;
}

bool inspect(ecs::MeshRenderer& mr, const content::AssetCache& assets) {
    const content::MeshAsset* m = assets.mesh(mr.mesh);
    if (!m) {
        ImGui::TextUnformatted("mesh: (none)");
    } else {
        ImGui::Text("mesh: %s", m->builtinName.empty() ? m->file.filename().c_str() : ("builtin:" + m->builtinName).c_str());
        ImGui::Text("%zu vertices, %zu triangles", m->data.vertexCount(), m->data.triangleCount());
    }
    return false;
}

}  // namespace facet::editor
