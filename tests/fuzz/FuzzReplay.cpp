// main() for replaying fuzz inputs without a fuzzer: every file named on the command line (or in a directory
// named there) goes through the target's LLVMFuzzerTestOneInput once. ctest runs each target over its seed
// corpus and the inputs of fixed crashes (tests/fuzz/regressions/<target>/), in the normal and the sanitizer
// builds, so a fixed crash stays fixed.
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include <facet/core/File.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
int replay(const std::filesystem::path& file) {
    const auto bytes = facet::core::readFile(file);
    if (!bytes) {
        std::fprintf(stderr, "%s\n", bytes.error().toString().c_str());
        return 1;
    }
    return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes->data()), bytes->size());
}
}  // namespace

int main(int argc, char** argv) {
    std::size_t inputs = 0;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path arg = argv[i];
        std::error_code ec;
        if (std::filesystem::is_directory(arg, ec)) {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(arg))
                if (entry.is_regular_file()) inputs += replay(entry.path()) == 0;
        } else if (std::filesystem::is_regular_file(arg, ec)) {
            inputs += replay(arg) == 0;
        } else {
            std::fprintf(stderr, "%s: not a file or directory\n", argv[i]);
            return 2;
        }
    }
    std::printf("replayed %zu inputs\n", inputs);
    return inputs > 0 ? 0 : 1;
}
