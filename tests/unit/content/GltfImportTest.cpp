// glTF import over the Khronos sample models and the malformed files vendored in tests/assets, plus synthetic
// hostile inputs. Every file either imports (possibly with warnings) or fails with an error naming the file and
// what is wrong; a failed import creates no entities.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <facet/content/GltfImporter.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>

#include "TempDir.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {

const fs::path kAssets = FACET_TEST_ASSETS_DIR;

struct Imported {
    ecs::Registry registry;
    content::AssetCache assets;
    core::Expected<content::GltfImport> result = core::fail("", "", "not run");
};

std::unique_ptr<Imported> import(const fs::path& file) {
    auto out = std::make_unique<Imported>();
    out->result = content::importGltf(file, out->registry, out->assets);
    return out;
}

std::size_t count(ecs::Registry& r, auto tag) {
    using T = decltype(tag);
    return r.query<T>().count();
}

bool mentions(const std::vector<std::string>& warnings, const std::string& what) {
    for (const auto& w : warnings)
        if (w.find(what) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(GltfImportTest, BoxTexturedInEveryContainer) {
    for (const char* variant : {"glTF/BoxTextured.gltf", "glTF-Binary/BoxTextured.glb", "glTF-Embedded/BoxTextured.gltf"}) {
        SCOPED_TRACE(variant);
        auto im = import(kAssets / "gltf/BoxTextured" / variant);
        ASSERT_TRUE(im->result) << im->result.error().toString();
        EXPECT_EQ(im->result->meshes, 1u);
        EXPECT_EQ(count(im->registry, ecs::MeshRenderer{}), 1u);
        im->registry.each<ecs::MeshRenderer, ecs::Material>([&](ecs::Entity, ecs::MeshRenderer& mr, ecs::Material& m) {
            const content::MeshAsset* mesh = im->assets.mesh(mr.mesh);
            ASSERT_NE(mesh, nullptr);
            EXPECT_EQ(mesh->data.vertexCount(), 24u);
            EXPECT_EQ(mesh->data.triangleCount(), 12u);
            EXPECT_EQ(mesh->data.uvs.size(), 24u);
            const content::TextureAsset* t = im->assets.texture(m.baseColorTexture);
            ASSERT_NE(t, nullptr) << "the Cesium logo texture";
            EXPECT_EQ(t->colorSpace, content::ColorSpace::Srgb);
            EXPECT_EQ(t->image.width, 211);
            EXPECT_EQ(t->image.height, 211);
        });
    }
}

TEST(GltfImportTest, CamerasLightsAndWarningsForUnsupportedFeatures) {
    auto cams = import(kAssets / "gltf/Cameras/glTF/Cameras.gltf");
    ASSERT_TRUE(cams->result) << cams->result.error().toString();
    EXPECT_EQ(cams->result->cameras, 1u);
    EXPECT_TRUE(mentions(cams->result->warnings, "orthographic"));
    auto morph = import(kAssets / "gltf/MorphStressTest/glTF/MorphStressTest.gltf");
    ASSERT_TRUE(morph->result);
    EXPECT_TRUE(mentions(morph->result->warnings, "morph targets"));
}

TEST(GltfImportTest, TextureTransformsAndUvSetsAreImported) {
    auto tt = import(kAssets / "gltf/TextureTransformTest/glTF/TextureTransformTest.gltf");
    ASSERT_TRUE(tt->result) << tt->result.error().toString();
    EXPECT_FALSE(mentions(tt->result->warnings, "KHR_texture_transform"));
    // Values as the file states them (materials "Offset UV", "Rotation", "All").
    bool offset = false, rotation = false, all = false;
    tt->registry.each<ecs::Material>([&](ecs::Entity, const ecs::Material& m) {
        const ecs::TextureTransform& t = m.baseColorTransform;
        offset |= t.offset == vec2(0.5f, 0.5f) && t.rotation == 0.0f && t.scale == vec2(1.0f);
        rotation |= t.offset == vec2(0.0f) && std::abs(t.rotation - 0.39269908f) < 1e-7f && t.scale == vec2(1.0f);
        all |= t.offset == vec2(-0.2f, -0.1f) && std::abs(t.rotation - 0.3f) < 1e-7f && t.scale == vec2(1.5f);
        EXPECT_EQ(t.texCoord, 0);
    });
    EXPECT_TRUE(offset);
    EXPECT_TRUE(rotation);
    EXPECT_TRUE(all);
    // The six transformed quads' textures use sampler 0: clamp to edge, linear, no mipmaps.
    int clamped = 0;
    tt->registry.each<ecs::Material>([&](ecs::Entity, const ecs::Material& m) {
        const content::TextureAsset* t = tt->assets.texture(m.baseColorTexture);
        ASSERT_TRUE(t);
        if (m.baseColorTransform.isDefault()) return;
        EXPECT_EQ(t->sampler.wrapS, content::TextureSampler::Wrap::ClampToEdge);
        EXPECT_EQ(t->sampler.wrapT, content::TextureSampler::Wrap::ClampToEdge);
        EXPECT_TRUE(t->sampler.magLinear && t->sampler.minLinear);
        EXPECT_FALSE(t->sampler.mipmaps);
        ++clamped;
    });
    EXPECT_EQ(clamped, 6);
}

TEST(GltfImportTest, EveryPrimitiveModeImportsOrIsSkippedWithAWarning) {
    std::size_t triangles = 0, skipped = 0;
    for (const auto& entry : fs::directory_iterator(kAssets / "gltf/asset-generator/Mesh_PrimitiveMode")) {
        if (entry.path().extension() != ".gltf") continue;
        SCOPED_TRACE(entry.path().filename().string());
        auto im = import(entry.path());
        ASSERT_TRUE(im->result) << im->result.error().toString();
        if (mentions(im->result->warnings, "points and lines")) {
            ++skipped;
            continue;
        }
        ++triangles;
        im->registry.each<ecs::MeshRenderer>([&](ecs::Entity, ecs::MeshRenderer& mr) {
            const content::MeshAsset* m = im->assets.mesh(mr.mesh);
            ASSERT_TRUE(content::validateMesh(m->data, "primitive"));
            EXPECT_EQ(m->data.triangleCount(), 2u) << "the asset generator's quad";
        });
    }
    EXPECT_GE(triangles, 6u) << "triangles, strips and fans, indexed and not";
    EXPECT_GE(skipped, 6u);
}

TEST(GltfImportTest, MalformedFilesNeverCrashAndFailuresNameFileAndProblem) {
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kAssets / "malformed")) {
        const auto ext = entry.path().extension();
        if (ext != ".gltf" && ext != ".glb") continue;
        ++files;
        SCOPED_TRACE(entry.path().string());
        auto im = import(entry.path());
        if (!im->result) {
            EXPECT_EQ(im->result.error().file, entry.path().string());
            EXPECT_FALSE(im->result.error().message.empty());
            EXPECT_EQ(im->registry.aliveCount(), 0u) << "a failed import creates nothing";
        }
    }
    EXPECT_GE(files, 15u);
    struct Expect {
        const char* file;
        const char* field;
        const char* message;
    };
    for (const Expect& e : {Expect{"IndexOutOfRange/IndexOutOfRange.gltf", "/meshes/0/primitives/0/indices", "past the vertex count"},
                            // Node 0 is its own child and the scene's root: refused before the cycle is walked.
                            Expect{"RecursiveNodes/RecursiveNodes.gltf", "/scenes/0/nodes/0", "another node's child [node-scene-root]"},
                            Expect{"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "/meshes/0/primitives/0/attributes/POSITION", "not finite"},
                            Expect{"MissingBin/BoxTextured.gltf", "", "BoxTextured0.bin"}}) {
        SCOPED_TRACE(e.file);
        auto im = import(kAssets / "malformed/assimp" / e.file);
        ASSERT_FALSE(im->result);
        EXPECT_EQ(im->result.error().field, e.field);
        EXPECT_NE(im->result.error().message.find(e.message), std::string::npos) << im->result.error().toString();
    }
    auto normals = import(kAssets / "malformed/assimp/BoxBadNormals-glTF-Binary/BoxBadNormals.glb");
    ASSERT_TRUE(normals->result);
    EXPECT_TRUE(mentions(normals->result->warnings, "normals replaced"));
}

namespace {
// A one-triangle glTF with a data-URI buffer: 3 float3 positions (36 bytes) then 3 uint16 indices (6 bytes).
std::string triangleGltf(const std::string& extraAccessor = "", int indexCount = 3, const std::string& images = "") {
    // Base64 of positions (0,0,0),(1,0,0),(0,1,0) and indices 0,1,2 (+ 2 bytes padding).
    const std::string b64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA=";
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0, "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,)" + b64 + R"("}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
                    {"bufferView": 1, "componentType": 5123, "count": )" + std::to_string(indexCount) + R"(, "type": "SCALAR"})" +
           extraAccessor + "]" + images + "}";
}
}  // namespace

TEST(GltfImportTest, HostileSyntheticInputs) {
    test::TempDir dir;
    auto write = [&](const std::string& name, const std::string& text) {
        test::writeText(dir / name, text);
        return dir / name;
    };
    {
        auto im = import(write("ok.gltf", triangleGltf()));
        ASSERT_TRUE(im->result) << im->result.error().toString();
        EXPECT_EQ(im->result->meshes, 1u);
    }
    {
        // Data URIs are bounded: the same file with a 32-byte limit is refused, naming the buffer.
        ecs::Registry registry;
        content::AssetCache assets;
        auto bounded = content::importGltf(write("bounded.gltf", triangleGltf()), registry, assets, {.maxDataUriBytes = 32});
        ASSERT_FALSE(bounded);
        EXPECT_EQ(bounded.error().field, "/buffers/0/uri");
        EXPECT_EQ(registry.aliveCount(), 0u) << "nothing is created";
    }
    {
        auto im = import(write("toomany.gltf", triangleGltf("", 2147483647)));
        ASSERT_FALSE(im->result);
        EXPECT_EQ(im->result.error().field, "/accessors/1/count");
        EXPECT_NE(im->result.error().message.find("[accessor-count]"), std::string::npos) << im->result.error().toString();
    }
    {
        auto im = import(write("pastview.gltf", triangleGltf("", 6)));
        ASSERT_FALSE(im->result);
        EXPECT_NE(im->result.error().message.find("need 12 bytes of bufferView 1, which has 6 [accessor-bounds]"), std::string::npos)
            << im->result.error().toString();
    }
    {
        auto im = import(write("escape.gltf", triangleGltf("", 3, R"(, "images": [{"uri": "../../etc/passwd.png"}], "textures": [{"source": 0}])")));
        ASSERT_FALSE(im->result);
        EXPECT_NE(im->result.error().message.find("outside the asset's directory"), std::string::npos) << im->result.error().toString();
    }
    {
        auto im = import(write("magic.glb", "glTX this is not a binary glTF"));
        ASSERT_FALSE(im->result);
        EXPECT_EQ(im->result.error().file, (dir / "magic.glb").string());
    }
    {
        auto im = import(write("truncated.glb", std::string("glTF\x02\x00\x00\x00\xff\x00\x00\x00", 12)));
        ASSERT_FALSE(im->result);
    }
    {
        auto im = import(write("required.gltf", R"({"asset": {"version": "2.0"}, "extensionsUsed": ["EXT_unknown"], "extensionsRequired": ["EXT_unknown"]})"));
        ASSERT_FALSE(im->result);
        EXPECT_EQ(im->result.error().field, "/extensionsRequired/0");
        EXPECT_NE(im->result.error().message.find("EXT_unknown"), std::string::npos);
    }
    {
        auto im = import(dir / "missing.glb");
        ASSERT_FALSE(im->result);
        EXPECT_EQ(im->result.error().message, "file not found");
    }
}

TEST(GltfImportTest, HierarchyAndTransformsFollowTheNodes) {
    auto im = import(kAssets / "gltf/Box/glTF-Embedded/Box.gltf");
    ASSERT_TRUE(im->result) << im->result.error().toString();
    ASSERT_EQ(im->result->roots.size(), 1u);
    ecs::updateWorldTransforms(im->registry);
    // Box.gltf's root node rotates +Y up from +Z up with a matrix: decomposed into a unit quaternion.
    const auto& t = im->registry.get<ecs::Transform>(im->result->roots[0]);
    EXPECT_NEAR(glm::length(t.rotation), 1.0f, 1e-6f);
    EXPECT_NEAR(std::abs(t.rotation.x), std::sqrt(0.5f), 1e-5f);
    std::size_t drawn = 0;
    im->registry.each<ecs::MeshRenderer, ecs::WorldTransform>([&](ecs::Entity, auto&, auto& w) {
        EXPECT_TRUE(isFinite(w.matrix));
        ++drawn;
    });
    EXPECT_EQ(drawn, 1u);
}

TEST(GltfImportTest, ImportingTheSameFileTwiceSharesMeshesAndTextures) {
    ecs::Registry r;
    content::AssetCache assets;
    const fs::path file = kAssets / "gltf/BoxTextured/glTF-Binary/BoxTextured.glb";
    ASSERT_TRUE(content::importGltf(file, r, assets));
    const std::size_t meshes = assets.meshCount(), textures = assets.textureCount();
    ASSERT_TRUE(content::importGltf(kAssets / "gltf/BoxTextured/glTF-Binary/../glTF-Binary/BoxTextured.glb", r, assets));
    EXPECT_EQ(assets.meshCount(), meshes);
    EXPECT_EQ(assets.textureCount(), textures);
    std::set<std::uint32_t> used;
    r.each<ecs::MeshRenderer>([&](ecs::Entity, ecs::MeshRenderer& mr) { used.insert(mr.mesh.index); });
    EXPECT_EQ(r.query<ecs::MeshRenderer>().count(), 2u);
    EXPECT_EQ(used.size(), 1u) << "both instances draw the one shared mesh";
}

TEST(SceneInstanceTest, JsonScenesReferenceModelsAndSaveOnlyTheReference) {
    test::TempDir dir;
    fs::copy_file(kAssets / "gltf/BoxTextured/glTF-Binary/BoxTextured.glb", dir / "crate.glb");
    test::writeText(dir / "level.json", R"({"version": 1, "entities": [
        {"name": "Crate A", "components": {"Transform": {"translation": [2, 0, 0]}, "SceneInstance": {"source": "crate.glb"}}},
        {"name": "Crate B", "components": {"Transform": {"translation": [-2, 0, 0]}, "SceneInstance": {"source": "crate.glb"}}}]})");
    ecs::Registry r;
    content::AssetCache assets;
    auto loaded = content::loadScene(dir / "level.json", r, assets);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    EXPECT_EQ(loaded->size(), 2u);
    EXPECT_EQ(r.query<ecs::MeshRenderer>().count(), 2u);
    EXPECT_EQ(assets.meshCount(), 1u) << "both instances share the model's mesh";
    ecs::updateWorldTransforms(r);
    r.each<ecs::MeshRenderer, ecs::WorldTransform>([&](ecs::Entity, auto&, auto& w) { EXPECT_EQ(std::abs(w.matrix[3].x), 2.0f); });

    ASSERT_TRUE(content::saveScene(dir / "saved.json", r, assets));
    ecs::Registry again;
    content::AssetCache againAssets;
    auto reloaded = content::loadScene(dir / "saved.json", again, againAssets);
    ASSERT_TRUE(reloaded) << reloaded.error().toString();
    EXPECT_EQ(reloaded->size(), 2u) << "imported entities were not written, only the references";
    EXPECT_EQ(again.aliveCount(), r.aliveCount());
}

TEST(SceneInstanceTest, BadReferencesFailTheWholeLoad) {
    test::TempDir dir;
    test::writeText(dir / "broken.gltf", "{ not json");
    for (const char* source : {"missing.glb", "../escape.glb", "broken.gltf"}) {
        SCOPED_TRACE(source);
        test::writeText(dir / "level.json", std::string(R"({"version": 1, "entities": [{"name": "ok"},
            {"components": {"SceneInstance": {"source": ")") + source + R"("}}}]})");
        ecs::Registry r;
        content::AssetCache assets;
        auto loaded = content::loadScene(dir / "level.json", r, assets);
        ASSERT_FALSE(loaded);
        EXPECT_EQ(loaded.error().file, (dir / "level.json").string());
        EXPECT_EQ(loaded.error().field, "/entities/1/components/SceneInstance/source");
        EXPECT_EQ(r.aliveCount(), 0u) << "nothing half-loaded";
    }
}

TEST(GltfImportTest, MistypedPropertiesWarnWithTheirJsonPath) {
    const fs::path dir = kAssets / "malformed/assimp/wrongTypes";
    const std::pair<const char*, const char*> cases[] = {
        {"badExtension.gltf", "/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform: expected an object"},
        {"badNumber.gltf", "/materials/0/normalTexture/scale: expected a number, found a string"},
        {"badObject.gltf", "/materials/0/pbrMetallicRoughness: expected an object, found an array"},
        {"badString.gltf", "/scenes/0/name: expected a string, found a number"},
        {"badUint.gltf", "/materials/0/pbrMetallicRoughness/baseColorTexture/index: expected a non-negative integer, found the negative integer -1"},
    };
    for (const auto& [file, warning] : cases) {
        SCOPED_TRACE(file);
        auto im = import(dir / file);
        ASSERT_TRUE(im->result) << im->result.error().toString();
        EXPECT_TRUE(mentions(im->result->warnings, warning));
    }
    // A mistyped required property is as good as missing: a mesh whose primitives are an object is refused.
    auto array = import(dir / "badArray.gltf");
    ASSERT_FALSE(array->result);
    EXPECT_EQ(array->result.error().field, "/meshes/0/primitives");
    EXPECT_NE(array->result.error().message.find("[schema-required]"), std::string::npos) << array->result.error().toString();
    // A well-formed sample gets no type warnings.
    auto box = import(kAssets / "gltf/BoxTextured/glTF-Binary/BoxTextured.glb");
    ASSERT_TRUE(box->result);
    EXPECT_FALSE(mentions(box->result->warnings, "expected"));
}
