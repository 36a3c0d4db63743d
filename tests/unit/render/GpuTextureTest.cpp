// GPU copies of textures keep the precision of their source: 16-bit data maps exactly, 16-bit sRGB colour decoded
// to linear, float textures in half float. Read back from the uploaded level 0.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>
#include <facet/render/internal/GpuAssets.hpp>

#include "GlTestContext.hpp"
#include "TempDir.hpp"

using namespace facet;

namespace {
class GpuTextureTest : public test::GlTest {};

TextureHandle addDeep(content::AssetCache& assets, content::ColorSpace cs, const std::string& key) {
    std::vector<std::uint16_t> deep;
    content::ImageRgba8 view{4, 1, {}};
    for (std::uint16_t i = 0; i < 4; ++i) {
        deep.insert(deep.end(), {std::uint16_t(30000 + i), std::uint16_t(1000 + i), 65535, 65535});
        view.pixels.insert(view.pixels.end(), {117, 4, 255, 255});
    }
    return assets.addTexture(view, cs, key, deep);
}

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
}  // namespace

TEST_F(GpuTextureTest, SixteenBitLinearTexturesAreExactOnTheGpu) {
    content::AssetCache assets;
    const TextureHandle h = addDeep(assets, content::ColorSpace::Linear, "deep-linear");
    render::GpuAssets gpu;
    const render::gl::Texture2D* t = gpu.texture(h, assets);
    ASSERT_TRUE(t);
    const std::vector<float> texels = t->readRgbaF(0);
    for (int i = 0; i < 4; ++i) {
        // Distinct texels that 8-bit storage would merge, each within half a 16-bit step of its value.
        EXPECT_NEAR(texels[std::size_t(i) * 4 + 0], float(30000 + i) / 65535.0f, 0.5f / 65535.0f);
        EXPECT_NEAR(texels[std::size_t(i) * 4 + 1], float(1000 + i) / 65535.0f, 0.5f / 65535.0f);
    }
    EXPECT_NE(texels[0], texels[4]);
}

TEST_F(GpuTextureTest, SixteenBitSrgbTexturesAreDecodedToLinearHalfFloat) {
    content::AssetCache assets;
    const TextureHandle h = addDeep(assets, content::ColorSpace::Srgb, "deep-srgb");
    render::GpuAssets gpu;
    const std::vector<float> texels = gpu.texture(h, assets)->readRgbaF(0);
    for (int i = 0; i < 4; ++i) {
        const float expected = srgbToLinear(float(1000 + i) / 65535.0f);
        EXPECT_NEAR(texels[std::size_t(i) * 4 + 1], expected, expected * 1e-3f);  // half: 11-bit significand
    }
    EXPECT_LT(texels[1], texels[5]) << "dark steps below 8-bit sRGB resolution stay distinct";
}

TEST_F(GpuTextureTest, FloatTexturesKeepHdrValues) {
    test::TempDir dir;
    ASSERT_TRUE(content::writeImage(dir / "hdr.exr", content::ImageRgbaF{1, 1, {1000.0f, 3.5f, 1e5f, 1.0f}}, true));
    content::AssetCache assets;
    const TextureHandle h = *assets.loadTexture("hdr.exr", dir.path(), content::ColorSpace::Srgb);
    render::GpuAssets gpu;
    const std::vector<float> texels = gpu.texture(h, assets)->readRgbaF(0);
    EXPECT_EQ(texels[0], 1000.0f) << "float sources are linear: no sRGB decode";
    EXPECT_EQ(texels[1], 3.5f);
    EXPECT_EQ(texels[2], 65504.0f) << "clamped to the largest half, never Inf";
}
