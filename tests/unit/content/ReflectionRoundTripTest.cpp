// Every reflected, serialised component survives save -> load with every field set away from its default,
// driven by the reflection tables themselves: a newly reflected component is covered with no test changes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <facet/content/SceneFormat.hpp>
#include <facet/core/File.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Reflection.hpp>

#include "TempDir.hpp"

using namespace facet;

namespace {

float randomIn(std::mt19937& rng, const ecs::FieldHints& h) {
    const float lo = std::max(h.min, -1000.0f), hi = std::min(h.max, 1000.0f);
    return lo + (hi - lo) * std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
}

void randomise(const ecs::ComponentInfo& info, void* c, std::mt19937& rng, content::AssetCache& assets,
               const std::filesystem::path& dir) {
    for (const ecs::FieldInfo& f : info.fields) {
        switch (f.kind) {
            case ecs::FieldKind::Float: ecs::fieldRef<float>(c, f) = randomIn(rng, f.hints); break;
            case ecs::FieldKind::Bool: ecs::fieldRef<bool>(c, f) = !ecs::fieldRef<bool>(c, f); break;
            case ecs::FieldKind::Int: ecs::fieldRef<int>(c, f) = int(rng() % 100); break;
            case ecs::FieldKind::Vec3:
                for (int i = 0; i < 3; ++i) ecs::fieldRef<vec3>(c, f)[i] = randomIn(rng, f.hints);
                break;
            case ecs::FieldKind::Vec4:
                for (int i = 0; i < 4; ++i) ecs::fieldRef<vec4>(c, f)[i] = randomIn(rng, f.hints);
                break;
            case ecs::FieldKind::Quat:
                ecs::fieldRef<quat>(c, f) = glm::normalize(quat(randomIn(rng, {}), randomIn(rng, {}), randomIn(rng, {}), 1.0f));
                break;
            case ecs::FieldKind::Enum: ecs::fieldRef<int>(c, f) = int(f.enumNames.size() - 1); break;
            case ecs::FieldKind::String:
                if (info.id == ecs::componentId<ecs::SceneInstance>()) {  // must name a real model: it is imported on load
                    std::filesystem::copy_file(std::filesystem::path(FACET_TEST_ASSETS_DIR) / "gltf/Box/glTF-Embedded/Box.gltf",
                                               dir / "box.gltf", std::filesystem::copy_options::overwrite_existing);
                    ecs::fieldRef<std::string>(c, f) = "box.gltf";
                } else {
                    ecs::fieldRef<std::string>(c, f) = "value " + std::to_string(rng() % 1000);
                }
                break;
            case ecs::FieldKind::Mesh: ecs::fieldRef<MeshHandle>(c, f) = *assets.loadMesh("builtin:cylinder", {}); break;
            case ecs::FieldKind::TextureTransform: {
                auto& t = ecs::fieldRef<ecs::TextureTransform>(c, f);
                t = {vec2(float(rng() % 100) * 0.01f, -0.25f), float(rng() % 628) * 0.01f, vec2(2.5f, float(rng() % 7 + 1)),
                     int(rng() % 2)};
                break;
            }
            case ecs::FieldKind::Texture: {
                const std::string name = f.name + ".png";
                content::ImageRgba8 img{1, 1, {1, 2, 3, 255}};
                ASSERT_TRUE(content::writeImage(dir / name, img));
                ecs::fieldRef<TextureHandle>(c, f) =
                    *assets.loadTexture(name, dir, f.hints.srgb ? content::ColorSpace::Srgb : content::ColorSpace::Linear);
                break;
            }
        }
    }
}

bool fieldEqual(const ecs::FieldInfo& f, const void* a, const void* b, const content::AssetCache& assetsA,
                const content::AssetCache& assetsB) {
    switch (f.kind) {
        case ecs::FieldKind::Float: return ecs::fieldRef<float>(a, f) == ecs::fieldRef<float>(b, f);
        case ecs::FieldKind::Bool: return ecs::fieldRef<bool>(a, f) == ecs::fieldRef<bool>(b, f);
        case ecs::FieldKind::Int:
        case ecs::FieldKind::Enum: return ecs::fieldRef<int>(a, f) == ecs::fieldRef<int>(b, f);
        case ecs::FieldKind::Vec3: return ecs::fieldRef<vec3>(a, f) == ecs::fieldRef<vec3>(b, f);
        case ecs::FieldKind::Vec4: return ecs::fieldRef<vec4>(a, f) == ecs::fieldRef<vec4>(b, f);
        case ecs::FieldKind::Quat: return ecs::fieldRef<quat>(a, f) == ecs::fieldRef<quat>(b, f);
        case ecs::FieldKind::String: return ecs::fieldRef<std::string>(a, f) == ecs::fieldRef<std::string>(b, f);
        case ecs::FieldKind::Mesh:
            return assetsA.mesh(ecs::fieldRef<MeshHandle>(a, f))->builtinName ==
                   assetsB.mesh(ecs::fieldRef<MeshHandle>(b, f))->builtinName;
        case ecs::FieldKind::TextureTransform:
            return ecs::fieldRef<ecs::TextureTransform>(a, f) == ecs::fieldRef<ecs::TextureTransform>(b, f);
        case ecs::FieldKind::Texture: {
            const auto* ta = assetsA.texture(ecs::fieldRef<TextureHandle>(a, f));
            const auto* tb = assetsB.texture(ecs::fieldRef<TextureHandle>(b, f));
            return ta && tb && ta->file == tb->file && ta->colorSpace == tb->colorSpace;
        }
    }
    return false;
}

}  // namespace

TEST(ReflectionRoundTripTest, EveryReflectedComponentAndFieldRoundTrips) {
    test::TempDir dir;
    std::mt19937 rng(99);
    ecs::Registry registry;
    content::AssetCache assets;
    std::size_t fields = 0, components = 0;
    std::vector<std::pair<const ecs::ComponentInfo*, ecs::Entity>> made;
    for (const ecs::ComponentInfo& info : ecs::reflectedComponents()) {
        if (!info.serialized) continue;
        const ecs::Entity e = registry.create();
        randomise(info, registry.emplaceRaw(e, info.id), rng, assets, dir.path());
        made.emplace_back(&info, e);
        ++components;
        fields += info.fields.size();
    }
    ASSERT_GE(components, 5u);
    const auto file = dir / "all.json";
    ASSERT_TRUE(content::saveScene(file, registry, assets));
    ecs::Registry loaded;
    content::AssetCache loadedAssets;
    auto entities = content::loadScene(file, loaded, loadedAssets);
    ASSERT_TRUE(entities) << entities.error().toString();
    ASSERT_EQ(entities->size(), made.size());
    for (std::size_t i = 0; i < made.size(); ++i) {
        const ecs::ComponentInfo& info = *made[i].first;
        const void* a = registry.getRaw(made[i].second, info.id);
        const void* b = loaded.getRaw((*entities)[i], info.id);
        ASSERT_NE(b, nullptr) << info.name;
        for (const ecs::FieldInfo& f : info.fields)
            EXPECT_TRUE(fieldEqual(f, a, b, assets, loadedAssets)) << info.name << "." << f.name;
    }
    RecordProperty("fields_checked", std::to_string(fields));
}

TEST(ReflectionTest, EngineComponentsAreDescribedWithUnitsAndRanges) {
    const ecs::ComponentInfo* light = ecs::findReflected("Light");
    ASSERT_NE(light, nullptr);
    EXPECT_EQ(light->id, ecs::componentId<ecs::Light>());
    const auto it = std::find_if(light->fields.begin(), light->fields.end(), [](auto& f) { return f.name == "type"; });
    ASSERT_NE(it, light->fields.end());
    EXPECT_EQ(it->kind, ecs::FieldKind::Enum);
    EXPECT_EQ(it->enumNames, (std::vector<std::string>{"point", "spot", "directional"}));
    EXPECT_EQ(ecs::findReflected(ecs::componentId<ecs::Material>())->name, "Material");
    EXPECT_EQ(ecs::findReflected("NoSuchComponent"), nullptr);
}

namespace {
struct Health {  // a game's own component: one reflect() call makes it loadable and savable
    float hp = 100.0f;
    bool invulnerable = false;
};
}  // namespace

TEST(ReflectionTest, AGameComponentJoinsTheSceneFormatWithOneDeclaration) {
    ecs::reflect<Health>("Health").field("hp", &Health::hp, {.min = 0.0f, .max = 1000.0f}).field("invulnerable", &Health::invulnerable);
    ecs::Registry r;
    content::AssetCache assets;
    auto loaded = content::loadSceneFromText(R"({"version": 1, "entities": [{"components": {"Health": {"hp": 42}}}]})",
                                             "inline", {}, r, assets);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    EXPECT_EQ(r.get<Health>(loaded->front()).hp, 42.0f);
    auto bad = content::loadSceneFromText(R"({"version": 1, "entities": [{"components": {"Health": {"hp": -5}}}]})", "inline",
                                          {}, r, assets);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "/entities/0/components/Health/hp");
    auto text = content::sceneToText(r, assets, {});
    ASSERT_TRUE(text);
    EXPECT_NE(text->find("\"Health\""), std::string::npos);
}
