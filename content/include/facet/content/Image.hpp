#pragma once
// Images in memory and on disk through OpenImageIO. Pixels are stored top row first.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <facet/core/Error.hpp>

namespace facet::content {

// 8-bit RGBA, values as stored in the file (sRGB-encoded for colour images).
struct ImageRgba8 {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4
};

// 32-bit float RGBA, linear.
struct ImageRgbaF {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  // width * height * 4
};

// IEC 61966-2-1 sRGB decoding of one stored value in [0, 1] to linear.
inline float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}
// IEC 61966-2-1 sRGB encoding of one linear value in [0, 1].
inline double linearToSrgb(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

// Largest width or height accepted from a file or a request (keeps absurd sizes from allocating gigabytes).
inline constexpr int kMaxImageDimension = 16384;
// Largest decoded image read from a file (the file's channels plus the RGBA expansion, at the type read; 16384^2
// RGBA8 fits): a header claiming 16384 x 16384 float texels in a few bytes is refused before anything is
// allocated. Files with more than 4 channels are read for their first 4.
inline constexpr std::size_t kMaxDecodedImageBytes = std::size_t(1) << 31;

// Writes by extension: .png (8-bit), .jpg, .tga; atomic (never leaves a partial file at `path`).
core::Expected<void> writeImage(const std::filesystem::path& path, const ImageRgba8& image);
// Writes by extension: .exr (half by default, float when `fullFloat`), .hdr; atomic. Half floats hold at most
// 65504: larger magnitudes are clamped to it, with a warning naming the file (never written as Inf).
core::Expected<void> writeImage(const std::filesystem::path& path, const ImageRgbaF& image, bool fullFloat = false);

// Reads any format OpenImageIO knows, converted to 8-bit RGBA (missing channels: grey -> RGB, alpha = 255).
// A 0x0 or over-16384 image fails with field "size"; a missing or undecodable file with an empty field.
core::Expected<ImageRgba8> readImageRgba8(const std::filesystem::path& path);

// Reads an image as linear float RGBA (HDR environments: equirectangular .hdr/.exr). Values are as stored: no
// transfer function is applied, so 8-bit sRGB files are not linearised here. Non-finite texels are errors naming
// the first one (an environment with NaN would poison every reflection).
core::Expected<ImageRgbaF> readImageRgbaF(const std::filesystem::path& path);

// An image for use as a texture, at the precision of its file: `rgba8` always (previews, export), plus the full
// data when the file holds more than 8 bits per channel: `rgba16` (unsigned normalised, 9-16-bit integer files
// such as 16-bit PNG) or `rgbaF` (float files: EXR, HDR; linear). At most one of the two is non-empty.
struct TextureImage {
    ImageRgba8 rgba8;
    std::vector<std::uint16_t> rgba16;  // width * height * 4
    std::vector<float> rgbaF;           // width * height * 4
};
core::Expected<TextureImage> readTextureImage(const std::filesystem::path& path);

// The visible stand-in for a texture that cannot be read: an 8x8 magenta/black checker.
ImageRgba8 placeholderImage();

}  // namespace facet::content
