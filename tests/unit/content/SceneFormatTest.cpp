#include <gtest/gtest.h>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/core/File.hpp>
#include <facet/core/Log.hpp>

#include <OpenImageIO/imageio.h>
#include <facet/ecs/Hierarchy.hpp>

#include "TempDir.hpp"
#include "TestNames.hpp"

using namespace facet;
using ecs::Entity;

namespace {

// Adding a field to a component changes its size: extend makeEverything() and the scene format, then update these.
static_assert(sizeof(ecs::Transform) == 40);
static_assert(sizeof(ecs::Camera) == 68);
static_assert(sizeof(ecs::Light) == 52);
static_assert(sizeof(ecs::Material) == 220);
static_assert(sizeof(ecs::MeshRenderer) == 12);

void writeTinyPng(const std::filesystem::path& path, std::uint8_t value) {
    content::ImageRgba8 img{2, 2, std::vector<std::uint8_t>(16, value)};
    ASSERT_TRUE(content::writeImage(path, img));
}

// Every serialised field of every component set away from its default, with floats that do not print exactly.
struct Everything {
    ecs::Transform transform{vec3(0.1f, -1e30f, 1e-30f), glm::normalize(quat(0.3f, -0.4f, 0.5f, 0.7f)), vec3(1.0f / 3.0f, 2.5f, 7.0f)};
    ecs::Camera camera{0.9f, 0.013f, 5.6f, 1.0f / 250.0f, 3200.0f, 0.036f, 3.25f, true, true, 0.0625f, ecs::AntiAliasing::Fxaa,
                       true, -1.0f / 3.0f, 5.5f, 0.375f, 0.05f, 0.975f, true};
    ecs::Light light{ecs::LightType::Spot, vec3(0.25f, 0.5f, 1.0f / 7.0f), 1234.567f, 42.0f, 0.1f, 0.6f, false,
                     ecs::LightFalloff::ConstantLinearQuadratic, vec3(1.5f, 0.25f, 0.125f)};
    ecs::Material material;
    ecs::MeshRenderer meshRenderer;
};

}  // namespace

class SceneFormatTest : public ::testing::Test {
protected:
    test::TempDir dir;
    content::AssetCache assets;
    ecs::Registry registry;
};

TEST_F(SceneFormatTest, EveryFieldRoundTripsExactly) {
    std::filesystem::create_directories(dir / "textures");
    writeTinyPng(dir / "textures/base.png", 10);
    writeTinyPng(dir / "textures/mr.png", 20);
    writeTinyPng(dir / "textures/normal.png", 30);
    writeTinyPng(dir / "textures/ao.png", 40);
    writeTinyPng(dir / "textures/emissive.png", 50);
    test::writeText(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");

    Everything all;
    auto& m = all.material;
    m.baseColorFactor = vec4(0.1f, 0.2f, 0.3f, 0.4f);
    m.metallic = 0.7f;
    m.roughness = 0.0f;
    m.emissive = vec3(0.5f, 0.25f, 3.0f);
    m.emissiveStrength = 17.5f;
    m.baseColorTexture = *assets.loadTexture("textures/base.png", dir.path(), content::ColorSpace::Srgb);
    m.metallicRoughnessTexture = *assets.loadTexture("textures/mr.png", dir.path(), content::ColorSpace::Linear);
    m.normalTexture = *assets.loadTexture("textures/normal.png", dir.path(), content::ColorSpace::Linear);
    m.normalScale = -0.75f;
    m.occlusionTexture = *assets.loadTexture("textures/ao.png", dir.path(), content::ColorSpace::Linear);
    m.occlusionStrength = 0.3f;
    m.emissiveTexture = *assets.loadTexture("textures/emissive.png", dir.path(), content::ColorSpace::Srgb);
    m.baseColorTransform = {vec2(0.1f, -0.2f), 0.3f, vec2(2.0f, 0.7f), 1};
    m.metallicRoughnessTransform.texCoord = 1;
    m.normalTransform.rotation = -1.1f;
    m.occlusionTransform.offset = vec2(0.5f, 0.0f);
    m.emissiveTransform.scale = vec2(3.0f, 3.0f);
    m.alphaMode = ecs::AlphaMode::Mask;
    m.alphaCutoff = 0.33f;
    m.doubleSided = true;
    all.meshRenderer.mesh = *assets.loadMesh("tri.obj", dir.path());
    all.meshRenderer.castsShadows = false;

    const Entity root = registry.create();
    registry.emplace<ecs::Name>(root, ecs::Name{"Root \"quoted\" ünïcode"});
    registry.emplace<ecs::Transform>(root, all.transform);
    registry.emplace<ecs::Camera>(root, all.camera);
    const Entity child = registry.create();
    registry.emplace<ecs::Name>(child, ecs::Name{"Child"});
    registry.emplace<ecs::Light>(child, all.light);
    registry.emplace<ecs::Material>(child, all.material);
    registry.emplace<ecs::MeshRenderer>(child, all.meshRenderer);
    ecs::setParent(registry, child, root);
    const Entity anonymous = registry.create();  // no name: parent must be written by id
    const Entity builtin = registry.create();
    registry.emplace<ecs::MeshRenderer>(builtin, ecs::MeshRenderer{*assets.loadMesh("builtin:torus", {})});
    ecs::setParent(registry, builtin, anonymous);

    const auto file = dir / "scene.json";
    ASSERT_TRUE(content::saveScene(file, registry, assets));

    ecs::Registry loaded;
    content::AssetCache loadedAssets;
    auto entities = content::loadScene(file, loaded, loadedAssets);
    ASSERT_TRUE(entities) << entities.error().toString();
    ASSERT_EQ(entities->size(), 4u);
    const Entity r = (*entities)[0], c = (*entities)[1], a = (*entities)[2], b = (*entities)[3];
    EXPECT_EQ(loaded.get<ecs::Name>(r), registry.get<ecs::Name>(root));
    EXPECT_EQ(loaded.get<ecs::Transform>(r), all.transform);
    EXPECT_EQ(loaded.get<ecs::Camera>(r), all.camera);
    EXPECT_EQ(loaded.get<ecs::Light>(c), all.light);
    EXPECT_EQ(loaded.get<ecs::Material>(c), all.material);  // same load order -> same texture handles
    EXPECT_EQ(ecs::parentOf(loaded, c), r);
    EXPECT_EQ(ecs::parentOf(loaded, b), a);
    EXPECT_FALSE(loaded.has<ecs::Name>(a));
    const ecs::Material& lm = loaded.get<ecs::Material>(c);
    for (auto [h1, h2] : {std::pair{m.baseColorTexture, lm.baseColorTexture}, {m.normalTexture, lm.normalTexture},
                          {m.emissiveTexture, lm.emissiveTexture}, {m.occlusionTexture, lm.occlusionTexture},
                          {m.metallicRoughnessTexture, lm.metallicRoughnessTexture}}) {
        EXPECT_EQ(assets.texture(h1)->file, loadedAssets.texture(h2)->file);
        EXPECT_EQ(assets.texture(h1)->colorSpace, loadedAssets.texture(h2)->colorSpace);
    }
    EXPECT_EQ(loadedAssets.mesh(loaded.get<ecs::MeshRenderer>(c).mesh)->file, assets.mesh(all.meshRenderer.mesh)->file);
    EXPECT_FALSE(loaded.get<ecs::MeshRenderer>(c).castsShadows);
    EXPECT_TRUE(loaded.get<ecs::MeshRenderer>(b).castsShadows);
    EXPECT_EQ(loadedAssets.mesh(loaded.get<ecs::MeshRenderer>(b).mesh)->builtinName, "torus");

    // Saving what was loaded reproduces the file byte for byte.
    auto again = content::sceneToText(loaded, loadedAssets, dir.path());
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, *core::readFile(file));
}

TEST_F(SceneFormatTest, FloatsAreWrittenShort) {
    const Entity e = registry.create();
    registry.emplace<ecs::Transform>(e, ecs::Transform{vec3(0.1f, 0.5f, 100.0f)});
    auto text = content::sceneToText(registry, assets, dir.path());
    ASSERT_TRUE(text);
    EXPECT_NE(text->find("0.1,"), std::string::npos) << *text;
    EXPECT_EQ(text->find("0.10000000149"), std::string::npos) << *text;
}

TEST_F(SceneFormatTest, BuiltinShowcaseLoads) {
    auto entities = content::loadBuiltinScene("showcase", registry, assets);
    ASSERT_TRUE(entities) << entities.error().toString();
    int spheres = 0, lights = 0, cameras = 0;
    registry.each<ecs::MeshRenderer>([&](Entity, const ecs::MeshRenderer& mr) {
        spheres += assets.mesh(mr.mesh)->builtinName == "sphere";
    });
    registry.each<ecs::Light>([&](Entity, const ecs::Light&) { ++lights; });
    registry.each<ecs::Camera>([&](Entity, const ecs::Camera&) { ++cameras; });
    EXPECT_GE(spheres, 25);
    EXPECT_GE(lights, 4);
    EXPECT_EQ(cameras, 1);
    EXPECT_FALSE(content::loadBuiltinScene("no-such-scene", registry, assets));
}

// ------------------------------------------------------------------------------------------ bad input

struct BadScene {
    const char* what;  // also the test name
    std::string json;
    std::string field;    // expected JSON pointer
    std::string message;  // expected substring of the message
};

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.what; }

class SceneFormatBadInputTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneFormatBadInputTest, NamesFileAndFieldAndLeavesRegistryUntouched) {
    const BadScene& bad = GetParam();
    test::TempDir dir;
    const auto file = dir / "bad.json";
    test::writeText(file, bad.json);
    ecs::Registry registry;
    const Entity existing = registry.create();
    content::AssetCache assets;
    auto r = content::loadScene(file, registry, assets);
    ASSERT_FALSE(r) << bad.what;
    EXPECT_EQ(r.error().file, file.string()) << bad.what;
    EXPECT_EQ(r.error().field, bad.field) << bad.what << ": " << r.error().toString();
    EXPECT_NE(r.error().message.find(bad.message), std::string::npos) << bad.what << ": " << r.error().toString();
    EXPECT_EQ(registry.aliveCount(), 1u) << "a failed load must not create entities";
    EXPECT_TRUE(registry.valid(existing));
}

namespace {
std::string scene(const std::string& entities) { return R"({"version": 1, "entities": [)" + entities + "]}"; }
}  // namespace

TEST(SceneFormatRangeTest, RangeEndsThemselvesLoad) {
    // The inside of each documented range's ends: the bad-input cases above sit just outside them.
    test::TempDir dir;
    const auto file = dir / "ends.json";
    test::writeText(file, scene(R"({"components": {"Transform": {"rotation": [0, 0, 0, 1.0009]},
        "Camera": {"verticalFov": 3.124, "nearPlane": 1e6, "aperture": 128, "shutter": 3600, "iso": 1e6, "sensorHeight": 1,
                   "focusDistance": 1e9, "bloom": 1}}},
        {"components": {"Camera": {"verticalFov": 0.000175, "nearPlane": 1e-6, "aperture": 0.5, "shutter": 1e-6, "iso": 1,
                                   "sensorHeight": 1e-4, "focusDistance": 1e-3}}},
        {"components": {"SdfShape": {"size": [1e5, 1e-5, 1], "repeatX": 1024}}},
        {"components": {"Environment": {"sunAngularRadius": 0.5}}})"));
    ecs::Registry registry;
    content::AssetCache assets;
    auto r = content::loadScene(file, registry, assets);
    EXPECT_TRUE(r) << r.error().toString();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneFormatBadInputTest,
    ::testing::Values(
        BadScene{"malformed JSON", R"({"version": 1, "entities": [ {)", "", "malformed JSON"},
        BadScene{"not an object", "[1, 2]", "", "expected a JSON object"},
        BadScene{"missing version", R"({"entities": []})", "/version", "missing"},
        BadScene{"future version", R"({"version": 99, "entities": []})", "/version", "unsupported version 99"},
        BadScene{"unknown top-level", R"({"version": 1, "entities": [], "extra": 1})", "/extra", "unknown top-level"},
        BadScene{"unknown component", scene(R"({"components": {"Rigidbody": {}}})"), "/entities/0/components/Rigidbody",
                 "unknown component 'Rigidbody'"},
        BadScene{"wrong field type", scene(R"({"components": {"Light": {"intensity": "bright"}}})"),
                 "/entities/0/components/Light/intensity", "expected a number, found string"},
        BadScene{"wrong array length", scene(R"({"components": {"Transform": {"translation": [1, 2]}}})"),
                 "/entities/0/components/Transform/translation", "array of 3"},
        BadScene{"unknown field", scene(R"({"components": {"Camera": {"fov": 1}}})"), "/entities/0/components/Camera/fov",
                 "unknown field"},
        BadScene{"out of range", scene(R"({"components": {"Material": {"roughness": 1.5}}})"),
                 "/entities/0/components/Material/roughness", "outside [0"},
        BadScene{"overflows float", scene(R"({"components": {"Transform": {"scale": [1, 1e39, 1]}}})"),
                 "/entities/0/components/Transform/scale/1", "not finite"},
        BadScene{"zero quaternion", scene(R"({"components": {"Transform": {"rotation": [0, 0, 0, 0]}}})"),
                 "/entities/0/components/Transform/rotation", "zero length"},
        BadScene{"bad enum", scene(R"({"components": {"Light": {"type": "area"}}})"), "/entities/0/components/Light/type",
                 "unknown value \"area\""},
        BadScene{"missing mesh file", scene(R"({"components": {"MeshRenderer": {"mesh": "missing.obj"}}})"),
                 "/entities/0/components/MeshRenderer/mesh", "mesh file not found"},
        BadScene{"unknown builtin", scene(R"({"components": {"MeshRenderer": {"mesh": "builtin:teapot"}}})"),
                 "/entities/0/components/MeshRenderer/mesh", "unknown built-in mesh 'teapot'"},
        BadScene{"escaping path", scene(R"({"components": {"MeshRenderer": {"mesh": "../../etc/passwd"}}})"),
                 "/entities/0/components/MeshRenderer/mesh", "escapes the content root"},
        BadScene{"absolute path", scene(R"({"components": {"MeshRenderer": {"mesh": "/etc/passwd"}}})"),
                 "/entities/0/components/MeshRenderer/mesh", "must be relative"},
        BadScene{"unknown parent", scene(R"({"name": "a", "parent": "b"})"), "/entities/0/parent", "no entity is named \"b\""},
        BadScene{"ambiguous parent", scene(R"({"name": "a"}, {"name": "a"}, {"parent": "a"})"), "/entities/2/parent",
                 "not unique"},
        BadScene{"parent cycle", scene(R"({"id": 0, "parent": 1}, {"id": 1, "parent": 0})"), "/entities/0/parent", "cycle"},
        BadScene{"duplicate id", scene(R"({"id": 3}, {"id": 3})"), "/entities/1/id", "duplicate id 3"},
        BadScene{"entity not object", scene("42"), "/entities/0", "expected an entity object"},
        BadScene{"unknown entity field", scene(R"({"tags": []})"), "/entities/0/tags", "unknown entity field"},
        // Degenerate SDF sizes are refused at load, before any entity exists.
        BadScene{"zero SDF size", scene(R"({"components": {"SdfShape": {"size": [0, 1, 1]}}})"),
                 "/entities/0/components/SdfShape/size/0", "value 0.000000 is outside [0.000010"},
        BadScene{"negative SDF size", scene(R"({"components": {"SdfShape": {"primitive": "box", "size": [1, -2, 1]}}})"),
                 "/entities/0/components/SdfShape/size/1", "is outside [0.000010"},
        BadScene{"non-finite SDF size", scene(R"({"components": {"SdfShape": {"size": [1e39, 1, 1]}}})"),
                 "/entities/0/components/SdfShape/size/0", "not finite"},
        BadScene{"zero SDF repeat", scene(R"({"components": {"SdfOp": {"repeatX": 0}}})"),
                 "/entities/0/components/SdfOp/repeatX", "value 0 is outside [1, 1024]"},
        BadScene{"unknown SDF primitive", scene(R"({"components": {"SdfShape": {"primitive": "teapot"}}})"),
                 "/entities/0/components/SdfShape/primitive", "unknown value \"teapot\""},
        // Each documented range's ends (docs/scene-format.md), just outside.
        BadScene{"non-unit quaternion", scene(R"({"components": {"Transform": {"rotation": [0, 0, 0, 1.0011]}}})"),
                 "/entities/0/components/Transform/rotation", "not unit length"},
        BadScene{"field of view past 179 degrees", scene(R"({"components": {"Camera": {"verticalFov": 3.1258}}})"),
                 "/entities/0/components/Camera/verticalFov", "is outside ["},
        BadScene{"field of view under 0.01 degrees", scene(R"({"components": {"Camera": {"verticalFov": 0.00017}}})"),
                 "/entities/0/components/Camera/verticalFov", "is outside ["},
        BadScene{"near plane past 1e6", scene(R"({"components": {"Camera": {"nearPlane": 1.1e6}}})"),
                 "/entities/0/components/Camera/nearPlane", "is outside ["},
        BadScene{"near plane under 1e-6", scene(R"({"components": {"Camera": {"nearPlane": 9e-7}}})"),
                 "/entities/0/components/Camera/nearPlane", "is outside ["},
        BadScene{"aperture under f 0.5", scene(R"({"components": {"Camera": {"aperture": 0.49}}})"),
                 "/entities/0/components/Camera/aperture", "is outside ["},
        BadScene{"aperture past f 128", scene(R"({"components": {"Camera": {"aperture": 129}}})"),
                 "/entities/0/components/Camera/aperture", "is outside ["},
        BadScene{"sensor of 0.05 mm", scene(R"({"components": {"Camera": {"sensorHeight": 5e-5}}})"),
                 "/entities/0/components/Camera/sensorHeight", "is outside ["},
        BadScene{"focus nearer than 1 mm", scene(R"({"components": {"Camera": {"focusDistance": 0.0009}}})"),
                 "/entities/0/components/Camera/focusDistance", "is outside ["},
        BadScene{"depth of field as a number", scene(R"({"components": {"Camera": {"depthOfField": 1}}})"),
                 "/entities/0/components/Camera/depthOfField", ""},
        BadScene{"unknown anti-aliasing", scene(R"({"components": {"Camera": {"antiAliasing": "msaa"}}})"),
                 "/entities/0/components/Camera/antiAliasing", ""},
        BadScene{"metering above 1", scene(R"({"components": {"Camera": {"meteringHigh": 1.5}}})"),
                 "/entities/0/components/Camera/meteringHigh", ""},
        BadScene{"negative adaptation", scene(R"({"components": {"Camera": {"adaptationToDark": -1}}})"),
                 "/entities/0/components/Camera/adaptationToDark", ""},
        BadScene{"bloom above 1", scene(R"({"components": {"Camera": {"bloom": 1.5}}})"), "/entities/0/components/Camera/bloom",
                 "is outside ["},
        BadScene{"screen-space reflections as a string", scene(R"({"components": {"Camera": {"screenSpaceReflections": "on"}}})"),
                 "/entities/0/components/Camera/screenSpaceReflections", ""},
        BadScene{"shutter past an hour", scene(R"({"components": {"Camera": {"shutter": 3601}}})"),
                 "/entities/0/components/Camera/shutter", "is outside ["},
        BadScene{"shutter under 1e-6 s", scene(R"({"components": {"Camera": {"shutter": 9e-7}}})"),
                 "/entities/0/components/Camera/shutter", "is outside ["},
        BadScene{"ISO under 1", scene(R"({"components": {"Camera": {"iso": 0.9}}})"), "/entities/0/components/Camera/iso",
                 "is outside ["},
        BadScene{"ISO past 1e6", scene(R"({"components": {"Camera": {"iso": 1.1e6}}})"), "/entities/0/components/Camera/iso",
                 "is outside ["},
        BadScene{"SDF size past 1e5", scene(R"({"components": {"SdfShape": {"size": [1, 1.1e5, 1]}}})"),
                 "/entities/0/components/SdfShape/size/1", "is outside [0.000010, 100000"},
        BadScene{"SDF repeat past 1024", scene(R"({"components": {"SdfShape": {"repeatZ": 1025}}})"),
                 "/entities/0/components/SdfShape/repeatZ", "value 1025 is outside [1, 1024]"},
        BadScene{"sun wider than 0.5 rad", scene(R"({"components": {"Environment": {"sunAngularRadius": 0.51}}})"),
                 "/entities/0/components/Environment/sunAngularRadius", "is outside ["}),
    [](const auto& param) { return test::caseName(param.param.what); });

TEST_F(SceneFormatTest, SdfShapesAndOperationsRoundTripEveryField) {
    const Entity op = registry.create();
    registry.emplace<ecs::SdfOp>(op, ecs::SdfOp{ecs::SdfOperation::SmoothSubtract, 0.125f, 3, 1, 2, vec3(1.5f, 2.0f, 0.25f), false});
    const Entity shape = registry.create();
    registry.emplace<ecs::SdfShape>(shape, ecs::SdfShape{ecs::SdfPrimitive::Cone, vec3(0.3f, 1.0f / 3.0f, 7.0f), 0.01f, 2, 5, 1,
                                                         vec3(0.7f, 0.9f, 1.1f), false});
    ecs::setParent(registry, shape, op);
    auto text = content::sceneToText(registry, assets, dir.path());
    ASSERT_TRUE(text) << text.error().toString();
    ecs::Registry loaded;
    content::AssetCache loadedAssets;
    auto entities = content::loadSceneFromText(*text, "sdf.json", dir.path(), loaded, loadedAssets);
    ASSERT_TRUE(entities) << entities.error().toString();
    ASSERT_EQ(entities->size(), 2u);
    EXPECT_EQ(loaded.get<ecs::SdfOp>((*entities)[0]), registry.get<ecs::SdfOp>(op));
    EXPECT_EQ(loaded.get<ecs::SdfShape>((*entities)[1]), registry.get<ecs::SdfShape>(shape));
    EXPECT_EQ(ecs::parentOf(loaded, (*entities)[1]), (*entities)[0]);
    auto again = content::sceneToText(loaded, loadedAssets, dir.path());
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, *text);
}

TEST(SceneFormatSaveTest, SaveFailureKeepsTheOldFile) {
    test::TempDir dir;
    const auto file = dir / "scene.json";
    test::writeText(file, "{\"old\": true}");
    ecs::Registry registry;
    content::AssetCache assets;
    const Entity e = registry.create();
    registry.emplace<ecs::MeshRenderer>(e, ecs::MeshRenderer{assets.addMesh(content::MeshData{})});  // in-memory: unsaveable
    auto r = content::saveScene(file, registry, assets);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().file, file.string());
    EXPECT_EQ(r.error().field, "/entities/0/components/MeshRenderer/mesh");
    EXPECT_EQ(*core::readFile(file), "{\"old\": true}");
}

TEST(SceneFormatTextureTest, MissingTextureLoadsWithAPlaceholderAndKeepsItsReference) {
    test::TempDir dir;
    test::writeText(dir / "scene.json", R"({"version": 1, "entities": [{"components": {"Material": {"normalTexture": "n.png"}}}]})");
    std::vector<std::string> warnings;
    core::setLogSink([&](core::LogLevel level, std::string_view m) {
        if (level == core::LogLevel::Warning) warnings.emplace_back(m);
    });
    ecs::Registry registry;
    content::AssetCache assets;
    auto loaded = content::loadScene(dir / "scene.json", registry, assets);
    core::setLogSink(nullptr);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const content::TextureAsset* t = assets.texture(registry.get<ecs::Material>(loaded->front()).normalTexture);
    ASSERT_NE(t, nullptr);
    EXPECT_TRUE(t->placeholder);
    EXPECT_EQ(t->image.width, 8);
    EXPECT_EQ(t->image.pixels[0], 255);  // magenta
    EXPECT_EQ(t->image.pixels[1], 0);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("n.png"), std::string::npos);
    EXPECT_NE(warnings[0].find("normalTexture"), std::string::npos);
    auto saved = content::sceneToText(registry, assets, dir.path());
    ASSERT_TRUE(saved);
    EXPECT_NE(saved->find("\"normalTexture\": \"n.png\""), std::string::npos) << "the reference is not lost";
}

TEST(SceneFormatTextureTest, AbsurdImageSizeIsAnErrorNotAPlaceholder) {
    test::TempDir dir;
    {  // 16385 x 1 is a legal PNG but over the 16384 limit: written with OIIO directly (our writer refuses it).
        auto out = OIIO::ImageOutput::create((dir / "huge.png").string());
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(16385, 1, 4, OIIO::TypeDesc::UINT8);
        ASSERT_TRUE(out->open((dir / "huge.png").string(), spec));
        std::vector<std::uint8_t> pixels(16385 * 4, 9);
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
        out->close();
    }
    test::writeText(dir / "scene.json", R"({"version": 1, "entities": [{"components": {"Material": {"baseColorTexture": "huge.png"}}}]})");
    ecs::Registry registry;
    content::AssetCache assets;
    auto loaded = content::loadScene(dir / "scene.json", registry, assets);
    ASSERT_FALSE(loaded);
    EXPECT_EQ(loaded.error().file, (dir / "scene.json").string());
    EXPECT_EQ(loaded.error().field, "/entities/0/components/Material/baseColorTexture");
    EXPECT_NE(loaded.error().message.find("out of range"), std::string::npos) << loaded.error().toString();
    EXPECT_NE(loaded.error().message.find("huge.png"), std::string::npos) << loaded.error().toString();
}

TEST(SceneFormatTextureTest, PathsOutsideTheContentRootNeedTheExplicitAllowFlag) {
    test::TempDir dir;
    std::filesystem::create_directories(dir / "scene");
    writeTinyPng(dir / "outside.png", 77);
    test::writeText(dir / "scene" / "scene.json", R"({"version": 1, "entities": [{"components": {"Material": {
        "baseColorTexture": "../outside.png"}}}]})");
    ecs::Registry refused;
    content::AssetCache strict;
    auto denied = content::loadScene(dir / "scene" / "scene.json", refused, strict);
    ASSERT_FALSE(denied);
    EXPECT_EQ(denied.error().field, "/entities/0/components/Material/baseColorTexture");
    EXPECT_NE(denied.error().message.find("escapes the content root"), std::string::npos) << denied.error().message;

    ecs::Registry allowed;
    content::AssetCache permissive;
    permissive.setAllowOutsideContentRoot(true);
    auto loaded = content::loadScene(dir / "scene" / "scene.json", allowed, permissive);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const content::TextureAsset* t = permissive.texture(allowed.get<ecs::Material>(loaded->front()).baseColorTexture);
    ASSERT_TRUE(t);
    EXPECT_FALSE(t->placeholder);
    EXPECT_EQ(t->image.pixels[0], 77);
}
