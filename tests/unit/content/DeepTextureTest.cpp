// Textures deeper than 8 bits keep their precision from file to asset: 16-bit integer and float files.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>

#include "TempDir.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {
// A 16x1 RGB ramp whose neighbouring texels differ by 1/65535: identical once reduced to 8 bits.
std::vector<std::uint16_t> fineRamp() {
    std::vector<std::uint16_t> ramp;
    for (std::uint16_t i = 0; i < 16; ++i) ramp.insert(ramp.end(), {std::uint16_t(30000 + i), std::uint16_t(1000 + i), 65535});
    return ramp;
}

void write16BitPng(const fs::path& path, const std::vector<std::uint16_t>& rgb) {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(16, 1, 3, OIIO::TypeDesc::UINT16)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, rgb.data()));
    ASSERT_TRUE(out->close());
}
}  // namespace

TEST(DeepTextureTest, SixteenBitPngKeepsEveryBit) {
    test::TempDir dir;
    const auto ramp = fineRamp();
    write16BitPng(dir / "ramp16.png", ramp);
    content::AssetCache assets;
    auto h = assets.loadTexture("ramp16.png", dir.path(), content::ColorSpace::Linear);
    ASSERT_TRUE(h);
    const content::TextureAsset* t = assets.texture(*h);
    ASSERT_EQ(t->pixels16.size(), 16u * 4u);
    EXPECT_TRUE(t->pixelsFloat.empty());
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_EQ(t->pixels16[i * 4 + 0], ramp[i * 3 + 0]);
        EXPECT_EQ(t->pixels16[i * 4 + 1], ramp[i * 3 + 1]);
        EXPECT_EQ(t->pixels16[i * 4 + 3], 65535) << "missing alpha is opaque";
    }
    // The 8-bit view is the rounded value (30000/65535 * 255 = 116.7 -> 117).
    EXPECT_EQ(t->image.pixels[0], 117);
}

TEST(DeepTextureTest, FloatFilesKeepValuesAboveOneAndEightBitFilesStayEightBit) {
    test::TempDir dir;
    content::ImageRgbaF hdr{2, 1, {0.25f, 3.5f, 1000.0f, 1.0f, 1e-4f, 0.0f, 0.5f, 0.5f}};
    ASSERT_TRUE(content::writeImage(dir / "emissive.exr", hdr, true));
    content::ImageRgba8 ldr{1, 1, {10, 20, 30, 40}};
    ASSERT_TRUE(content::writeImage(dir / "plain.png", ldr));
    content::AssetCache assets;
    const content::TextureAsset* f = assets.texture(*assets.loadTexture("emissive.exr", dir.path(), content::ColorSpace::Srgb));
    ASSERT_EQ(f->pixelsFloat.size(), 8u);
    EXPECT_EQ(f->pixelsFloat, hdr.pixels);
    EXPECT_EQ(f->image.pixels[1], 255) << "the 8-bit view saturates";
    const content::TextureAsset* p = assets.texture(*assets.loadTexture("plain.png", dir.path(), content::ColorSpace::Srgb));
    EXPECT_TRUE(p->pixels16.empty());
    EXPECT_TRUE(p->pixelsFloat.empty());
    EXPECT_EQ(p->image.pixels, ldr.pixels);
}
