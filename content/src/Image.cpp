// Image file IO via OpenImageIO. Writes go to a temporary file in the same directory, then rename over the target,
// so a failed write leaves the previous file intact. OIIO picks the format from the file name, so the temporary
// keeps the real extension.
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <fstream>
#include <cstring>
#include <cmath>
#include <memory>
#include <cstdio>

#include <facet/content/Image.hpp>
#include <facet/core/Log.hpp>

namespace facet::content {
namespace {

std::filesystem::path temporaryBeside(const std::filesystem::path& path) {
    std::string name = ".";
    name += path.stem().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += path.extension().string();
    std::filesystem::path tmp = path;
    tmp.replace_filename(name);
    return tmp;
}

core::Expected<void> writePixels(const std::filesystem::path& path, int width, int height, OIIO::TypeDesc type,
                                 OIIO::TypeDesc fileType, const void* data) {
    if (width <= 0 || height <= 0 || width > kMaxImageDimension || height > kMaxImageDimension)
        return core::fail(path.string(), "", "invalid image size " + std::to_string(width) + "x" + std::to_string(height));
    const std::filesystem::path tmp = temporaryBeside(path);
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) return core::fail(path.string(), "", "unsupported image format '" + path.extension().string() + "'");
    OIIO::ImageSpec spec(width, height, 4, fileType);
    // Our pixels carry straight (unassociated) alpha, as glTF and PNG define it; without this OIIO would treat
    // them as premultiplied and divide colour by alpha on the way out.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(tmp.string(), spec)) return core::fail(path.string(), "", "cannot open for writing: " + out->geterror());
    const bool ok = out->write_image(type, data) && out->close();
    if (!ok) {
        const std::string reason = out->geterror();
        std::remove(tmp.c_str());
        return core::fail(path.string(), "", "write failed: " + reason);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        return core::fail(path.string(), "", "rename failed: " + ec.message());
    }
    return {};
}

}  // namespace

core::Expected<void> writeImage(const std::filesystem::path& path, const ImageRgba8& image) {
    return writePixels(path, image.width, image.height, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8,
                       image.pixels.data());
}

core::Expected<void> writeImage(const std::filesystem::path& path, const ImageRgbaF& image, bool fullFloat) {
    if (!fullFloat) {
        // Half floats end at 65504: a brighter value (a sun, its mirror reflection, in nits) would be written as
        // Inf, which every reader then refuses. Clamped to the largest half instead, and said once.
        constexpr float kHalfMax = 65504.0f;
        std::size_t beyond = 0;
        for (float v : image.pixels) beyond += std::abs(v) > kHalfMax ? 1u : 0u;
        if (beyond) {
            std::vector<float> clamped(image.pixels);
            for (float& v : clamped) v = std::clamp(v, -kHalfMax, kHalfMax);
            core::logWarning(path.string() + ": " + std::to_string(beyond) +
                             " values beyond the half-float range (65504) were clamped to it; write 32-bit floats to keep them");
            return writePixels(path, image.width, image.height, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::HALF, clamped.data());
        }
    }
    return writePixels(path, image.width, image.height, OIIO::TypeDesc::FLOAT,
                       fullFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF, image.pixels.data());
}

namespace {
constexpr std::uint64_t kMaxTexelsPerFileByte = 4096;

// OpenEXR headers, checked before OpenImageIO opens the file (OpenEXR file layout: magic 76 2f 31 01, a version
// word whose bit 12 marks multi-part files, then per part (name, type, size, value) attributes ending in an
// empty name; "dataWindow", a box2i, bounds the pixels). OpenEXR allocates what the header declares while
// OpenImageIO opens the file, before Facet sees a spec: an attribute claiming 1.7 GiB in a 740-byte file made it
// allocate that much (found by fuzzing). Refused: an attribute longer than the file, a data window outside
// [1, 16384] per side or with more texels per byte of file than any codec reaches. A header this cannot follow
// is left to OpenImageIO, which reports it.
core::Expected<void> checkExrHeader(const std::filesystem::path& path, std::uintmax_t fileBytes) {
    std::ifstream in(path, std::ios::binary);
    std::string head(8, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    auto u32 = [&](std::size_t at) {
        std::uint32_t v = 0;
        std::memcpy(&v, head.data() + at, 4);
        return v;
    };
    if (in.gcount() < 8 || u32(0) != 20000630u) return {};  // not OpenEXR (the magic number 76 2f 31 01)
    head.resize(std::size_t(1) << 16);  // the headers: the first 64 KiB
    in.read(head.data() + 8, std::streamsize(head.size() - 8));
    head.resize(8 + std::size_t(in.gcount()));
    const bool multipart = (u32(4) >> 12) & 1u;
    std::size_t at = 8;
    for (int part = 0; part < 64; ++part) {
        bool empty = true;
        while (true) {
            const std::size_t nameEnd = head.find('\0', at);
            if (nameEnd == std::string::npos) return {};
            const std::string name = head.substr(at, nameEnd - at);
            at = nameEnd + 1;
            if (name.empty()) break;  // end of this part's header
            empty = false;
            const std::size_t typeEnd = head.find('\0', at);
            if (typeEnd == std::string::npos || typeEnd + 5 > head.size()) return {};
            const std::string type = head.substr(at, typeEnd - at);
            const std::uint32_t size = u32(typeEnd + 1);
            at = typeEnd + 5;
            if (size > fileBytes - std::min<std::uintmax_t>(fileBytes, at))
                return core::fail(path.string(), "header", "OpenEXR attribute '" + name + "' claims " + std::to_string(size) +
                                                               " bytes; the file has " + std::to_string(fileBytes));
            if (size > head.size() - at) return {};
            if (name == "dataWindow" && type == "box2i" && size == 16) {
                std::int32_t box[4];
                std::memcpy(box, head.data() + at, 16);
                const std::int64_t w = std::int64_t(box[2]) - box[0] + 1, h = std::int64_t(box[3]) - box[1] + 1;
                if (w <= 0 || h <= 0 || w > kMaxImageDimension || h > kMaxImageDimension ||
                    std::uint64_t(w) * std::uint64_t(h) > std::uint64_t(fileBytes) * kMaxTexelsPerFileByte)
                    return core::fail(path.string(), "size", "the OpenEXR header declares " + std::to_string(w) + "x" + std::to_string(h) + " pixels in " +
                                                                 std::to_string(fileBytes) + " bytes: out of range (1 to 16384 per side, at most " +
                                                                 std::to_string(kMaxTexelsPerFileByte) + " texels per byte of file)");
            }
            at += size;
        }
        if (!multipart || empty) break;
    }
    return {};
}

// Opens an image for reading, refusing missing files and sizes outside [1, 16384] (field "size").
core::Expected<std::unique_ptr<OIIO::ImageInput>> openImage(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return core::fail(path.string(), "", "image file not found");
    const std::uintmax_t fileBytes = std::filesystem::file_size(path, ec);
    if (ec) return core::fail(path.string(), "", "cannot read image: " + ec.message());
    if (auto exr = checkExrHeader(path, fileBytes); !exr) return std::unexpected(exr.error());
    // Keep straight alpha as stored: by default OIIO premultiplies colour by alpha on read, which would darken
    // every partly transparent texel of a glTF texture (glTF 2.0 spec: colour is not premultiplied).
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) return core::fail(path.string(), "", "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxImageDimension || spec.height > kMaxImageDimension)
        return core::fail(path.string(), "size", "image size " + std::to_string(spec.width) + "x" +
                                                     std::to_string(spec.height) + " is out of range (1 to 16384 per side)");
    // A header may claim any size: more texels per byte of file than any of these codecs reaches (deflate stops
    // near 1032:1 on bytes, flat JPEG blocks and RGBE runs well below 4096 texels per byte) means a truncated or
    // forged file, refused before gigabytes are allocated for it (found by fuzzing: a 4 KiB EXR claiming 1.7 GiB).
    const std::uint64_t texels = std::uint64_t(spec.width) * std::uint64_t(spec.height);
    if (texels > std::uint64_t(fileBytes) * kMaxTexelsPerFileByte)
        return core::fail(path.string(), "size", "image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                                     " in a file of " + std::to_string(fileBytes) + " bytes: more than " +
                                                     std::to_string(kMaxTexelsPerFileByte) + " texels per byte, which no image codec reaches");
    return in;
}

// Expands 1-4 channel texels to RGBA: grey -> RGB, grey+alpha, missing alpha = `one`.
template <class T>
std::vector<T> expandToRgba(const std::vector<T>& raw, std::size_t texels, int channels, T one) {
    std::vector<T> out(texels * 4);
    for (std::size_t i = 0; i < texels; ++i) {
        const T* s = &raw[i * std::size_t(channels)];
        T* d = &out[i * 4];
        d[0] = s[0];
        d[1] = channels >= 3 ? s[1] : s[0];
        d[2] = channels >= 3 ? s[2] : s[0];
        d[3] = channels == 4 ? s[3] : (channels == 2 ? s[1] : one);
    }
    return out;
}

// Decodes the whole image as RGBA texels of type T (OIIO converts from the file's type).
template <class T>
struct DecodedRgba {
    int width = 0, height = 0;
    std::vector<T> pixels;
};
template <class T>
core::Expected<DecodedRgba<T>> decodeRgba(OIIO::ImageInput& in, const std::filesystem::path& path, OIIO::TypeDesc type, T one) {
    const OIIO::ImageSpec& spec = in.spec();
    const int channels = std::clamp(spec.nchannels, 1, 4);
    const std::size_t texels = std::size_t(spec.width) * std::size_t(spec.height);
    // RGBA files decode in place; others need the file's channels and the RGBA expansion at once.
    if (const std::size_t bytes = texels * std::size_t(channels == 4 ? 4 : channels + 4) * sizeof(T); bytes > kMaxDecodedImageBytes)
        return core::fail(path.string(), "size", "image " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " would take " +
                                                     std::to_string(bytes >> 20) + " MiB to decode; at most " +
                                                     std::to_string(kMaxDecodedImageBytes >> 20) + " MiB are read");
    if (spec.nchannels < 1) return core::fail(path.string(), "channels", "the image has no channels");
    std::vector<T> raw(texels * std::size_t(channels));
    if (!in.read_image(0, 0, 0, channels, type, raw.data()))
        return core::fail(path.string(), "", "decode failed: " + in.geterror());
    if (channels == 4) return DecodedRgba<T>{spec.width, spec.height, std::move(raw)};
    return DecodedRgba<T>{spec.width, spec.height, expandToRgba(raw, texels, channels, one)};
}
}  // namespace

namespace {
// Float RGBA from an open image; a non-finite texel is an error naming it.
core::Expected<ImageRgbaF> decodeFloat(OIIO::ImageInput& in, const std::filesystem::path& path) {
    auto decoded = decodeRgba(in, path, OIIO::TypeDesc::FLOAT, 1.0f);
    if (!decoded) return std::unexpected(decoded.error());
    ImageRgbaF image{decoded->width, decoded->height, std::move(decoded->pixels)};
    const std::size_t width = std::size_t(image.width);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        if (!std::isfinite(image.pixels[i]))
            return core::fail(path.string(), "texel " + std::to_string(i / 4 % width) + "," + std::to_string(i / 4 / width),
                              "non-finite value");
    return image;
}
}  // namespace

core::Expected<ImageRgbaF> readImageRgbaF(const std::filesystem::path& path) {
    auto opened = openImage(path);
    if (!opened) return std::unexpected(opened.error());
    return decodeFloat(**opened, path);
}

core::Expected<TextureImage> readTextureImage(const std::filesystem::path& path) {
    auto opened = openImage(path);
    if (!opened) return std::unexpected(opened.error());
    auto& in = *opened;
    const OIIO::ImageSpec& spec = in->spec();
    const OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
    const bool isFloat = base == OIIO::TypeDesc::HALF || base == OIIO::TypeDesc::FLOAT || base == OIIO::TypeDesc::DOUBLE;
    const bool is8 = base == OIIO::TypeDesc::UINT8 || base == OIIO::TypeDesc::INT8;
    if (is8) {
        auto decoded = decodeRgba(*in, path, OIIO::TypeDesc::UINT8, std::uint8_t(255));
        if (!decoded) return std::unexpected(decoded.error());
        return TextureImage{{decoded->width, decoded->height, std::move(decoded->pixels)}, {}, {}};
    }
    const std::size_t texels = std::size_t(spec.width) * std::size_t(spec.height);
    TextureImage out;
    if (isFloat) {
        auto image = decodeFloat(*in, path);  // the file is open already: decode it, do not open it again
        if (!image) return std::unexpected(image.error());
        out.rgbaF = std::move(image->pixels);
        out.rgba8 = {spec.width, spec.height, std::vector<std::uint8_t>(texels * 4)};
        for (std::size_t i = 0; i < out.rgbaF.size(); ++i)
            out.rgba8.pixels[i] = std::uint8_t(std::lround(std::clamp(out.rgbaF[i], 0.0f, 1.0f) * 255.0f));
    } else {
        auto decoded = decodeRgba(*in, path, OIIO::TypeDesc::UINT16, std::uint16_t(65535));
        if (!decoded) return std::unexpected(decoded.error());
        out.rgba16 = std::move(decoded->pixels);
        out.rgba8 = {spec.width, spec.height, std::vector<std::uint8_t>(texels * 4)};
        for (std::size_t i = 0; i < out.rgba16.size(); ++i) out.rgba8.pixels[i] = std::uint8_t((out.rgba16[i] * 255u + 32767u) / 65535u);
    }
    return out;
}

ImageRgba8 placeholderImage() {
    ImageRgba8 img{8, 8, std::vector<std::uint8_t>(8 * 8 * 4, 255)};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = &img.pixels[std::size_t(y * 8 + x) * 4];
            const bool magenta = ((x / 2) + (y / 2)) % 2 == 0;
            p[0] = magenta ? 255 : 0;
            p[1] = 0;
            p[2] = magenta ? 255 : 0;
        }
    return img;
}

core::Expected<ImageRgba8> readImageRgba8(const std::filesystem::path& path) {
    auto opened = openImage(path);
    if (!opened) return std::unexpected(opened.error());
    auto decoded = decodeRgba(**opened, path, OIIO::TypeDesc::UINT8, std::uint8_t(255));
    if (!decoded) return std::unexpected(decoded.error());
    ImageRgba8 image{decoded->width, decoded->height, std::move(decoded->pixels)};
    return image;
}

}  // namespace facet::content
