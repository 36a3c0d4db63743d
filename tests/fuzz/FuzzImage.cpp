// Fuzz target: the image readers (OpenImageIO: 8-bit and float reads) for the format FACET_FUZZ_EXTENSION names
// (.png, .jpg, .hdr, .exr: one executable each, so that each corpus stays one format). A read either gives an
// image whose pixel count matches its size or an error; nothing crashes.
#include <cstdlib>

#include <facet/content/Image.hpp>

#include "FuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = facet::fuzz::writeInput(data, size, FACET_FUZZ_EXTENSION);
    if (auto rgba8 = facet::content::readImageRgba8(file))
        if (rgba8->pixels.size() != std::size_t(rgba8->width) * std::size_t(rgba8->height) * 4) std::abort();
    if (auto rgbaf = facet::content::readImageRgbaF(file))
        if (rgbaf->pixels.size() != std::size_t(rgbaf->width) * std::size_t(rgbaf->height) * 4) std::abort();
    return 0;
}
