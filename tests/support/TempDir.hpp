#pragma once
// A fresh temporary directory, removed with everything in it when the object goes away.
#include <filesystem>

namespace facet::test {

class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::filesystem::path& p) const { return path_ / p; }

private:
    std::filesystem::path path_;
};

// Writes `text` to `path` (test set-up helper; aborts the test on failure).
void writeText(const std::filesystem::path& path, const std::string& text);

}  // namespace facet::test
