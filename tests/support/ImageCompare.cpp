#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cstdlib>

#include "ImageCompare.hpp"

namespace facet::test {
namespace {
OIIO::ImageBuf wrap(const content::ImageRgba8& image) {
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, image.pixels.data());
    return buf;
}
}  // namespace

CompareResult compareImages(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                            const CompareTolerance& tolerance) {
    CompareResult r;
    if (actual.width != expected.width || actual.height != expected.height) {
        r.message = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " differs from golden " +
                    std::to_string(expected.width) + "x" + std::to_string(expected.height);
        return r;
    }
    const OIIO::ImageBuf a = wrap(actual), b = wrap(expected);
    const auto cmp = OIIO::ImageBufAlgo::compare(a, b, float(tolerance.channelThreshold), float(tolerance.channelThreshold));
    r.failingPixels = cmp.nfail;
    r.failingPercent = 100.0 * double(cmp.nfail) / double(std::size_t(actual.width) * actual.height);
    r.maxError = cmp.maxerror;
    // (cmp.error is also set whenever any pixel fails, so it is not used: the size check above covers misuse.)
    r.match = r.failingPercent <= tolerance.maxFailingPercent;
    r.message = std::to_string(r.failingPixels) + " pixels (" + std::to_string(r.failingPercent) +
                "%) differ by more than " + std::to_string(tolerance.channelThreshold * 255.0) +
                "/255; allowed " + std::to_string(tolerance.maxFailingPercent) + "%; max error " +
                std::to_string(r.maxError * 255.0) + "/255";
    return r;
}

void writeDiffImage(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                    const std::filesystem::path& path) {
    content::ImageRgba8 diff{actual.width, actual.height, std::vector<std::uint8_t>(actual.pixels.size())};
    for (std::size_t i = 0; i < actual.pixels.size() && i < expected.pixels.size(); ++i)
        diff.pixels[i] = (i % 4 == 3) ? 255
                                      : std::uint8_t(std::min(255, 8 * std::abs(int(actual.pixels[i]) - int(expected.pixels[i]))));
    (void)content::writeImage(path, diff);
}

}  // namespace facet::test
