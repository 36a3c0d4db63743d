#include <gtest/gtest.h>

#include <facet/core/File.hpp>

#include "TempDir.hpp"

using namespace facet;

TEST(FileTest, AtomicWriteReplacesContentAndLeavesNoTemporary) {
    test::TempDir dir;
    const auto file = dir / "scene.json";
    ASSERT_TRUE(core::writeFileAtomic(file, "old"));
    ASSERT_TRUE(core::writeFileAtomic(file, "new contents"));
    auto read = core::readFile(file);
    ASSERT_TRUE(read);
    EXPECT_EQ(*read, "new contents");
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
    EXPECT_EQ(entries, 1u) << "the temporary file must be renamed away";
}

TEST(FileTest, FailedWriteKeepsTheOldFile) {
    test::TempDir dir;
    const auto file = dir / "keep.json";
    ASSERT_TRUE(core::writeFileAtomic(file, "precious"));
    // Renaming a file over a non-empty directory fails after the temporary was written: the old file must stay.
    const auto blocker = dir / "blocked";
    std::filesystem::create_directory(blocker);
    test::writeText(blocker / "x", "x");
    auto failed = core::writeFileAtomic(blocker, "would be lost");
    ASSERT_FALSE(failed);
    EXPECT_EQ(failed.error().file, blocker.string());
    EXPECT_NE(failed.error().message.find("rename failed"), std::string::npos) << failed.error().message;
    EXPECT_EQ(*core::readFile(file), "precious");
    EXPECT_TRUE(std::filesystem::is_directory(blocker));
}

TEST(FileTest, WriteIntoMissingDirectoryFailsWithPath) {
    test::TempDir dir;
    auto r = core::writeFileAtomic(dir / "missing" / "a.json", "x");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().toString().find("missing/a.json"), std::string::npos);
}

TEST(FileTest, ReadMissingFileNamesIt) {
    auto r = core::readFile("/nonexistent/facet/file.json");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().file, "/nonexistent/facet/file.json");
    EXPECT_EQ(r.error().message, "file not found");
}

TEST(FileTest, ReadRefusesFilesOverTheLimit) {
    test::TempDir dir;
    test::writeText(dir / "big", std::string(100, 'x'));
    auto r = core::readFile(dir / "big", 99);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("over the limit"), std::string::npos);
    EXPECT_TRUE(core::readFile(dir / "big", 100));
}

TEST(ErrorTest, ToStringSkipsEmptyParts) {
    EXPECT_EQ((core::Error{"a.json", "/x", "bad"}).toString(), "a.json: /x: bad");
    EXPECT_EQ((core::Error{"", "/x", "bad"}).toString(), "/x: bad");
    EXPECT_EQ((core::Error{"a.json", "", "bad"}).toString(), "a.json: bad");
}
