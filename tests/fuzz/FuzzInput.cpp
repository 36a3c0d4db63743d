#include "FuzzInput.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace facet::fuzz {

std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, const std::string& extension) {
    static const std::filesystem::path dir = [] {
        std::error_code ec;
        std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : std::filesystem::temp_directory_path(ec);
        auto d = base / ("facet-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d, ec);
        return d;
    }();
    const auto path = dir / ("input" + extension);
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        if (size) std::fwrite(data, 1, size, f);
        std::fclose(f);
    }
    return path;
}

}  // namespace facet::fuzz
