#pragma once
// Golden-image comparison. A pixel fails when any channel differs from the golden by more than
// `channelThreshold` (0..1); the images match when
//   - at most `maxFailingPercent` of the pixels fail (Filament's renderdiff tolerance on Mesa: 5/255 on at most
//     0.1% of pixels), and
//   - no failing pixel is wrong by more than `maxChannelError`, unless the golden's 3x3 neighbourhood holds its
//     value (each channel within the neighbourhood's [min, max] widened by the threshold): an edge that moved
//     by a pixel (a triangle's or a shadow's edge rasterised by another CPU's llvmpipe JIT) is explained, a
//     wrong colour is not.
// So the few pixels allowed to fail cannot be arbitrarily wrong.
#include <filesystem>
#include <string>

#include <facet/content/Image.hpp>

namespace facet::test {

struct CompareTolerance {
    double channelThreshold = 5.0 / 255.0;
    double maxFailingPercent = 0.1;
    double maxChannelError = 16.0 / 255.0;  // for failing pixels their neighbourhood does not explain
};

struct CompareResult {
    bool match = false;
    std::size_t failingPixels = 0;
    double failingPercent = 0.0;
    double maxError = 0.0;             // over every pixel, 0..1
    std::size_t unexplainedPixels = 0;  // failing pixels whose golden neighbourhood does not hold their value
    double maxUnexplainedError = 0.0;  // 0..1
    std::string message;
};

CompareResult compareImages(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                            const CompareTolerance& tolerance);

// Writes |actual - expected| * 8 (so 5/255 differences become visible) as a PNG.
void writeDiffImage(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                    const std::filesystem::path& path);

}  // namespace facet::test
