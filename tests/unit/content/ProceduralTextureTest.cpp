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
// Saves the scene in `r`, loads it again and checks the first entity's texture slot has the same parameters.
void expectSavedAndReloaded(const ecs::Registry& r, const content::AssetCache& assets, TextureHandle ecs::Material::*slot,
                            const ProceduralTexture& expected) {
    auto text = content::sceneToText(r, assets, {});
    ASSERT_TRUE(text);
    ecs::Registry again;
    content::AssetCache againAssets;
    auto reloaded = content::loadSceneFromText(*text, "saved", {}, again, againAssets);
    ASSERT_TRUE(reloaded) << reloaded.error().toString();
    EXPECT_EQ(againAssets.texture(again.get<ecs::Material>(reloaded->front()).*slot)->procedural, expected);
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
    expectSavedAndReloaded(r, assets, &ecs::Material::baseColorTexture, *t->procedural);
    auto bad = content::loadSceneFromText(R"({"version": 1, "entities": [{"components": {"Material": {
        "baseColorTexture": {"procedural": {"pattern": "voronoi"}}}}}]})", "inline", {}, r, assets);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "/entities/0/components/Material/baseColorTexture/procedural/pattern");
}

namespace {
float valueAt(const ProceduralTexture& p, float u, float v) {
    auto img = content::generateProceduralTexture(p);
    EXPECT_TRUE(img) << img.error().toString();
    return red(*img, int(u * float(p.resolution)), int(v * float(p.resolution)));
}
ProceduralTexture shapesPattern(std::vector<content::SdfShape2D> shapes) {
    ProceduralTexture p;
    p.pattern = ProceduralTexture::Pattern::Shapes;
    p.resolution = 200;
    p.scale = 1;
    p.edge = 0.005f;
    p.shapes = std::move(shapes);
    return p;
}
using Kind = content::SdfShape2D::Kind;
using Op = content::SdfShape2D::Op;
}  // namespace

TEST(ProceduralTextureTest, SdfShapesCombineByTheirOperators) {
    // A disc of radius 0.3 with a 0.1 x 0.1 box cut from its middle: a ring with a square hole.
    const content::SdfShape2D disc{Kind::Circle, vec2(0.0f), vec2(0.3f), 0.0f, Op::Union, 0.05f};
    const content::SdfShape2D hole{Kind::Box, vec2(0.0f), vec2(0.1f), 0.0f, Op::Subtract, 0.05f};
    const ProceduralTexture cut = shapesPattern({disc, hole});
    EXPECT_EQ(valueAt(cut, 0.5f, 0.5f), 0.0f) << "inside the subtracted box";
    EXPECT_EQ(valueAt(cut, 0.5f + 0.2f, 0.5f), 1.0f) << "in the disc, outside the box";
    EXPECT_EQ(valueAt(cut, 0.5f + 0.4f, 0.5f), 0.0f) << "outside the disc";
    // Intersection keeps only the box.
    content::SdfShape2D keep = hole;
    keep.op = Op::Intersect;
    const ProceduralTexture both = shapesPattern({disc, keep});
    EXPECT_EQ(valueAt(both, 0.5f, 0.5f), 1.0f);
    EXPECT_EQ(valueAt(both, 0.5f + 0.2f, 0.5f), 0.0f);
    // Two discs 0.3 apart with radius 0.12: a hard union leaves a gap at the midpoint, a smooth union of
    // radius 0.15 bridges it (smooth min lies below both distances by up to k/4 where they are equal).
    content::SdfShape2D left{Kind::Circle, vec2(-0.15f, 0.0f), vec2(0.12f), 0.0f, Op::Union, 0.15f};
    content::SdfShape2D right = left;
    right.center.x = 0.15f;
    EXPECT_EQ(valueAt(shapesPattern({left, right}), 0.5f, 0.5f), 0.0f);
    right.op = Op::SmoothUnion;
    EXPECT_EQ(valueAt(shapesPattern({left, right}), 0.5f, 0.5f), 1.0f);
    EXPECT_EQ(valueAt(shapesPattern({left, right}), 0.5f, 0.5f + 0.3f), 0.0f) << "far away both stay outside";
    // Rounded box corners are cut: the corner point of a 0.2 box with rounding 0.1 is outside.
    const content::SdfShape2D rounded{Kind::Box, vec2(0.0f), vec2(0.2f), 0.1f, Op::Union, 0.05f};
    EXPECT_EQ(valueAt(shapesPattern({rounded}), 0.5f + 0.19f, 0.5f + 0.19f), 0.0f);
    EXPECT_EQ(valueAt(shapesPattern({rounded}), 0.5f + 0.19f, 0.5f), 1.0f);
}

TEST(ProceduralTextureTest, SdfShapesRoundTripThroughScenesAndRejectBadValues) {
    ecs::Registry r;
    content::AssetCache assets;
    const std::string scene = R"({"version": 1, "entities": [{"components": {"Material": {
        "metallicRoughnessTexture": {"procedural": {"pattern": "shapes", "resolution": 16, "shapes": [
            {"kind": "circle", "center": [0.1, -0.1], "radius": 0.3},
            {"kind": "box", "halfExtents": [0.2, 0.05], "rounding": 0.02, "op": "smoothSubtract", "k": 0.04}]}}}}}]})";
    auto loaded = content::loadSceneFromText(scene, "inline", {}, r, assets);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const auto* t = assets.texture(r.get<ecs::Material>(loaded->front()).metallicRoughnessTexture);
    ASSERT_TRUE(t && t->procedural);
    ASSERT_EQ(t->procedural->shapes.size(), 2u);
    EXPECT_EQ(t->procedural->shapes[1].op, Op::SmoothSubtract);
    EXPECT_EQ(t->procedural->shapes[1].size, vec2(0.2f, 0.05f));
    expectSavedAndReloaded(r, assets, &ecs::Material::metallicRoughnessTexture, *t->procedural);

    const std::pair<const char*, const char*> bad[] = {
        {R"("shapes": [])", "/shapes"},
        {R"("shapes": [{"kind": "star"}])", "/shapes/0/kind"},
        {R"("shapes": [{"kind": "circle", "radius": -1}])", "/shapes/0/radius"},
        {R"("shapes": [{"kind": "box", "op": "xor"}])", "/shapes/0/op"},
        {R"("shapes": [{"kind": "box", "halfExtents": [0.1, 0.1], "rounding": 0.5}])", "/shapes/0/rounding"},
    };
    for (const auto& [body, field] : bad) {
        SCOPED_TRACE(body);
        const std::string text2 = std::string(R"({"version": 1, "entities": [{"components": {"Material": {"baseColorTexture": {"procedural": {"pattern": "shapes", )") +
                                  body + "}}}}}]}";
        auto result = content::loadSceneFromText(text2, "inline", {}, r, assets);
        ASSERT_FALSE(result);
        EXPECT_EQ(result.error().field, std::string("/entities/0/components/Material/baseColorTexture/procedural") + field);
    }
}
