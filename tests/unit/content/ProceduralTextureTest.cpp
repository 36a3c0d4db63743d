#include <gtest/gtest.h>

#include <cmath>

#include <facet/content/AssetCache.hpp>
#include <facet/content/ProceduralTexture.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/ecs/Components.hpp>

using namespace facet;
using content::ProceduralTexture;

namespace {
float red(const content::ImageRgba8& img, int x, int y) {
    return float(img.pixels[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 4]) / 255.0f;
}
}  // namespace

TEST(ProceduralTextureTest, CheckerAndCirclesFollowTheirDefinitions) {
    ProceduralTexture p;
    p.pattern = ProceduralTexture::Pattern::Checker;
    p.resolution = 64;
    p.scale = 4;
    auto img = content::generateProceduralTexture(p);
    ASSERT_TRUE(img);
    EXPECT_EQ(red(*img, 0, 0), 0.0f);    // cell (0,0): low
    EXPECT_EQ(red(*img, 16, 0), 1.0f);   // cell (1,0): high
    EXPECT_EQ(red(*img, 16, 16), 0.0f);  // cell (1,1): low
    p.pattern = ProceduralTexture::Pattern::Circles;
    p.radius = 0.25f;
    img = content::generateProceduralTexture(p);
    ASSERT_TRUE(img);
    EXPECT_EQ(red(*img, 8, 8), 1.0f) << "cell centre is inside the disc";
    EXPECT_EQ(red(*img, 0, 0), 0.0f) << "cell corner is outside";
}

TEST(ProceduralTextureTest, NoiseIsDeterministicSeededBoundedAndTiles) {
    ProceduralTexture p;
    p.pattern = ProceduralTexture::Pattern::Fbm;
    p.resolution = 128;
    auto a = content::generateProceduralTexture(p), b = content::generateProceduralTexture(p);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->pixels, b->pixels);
    p.seed = 2;
    auto c = content::generateProceduralTexture(p);
    EXPECT_NE(a->pixels, c->pixels);
    // The lattice wraps: the jump across the left/right (and top/bottom) edge is like any neighbour step.
    double across = 0, inside = 0;
    for (int y = 0; y < 128; ++y) {
        across += std::abs(red(*a, 127, y) - red(*a, 0, y));
        inside += std::abs(red(*a, 64, y) - red(*a, 65, y));
    }
    EXPECT_LT(across, 3.0 * inside + 1.0) << "seamless tiling";
    float lo = 1, hi = 0;
    for (int i = 0; i < 128 * 128; ++i) {
        lo = std::min(lo, red(*a, i % 128, i / 128));
        hi = std::max(hi, red(*a, i % 128, i / 128));
    }
    EXPECT_GT(hi - lo, 0.3f) << "uses the range";
}

TEST(ProceduralTextureTest, ParametersAreValidatedAndCached) {
    ProceduralTexture p;
    p.resolution = 5;
    EXPECT_EQ(content::generateProceduralTexture(p).error().field, "resolution");
    p = {};
    p.octaves = 40;
    EXPECT_EQ(content::generateProceduralTexture(p).error().field, "octaves");
    content::AssetCache assets;
    const auto h1 = assets.proceduralTexture({}, content::ColorSpace::Srgb);
    const auto h2 = assets.proceduralTexture({}, content::ColorSpace::Srgb);
    ASSERT_TRUE(h1 && h2);
    EXPECT_EQ(*h1, *h2) << "one texture per parameter set";
    EXPECT_EQ(assets.textureCount(), 1u);
}

TEST(ProceduralTextureTest, ScenesReferenceThemByParametersAndSaveThemBack) {
    ecs::Registry r;
    content::AssetCache assets;
    const std::string scene = R"({"version": 1, "entities": [{"components": {"Material": {
        "baseColorTexture": {"procedural": {"pattern": "stripes", "scale": 4, "resolution": 32, "low": [1, 0, 0, 1], "high": [0, 0, 1, 1]}}}}}]})";
    auto loaded = content::loadSceneFromText(scene, "inline", {}, r, assets);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const auto* t = assets.texture(r.get<ecs::Material>(loaded->front()).baseColorTexture);
    ASSERT_TRUE(t && t->procedural);
    EXPECT_EQ(t->image.width, 32);
    EXPECT_EQ(t->image.pixels[0], 255) << "first stripe is low = red";
    auto text = content::sceneToText(r, assets, {});
    ASSERT_TRUE(text);
    ecs::Registry again;
    content::AssetCache againAssets;
    auto reloaded = content::loadSceneFromText(*text, "saved", {}, again, againAssets);
    ASSERT_TRUE(reloaded) << reloaded.error().toString();
    EXPECT_EQ(againAssets.texture(again.get<ecs::Material>(reloaded->front()).baseColorTexture)->procedural, t->procedural);
    auto bad = content::loadSceneFromText(R"({"version": 1, "entities": [{"components": {"Material": {
        "baseColorTexture": {"procedural": {"pattern": "voronoi"}}}}}]})", "inline", {}, r, assets);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "/entities/0/components/Material/baseColorTexture/procedural/pattern");
}
