// Formats by extension, in any case: the one decision the engine and the CLI share (a name that passes the CLI's
// validation is written in the format it names).
#include <gtest/gtest.h>

#include <facet/content/FileFormat.hpp>

using facet::content::FileFormat;
using facet::content::fileFormatOf;

TEST(FileFormatTest, ExtensionsInAnyCaseNameTheirFormat) {
    EXPECT_EQ(fileFormatOf("shot.png"), FileFormat::Png);
    EXPECT_EQ(fileFormatOf("Shot.EXR"), FileFormat::Exr);
    EXPECT_EQ(fileFormatOf("a/b.Hdr"), FileFormat::Hdr);
    EXPECT_EQ(fileFormatOf("x.JPEG"), FileFormat::Jpeg);
    EXPECT_EQ(fileFormatOf("x.jpg"), FileFormat::Jpeg);
    EXPECT_EQ(fileFormatOf("x.TGA"), FileFormat::Tga);
    EXPECT_EQ(fileFormatOf("Model.Glb"), FileFormat::Glb);
    EXPECT_EQ(fileFormatOf("model.gltf"), FileFormat::Gltf);
    EXPECT_EQ(fileFormatOf("scene.JSON"), FileFormat::SceneJson);
    EXPECT_TRUE(facet::content::isHdrImage(fileFormatOf("Shot.EXR")));
    EXPECT_FALSE(facet::content::isHdrImage(fileFormatOf("shot.png")));
    EXPECT_TRUE(facet::content::isModel(fileFormatOf("Model.Glb")));
}

TEST(FileFormatTest, OtherNamesAreUnknown) {
    for (const char* name : {"shot", "shot.bmp", "shot.png.bak", ".png", "dir.png/", "x.exr "})
        EXPECT_EQ(fileFormatOf(name), FileFormat::Unknown) << name;
}
