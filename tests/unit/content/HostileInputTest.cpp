// Hostile input beyond glTF: images, mesh files and scene files that are truncated, corrupt, absurdly large or
// malformed. Each is refused with an error naming the file and the field (or line), creates nothing, and never
// crashes or allocates what the file merely claims. (The fuzz targets, tests/fuzz/, explore the same readers
// at random; the inputs they broke are replayed by fuzz.replay.*.)
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/core/File.hpp>
#include <facet/ecs/Hierarchy.hpp>

#include "TempDir.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {

bool mentions(const core::Error& e, const std::string& what) { return e.toString().find(what) != std::string::npos; }

void writeBytes(const fs::path& path, const std::string& bytes) { test::writeText(path, bytes); }

// CRC-32 as PNG chunks carry it (ISO 3309, reflected polynomial 0xEDB88320), over a chunk's type and data.
std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

// `png` with its IHDR claiming `width` x `height`, the chunk's CRC recomputed so that only the size is wrong.
std::string withSize(std::string png, std::uint32_t width, std::uint32_t height) {
    for (int i = 0; i < 4; ++i) {
        png[16 + std::size_t(i)] = char((width >> (24 - 8 * i)) & 0xFF);
        png[20 + std::size_t(i)] = char((height >> (24 - 8 * i)) & 0xFF);
    }
    const std::uint32_t crc = crc32(png.substr(12, 17));  // "IHDR" and its 13 bytes
    for (int i = 0; i < 4; ++i) png[29 + std::size_t(i)] = char((crc >> (24 - 8 * i)) & 0xFF);
    return png;
}

// A valid 16 x 8 PNG's bytes.
std::string validPng(const test::TempDir& dir) {
    content::ImageRgba8 image{16, 8, std::vector<std::uint8_t>(16 * 8 * 4, 200)};
    EXPECT_TRUE(content::writeImage(dir / "valid.png", image));
    auto bytes = core::readFile(dir / "valid.png");
    EXPECT_TRUE(bytes);
    return bytes ? *bytes : std::string();
}

}  // namespace

TEST(HostileImageTest, TruncatedCorruptAndForgedImagesAreRefusedNamingTheFile) {
    test::TempDir dir;
    const std::string png = validPng(dir);
    ASSERT_GT(png.size(), 40u);
    struct Case {
        const char* name;
        std::string bytes;
        const char* field;  // expected field ("" = any)
    };
    const std::string forged = withSize(png, 16384, 16384);  // in a file of some 100 bytes
    const std::string tooWide = withSize(png, 65536, 8);
    const Case cases[] = {
        {"empty.png", "", ""},
        {"truncated.png", png.substr(0, png.size() / 2), ""},
        {"corrupt.png", png.substr(0, 33) + std::string(png.size() - 33, '\x5a'), ""},
        {"forged.png", forged, "size"},
        {"toowide.png", tooWide, "size"},
        {"notanimage.exr", "v/1 this is not OpenEXR", ""},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        writeBytes(dir / c.name, c.bytes);
        auto rgba8 = content::readImageRgba8(dir / c.name);
        ASSERT_FALSE(rgba8);
        EXPECT_EQ(rgba8.error().file, (dir / c.name).string());
        if (*c.field) {
            EXPECT_EQ(rgba8.error().field, c.field) << rgba8.error().toString();
        }
        auto rgbaF = content::readImageRgbaF(dir / c.name);
        EXPECT_FALSE(rgbaF);
    }
    // A texture that does not read is a placeholder in a scene (with a warning), not a failed load: the asset
    // cache keeps the reference.
    content::AssetCache assets;
    auto handle = assets.loadTexture("truncated.png", dir.path(), content::ColorSpace::Srgb);
    ASSERT_TRUE(handle) << handle.error().toString();
    EXPECT_NE(assets.texture(*handle), nullptr);
}

TEST(HostileImageTest, NonFiniteTexelsAreNamed) {
    test::TempDir dir;
    content::ImageRgbaF img{2, 2, std::vector<float>(16, 1.0f)};
    img.pixels[4 * 3 + 1] = INFINITY;  // texel (1, 1)
    ASSERT_TRUE(content::writeImage(dir / "inf.exr", img, true));
    auto read = content::readImageRgbaF(dir / "inf.exr");
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().field, "texel 1,1");
}

namespace {
core::Expected<MeshHandle> loadMeshText(const test::TempDir& dir, const std::string& name, const std::string& text, content::AssetCache& assets) {
    writeBytes(dir / name, text);
    return assets.loadMesh(name, dir.path(), "/mesh");
}
}  // namespace

TEST(HostileMeshTest, MalformedMeshFilesAreRefusedNamingTheLine) {
    test::TempDir dir;
    struct Case {
        const char* name;
        std::string text;
        const char* mentioning;
    };
    std::string bigBinaryStl(84, '\0');
    const std::uint32_t count = 100000000;  // 10^8 triangles declared, none there
    std::memcpy(bigBinaryStl.data() + 80, &count, 4);
    const Case cases[] = {
        {"index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: face corner '4' names vertex 4 of 3"},
        {"relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "line 4: face corner '-4'"},
        {"texcoord.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "names texture coordinate 2 of 1"},
        {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: 'v' needs 3 or more numbers"},
        {"garbled.obj", "v 0 0\x17" "0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1"},
        {"nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "indices"},
        {"twocorners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "at least 3 corners"},
        {"huge.off", "OFF\n100000000 100000000 0\n0 0 0\n", "cannot fit"},
        {"negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", "line 6"},
        {"index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n", "vertex index '9' is not in [0, 3)"},
        {"countsinline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "the counts go on the line after"},
        {"binary.off", "OFF BINARY\n", "binary OFF is not supported"},
        {"facecomment.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 #/4/1\n", "a comment ('#') on a face line is not supported"},
        {"keyword.off", "\n777252OFF\n0 0 5\n", "the OFF keyword is [ST][C][N]OFF"},
        {"comment.off", "OFF\n# made by hand\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "comments ('#') are not supported"},
        {"header.ply", "ply\nformat ascii 1.0\nelement vertex 3\npormat ascii\nend_header\n", "unknown header keyword 'pormat'"},
        {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "no end_header"},
        {"huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\nend_header\n", "cannot fit"},
        {"index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
         "vertex index 7"},
        // Items spilled across lines: a stream reader (OpenMesh) reads the -3 as a count and looped (fuzzing).
        {"spilled.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0 -3\n0 1 2\n",
         "line 12: element vertex item 2 holds 4 values where its properties take 3"},
        {"short.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nend_header\n0 0\n1\n0 1\n",
         "line 8: missing value of y"},
        {"word.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\nabc\n", "value 'abc' of x is not a number"},
        {"count.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement face 1\nproperty list uchar int vertex_indices\n"
                      "end_header\n0\n1\n2\n256 0 1 2\n",
         "list vertex_indices has a bad count"},
        {"huge.stl", bigBinaryStl, "neither binary STL"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        content::AssetCache assets;
        auto mesh = loadMeshText(dir, c.name, c.text, assets);
        ASSERT_FALSE(mesh) << "loaded";
        EXPECT_EQ(mesh.error().file, (dir / c.name).string());
        EXPECT_TRUE(mentions(mesh.error(), c.mentioning)) << mesh.error().toString();
    }
    // The same formats, well formed, load (with comments and quads, which are triangulated).
    const std::pair<const char*, std::string> valid[] = {
        {"quad.obj", "# comment\nv 0 0 0 # trailing comment\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n"},
        {"tri.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
        {"coloured.off", "CNOFF\n3 1 0\n0 0 0 0 0 1 255 0 0\n1 0 0 0 0 1 0 255 0\n0 1 0 0 0 1 0 0 255\n3 0 1 2\n"},
        {"tri.ply", "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
    };
    for (const auto& [name, text] : valid) {
        SCOPED_TRACE(name);
        content::AssetCache assets;
        auto mesh = loadMeshText(dir, name, text, assets);
        ASSERT_TRUE(mesh) << mesh.error().toString();
        EXPECT_GE(assets.mesh(*mesh)->data.triangleCount(), 1u);
    }
}

TEST(HostileSceneTest, SelfParentingAndDeepNestingAreRefusedAndNothingIsCreated) {
    test::TempDir dir;
    const std::pair<std::string, std::string> cases[] = {
        {R"({"version": 1, "entities": [{"name": "a", "parent": "a"}]})", "/entities/0/parent"},
        {R"({"version": 1, "entities": [{"name": "a", "components": {"Transform": {"translation": )" + std::string(100000, '[') +
             std::string(100000, ']') + "}}}]}",
         "/entities/0/components/Transform/translation"},
    };
    for (const auto& [text, field] : cases) {
        SCOPED_TRACE(field);
        test::writeText(dir / "bad.json", text);
        ecs::Registry registry;
        content::AssetCache assets;
        auto loaded = content::loadScene(dir / "bad.json", registry, assets);
        ASSERT_FALSE(loaded);
        EXPECT_EQ(loaded.error().file, (dir / "bad.json").string());
        EXPECT_EQ(loaded.error().field, field) << loaded.error().toString();
        EXPECT_EQ(registry.aliveCount(), 0u);
    }
}

TEST(HostileSceneTest, AMillionEntitiesAndAHundredThousandDeepChainLoad) {
    // Large but valid: loaded, in time linear in their size (the deep chain took minutes when attaching each
    // entity walked its whole ancestry; ctest's timeout bounds this test).
    test::TempDir dir;
    for (const bool chain : {false, true}) {
        SCOPED_TRACE(chain ? "chain" : "flat");
        const int n = chain ? 100000 : 1000000;
        std::string text = R"({"version": 1, "entities": [)";
        text.reserve(std::size_t(n) * 40);
        for (int i = 0; i < n; ++i) {
            if (i) text += ",";
            text += "{\"id\": " + std::to_string(i);
            if (chain && i) text += ", \"parent\": " + std::to_string(i - 1);
            text += "}";
        }
        text += "]}";
        test::writeText(dir / "big.json", text);
        ecs::Registry registry;
        content::AssetCache assets;
        auto loaded = content::loadScene(dir / "big.json", registry, assets);
        ASSERT_TRUE(loaded) << loaded.error().toString();
        EXPECT_EQ(registry.aliveCount(), std::size_t(n));
        if (chain) {
            std::size_t depth = 0;
            for (ecs::Entity e = loaded->back(); !ecs::parentOf(registry, e).isNull(); e = ecs::parentOf(registry, e)) ++depth;
            EXPECT_EQ(depth, std::size_t(n - 1));
        }
    }
}
