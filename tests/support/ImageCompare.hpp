#pragma once
// Golden-image comparison through OpenImageIO's ImageBufAlgo::compare: a pixel fails when any channel differs
// by more than `channelThreshold` (0..1); the images match when at most `maxFailingPercent` of pixels fail.
// Defaults are Filament's renderdiff tolerance on Mesa: 5/255 per channel on at most 0.1% of pixels.
#include <filesystem>
#include <string>

#include <facet/content/Image.hpp>

namespace facet::test {

struct CompareTolerance {
    double channelThreshold = 5.0 / 255.0;
    double maxFailingPercent = 0.1;
};

struct CompareResult {
    bool match = false;
    std::size_t failingPixels = 0;
    double failingPercent = 0.0;
    double maxError = 0.0;
    std::string message;
};

CompareResult compareImages(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                            const CompareTolerance& tolerance);

// Writes |actual - expected| * 8 (so 5/255 differences become visible) as a PNG.
void writeDiffImage(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                    const std::filesystem::path& path);

}  // namespace facet::test
