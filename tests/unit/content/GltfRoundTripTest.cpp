// import -> export -> import reproduces the same entities, transforms (to 1e-6), materials and mesh data
// (bit-exact positions and indices), for every Khronos sample in tests/assets, through .glb and .gltf.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include <facet/content/GltfExporter.hpp>
#include <facet/content/GltfImporter.hpp>
#include <facet/content/Image.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/core/File.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Components.hpp>

#include "TempDir.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {

void expectSameTexture(const content::AssetCache& a, TextureHandle ha, const content::AssetCache& b, TextureHandle hb,
                       const char* slot) {
    const content::TextureAsset* ta = a.texture(ha);
    const content::TextureAsset* tb = b.texture(hb);
    ASSERT_EQ(ta == nullptr, tb == nullptr) << slot;
    if (!ta) return;
    EXPECT_EQ(ta->colorSpace, tb->colorSpace) << slot;
    EXPECT_EQ(ta->image.width, tb->image.width) << slot;
    EXPECT_EQ(ta->image.pixels, tb->image.pixels) << slot << " pixels (PNG is lossless)";
    EXPECT_TRUE(ta->sampler == tb->sampler) << slot << " sampler";
}

void expectSameScene(const std::vector<ecs::Entity>& ea, ecs::Registry& ra, const content::AssetCache& aa,
                     const std::vector<ecs::Entity>& eb, ecs::Registry& rb, const content::AssetCache& ab) {
    ASSERT_EQ(ea.size(), eb.size());
    for (std::size_t i = 0; i < ea.size(); ++i) {
        SCOPED_TRACE("entity " + std::to_string(i));
        const ecs::Entity a = ea[i], b = eb[i];
        ASSERT_EQ(ra.has<ecs::Name>(a), rb.has<ecs::Name>(b));
        if (ra.has<ecs::Name>(a)) {
            EXPECT_EQ(ra.get<ecs::Name>(a), rb.get<ecs::Name>(b));
        }
        const auto& ta = ra.get<ecs::Transform>(a);
        const auto& tb = rb.get<ecs::Transform>(b);
        EXPECT_LT(glm::length(ta.translation - tb.translation), 1e-6f);
        EXPECT_LT(glm::length(vec4(ta.rotation.x, ta.rotation.y, ta.rotation.z, ta.rotation.w) -
                              vec4(tb.rotation.x, tb.rotation.y, tb.rotation.z, tb.rotation.w)), 1e-6f);
        EXPECT_LT(glm::length(ta.scale - tb.scale), 1e-6f);
        ASSERT_EQ(ra.has<ecs::Camera>(a), rb.has<ecs::Camera>(b));
        if (ra.has<ecs::Camera>(a)) {
            EXPECT_EQ(ra.get<ecs::Camera>(a), rb.get<ecs::Camera>(b));
        }
        ASSERT_EQ(ra.has<ecs::Light>(a), rb.has<ecs::Light>(b));
        if (ra.has<ecs::Light>(a)) {
            EXPECT_EQ(ra.get<ecs::Light>(a), rb.get<ecs::Light>(b));
        }
        ASSERT_EQ(ra.has<ecs::MeshRenderer>(a), rb.has<ecs::MeshRenderer>(b));
        if (!ra.has<ecs::MeshRenderer>(a)) continue;
        const content::MeshData& ma = aa.mesh(ra.get<ecs::MeshRenderer>(a).mesh)->data;
        const content::MeshData& mb = ab.mesh(rb.get<ecs::MeshRenderer>(b).mesh)->data;
        EXPECT_EQ(ma.positions, mb.positions) << "bit-exact positions";
        EXPECT_EQ(ma.indices, mb.indices);
        EXPECT_EQ(ma.normals, mb.normals);
        EXPECT_EQ(ma.uvs, mb.uvs);
        EXPECT_EQ(ma.uvs1, mb.uvs1);
        EXPECT_EQ(ma.tangents, mb.tangents);
        const ecs::Material& xa = ra.get<ecs::Material>(a);
        const ecs::Material& xb = rb.get<ecs::Material>(b);
        EXPECT_EQ(xa.baseColorFactor, xb.baseColorFactor);
        EXPECT_EQ(xa.metallic, xb.metallic);
        EXPECT_EQ(xa.roughness, xb.roughness);
        EXPECT_EQ(xa.emissive, xb.emissive);
        EXPECT_EQ(xa.emissiveStrength, xb.emissiveStrength);
        EXPECT_EQ(xa.normalScale, xb.normalScale);
        EXPECT_EQ(xa.occlusionStrength, xb.occlusionStrength);
        EXPECT_EQ(xa.alphaMode, xb.alphaMode);
        EXPECT_EQ(xa.alphaCutoff, xb.alphaCutoff);
        EXPECT_EQ(xa.doubleSided, xb.doubleSided);
        EXPECT_EQ(xa.baseColorTransform, xb.baseColorTransform);
        EXPECT_EQ(xa.metallicRoughnessTransform, xb.metallicRoughnessTransform);
        EXPECT_EQ(xa.normalTransform, xb.normalTransform);
        EXPECT_EQ(xa.occlusionTransform, xb.occlusionTransform);
        EXPECT_EQ(xa.emissiveTransform, xb.emissiveTransform);
        expectSameTexture(aa, xa.baseColorTexture, ab, xb.baseColorTexture, "baseColor");
        expectSameTexture(aa, xa.metallicRoughnessTexture, ab, xb.metallicRoughnessTexture, "metallicRoughness");
        expectSameTexture(aa, xa.normalTexture, ab, xb.normalTexture, "normal");
        expectSameTexture(aa, xa.occlusionTexture, ab, xb.occlusionTexture, "occlusion");
        expectSameTexture(aa, xa.emissiveTexture, ab, xb.emissiveTexture, "emissive");
    }
}

}  // namespace

TEST(GltfRoundTripTest, EverySampleModelSurvivesExportAndReimport) {
    const fs::path samples = fs::path(FACET_TEST_ASSETS_DIR) / "gltf";
    test::TempDir dir;
    std::size_t models = 0;
    for (const auto& entry : fs::recursive_directory_iterator(samples)) {
        const auto ext = entry.path().extension();
        if (ext != ".gltf" && ext != ".glb") continue;
        SCOPED_TRACE(entry.path().string());
        ecs::Registry ra;
        content::AssetCache aa;
        auto first = content::importGltf(entry.path(), ra, aa);
        ASSERT_TRUE(first) << first.error().toString();
        for (const std::string container : {".glb", ".gltf", ".gltf+bin"}) {
            SCOPED_TRACE(container);
            const bool separate = container == ".gltf+bin";
            const fs::path out = dir / ("model" + std::to_string(models) + (separate ? ".gltf" : container));
            auto written = content::exportGltf(out, ra, aa, {.separateBinary = separate});
            ASSERT_TRUE(written) << written.error().toString();
            ecs::Registry rb;
            content::AssetCache ab;
            auto second = content::importGltf(out, rb, ab);
            ASSERT_TRUE(second) << second.error().toString();
            expectSameScene(first->entities, ra, aa, second->entities, rb, ab);
        }
        ++models;
    }
    EXPECT_GE(models, 20u);
}

TEST(GltfRoundTripTest, ExportRefusesOtherExtensionsAndNeverLeavesPartialFiles) {
    test::TempDir dir;
    ecs::Registry r;
    content::AssetCache assets;
    EXPECT_FALSE(content::exportGltf(dir / "scene.obj", r, assets));
    EXPECT_FALSE(content::exportGltf(dir / "missing-dir" / "scene.glb", r, assets));
    EXPECT_FALSE(fs::exists(dir / "missing-dir"));
    EXPECT_FALSE(content::exportGltf(dir / "scene.glb", r, assets, {.separateBinary = true})) << "a .glb is one file";
}

TEST(GltfRoundTripTest, GltfWithSeparateBinaryAndReferencedTextures) {
    // The materials test scene and its image files, copied so that the export sits beside its textures/.
    test::TempDir dir;
    const fs::path source = fs::path(FACET_SOURCE_DIR) / "tests/scenes";
    fs::copy(source / "materials.json", dir / "materials.json");
    fs::copy(source / "textures", dir / "textures", fs::copy_options::recursive);
    ecs::Registry r;
    content::AssetCache assets;
    auto loaded = content::loadScene(dir / "materials.json", r, assets);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    ecs::updateWorldTransforms(r);
    ASSERT_TRUE(content::exportGltf(dir / "scene.gltf", r, assets, {.separateBinary = true, .referenceTextures = true}));
    ASSERT_TRUE(fs::exists(dir / "scene.bin"));
    const auto doc = nlohmann::json::parse(*core::readFile(dir / "scene.gltf"));
    EXPECT_EQ(doc["buffers"][0]["uri"], "scene.bin");
    EXPECT_EQ(doc["buffers"][0]["byteLength"].get<std::size_t>(), fs::file_size(dir / "scene.bin"));
    std::size_t referenced = 0;
    for (const auto& image : doc["images"]) {
        const std::string uri = image.value("uri", "");
        if (uri.starts_with("data:")) continue;  // procedural textures have no file and stay embedded
        EXPECT_TRUE(uri.starts_with("textures/")) << uri;
        EXPECT_TRUE(fs::exists(dir / uri)) << uri;
        ++referenced;
    }
    EXPECT_GE(referenced, 4u) << "base colour, normal, metallic-roughness and mask images are files";
    // Read back: every referenced texture has the pixels of the file it names.
    ecs::Registry back;
    content::AssetCache backAssets;
    auto reimported = content::importGltf(dir / "scene.gltf", back, backAssets);
    ASSERT_TRUE(reimported) << reimported.error().toString();
    std::size_t checked = 0;
    for (std::uint32_t i = 0; i < backAssets.textureCount(); ++i) {
        const content::TextureAsset* t = backAssets.texture(TextureHandle{i, 0});
        bool matched = false;
        for (const auto& entry : fs::directory_iterator(dir / "textures"))
            if (auto img = content::readImageRgba8(entry.path()); img && img->pixels == t->image.pixels) matched = true;
        checked += matched;
    }
    EXPECT_GE(checked, referenced);
}

TEST(GltfRoundTripTest, APhysicalCameraKeepsEveryFieldThroughItsExtras) {
    // glTF's perspective camera holds the field of view and the near plane; exposure and lens travel in extras.
    test::TempDir dir;
    ecs::Registry ra;
    content::AssetCache aa;
    const ecs::Entity e = ra.create(ecs::Transform{vec3(1, 2, 3)});
    ra.emplace<ecs::Camera>(e, ecs::Camera{0.61f, 0.02f, 1.8f, 1.0f / 125.0f, 400.0f, 0.036f, 4.5f, true, true, 0.04f,
                                                 ecs::AntiAliasing::Fxaa, true, 1.5f, 6.0f, 0.5f, 0.2f, 0.8f, true});
    ecs::updateWorldTransforms(ra);
    ASSERT_TRUE(content::exportGltf(dir / "camera.gltf", ra, aa));
    ecs::Registry rb;
    content::AssetCache ab;
    auto imported = content::importGltf(dir / "camera.gltf", rb, ab);
    ASSERT_TRUE(imported) << imported.error().toString();
    ASSERT_EQ(imported->entities.size(), 1u);
    ASSERT_TRUE(rb.has<ecs::Camera>(imported->entities[0]));
    EXPECT_EQ(rb.get<ecs::Camera>(imported->entities[0]), ra.get<ecs::Camera>(e));
}
