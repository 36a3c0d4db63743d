#include <bit>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include <facet/core/File.hpp>
#include <facet/render/internal/ibl/BakeCache.hpp>

namespace facet::render::ibl {
namespace {

constexpr char kMagic[8] = {'F', 'A', 'C', 'E', 'T', 'I', 'B', 'L'};
constexpr std::uint32_t kVersion = 2;  // 2: irradiance cube and SH error

struct Header {
    char magic[8];
    std::uint32_t version;
    std::uint32_t sourceSize, sourceLevels, specularSize, specularLevels;
    std::uint32_t irradianceSize;  // 0: no irradiance cube (the SH are used)
    std::uint64_t key;
    float sh[36];
    float shWindow;
    float shError;
};
static_assert(sizeof(Header) == 8 + 4 * 6 + 8 + 36 * 4 + 8);

class Fnv1a {
public:
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) hash_ = (hash_ ^ p[i]) * 0x100000001b3ull;
    }
    template <class T>
    void value(const T& v) { add(&v, sizeof v); }
    std::uint64_t get() const { return hash_; }

private:
    std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

std::size_t levelTexels(int size, int level) {
    const std::size_t s = std::size_t(std::max(1, size >> level));
    return s * s * 6 * 4;
}

void appendCube(std::string& out, const gl::TextureCube& cube) {
    for (int level = 0; level < cube.levels(); ++level) {
        const std::vector<float> texels = cube.readRgbaF(level);
        const std::size_t at = out.size();
        out.resize(at + texels.size() * 2);
        for (std::size_t i = 0; i < texels.size(); ++i) {
            const std::uint16_t h = glm::packHalf1x16(texels[i]);
            std::memcpy(&out[at + i * 2], &h, 2);
        }
    }
}

bool readCube(const std::string& in, std::size_t& at, gl::TextureCube& cube) {
    for (int level = 0; level < cube.levels(); ++level) {
        const std::size_t n = levelTexels(cube.size(), level);
        if (at + n * 2 > in.size()) return false;
        std::vector<float> texels(n);
        for (std::size_t i = 0; i < n; ++i) {
            std::uint16_t h;
            std::memcpy(&h, &in[at + i * 2], 2);
            texels[i] = glm::unpackHalf1x16(h);
        }
        at += n * 2;
        cube.uploadRgbaF(level, texels.data());
    }
    return true;
}

}  // namespace

std::uint64_t bakeKey(const RenderEnvironment& env, const content::AssetCache& assets, const IblSettings& s) {
    Fnv1a h;
    h.value(kVersion);
    // The bake's shaders as compiled (includes expanded): editing any of them invalidates old bakes.
    for (std::string_view file : {"ibl/equirect_to_cube.comp", "ibl/sky.comp", "ibl/sh_project.comp", "ibl/prefilter.comp",
                                  "ibl/irradiance.comp"})
        if (auto text = ShaderLibrary::expand(file, {})) h.add(text->data(), text->size());
    h.value(s.sourceSize);
    h.value(s.specularSize);
    h.value(s.specularLevels);
    h.value(s.specularSamples);
    h.value(s.filteredImportanceSampling);
    h.value(s.shSourceLevel);
    h.value(s.diffuse);
    h.value(s.shMaxError);
    h.value(s.irradianceSize);
    if (const content::TextureAsset* t = env.map ? assets.texture(env.map) : nullptr) {
        h.value(t->image.width);
        h.value(t->image.height);
        if (!t->pixelsFloat.empty()) h.add(t->pixelsFloat.data(), t->pixelsFloat.size() * sizeof(float));
        else if (!t->pixels16.empty()) h.add(t->pixels16.data(), t->pixels16.size() * 2);
        else h.add(t->image.pixels.data(), t->image.pixels.size());
        h.value(t->colorSpace);
    } else {
        h.value(env.zenith);
        h.value(env.horizon);
        h.value(env.ground);
        h.value(env.sunDirection);
        h.value(env.sunCosRadius);
        h.value(env.sunRadiance);
    }
    return h.get();
}

std::filesystem::path bakeCachePath(const std::filesystem::path& directory, std::uint64_t key) {
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.ibl", static_cast<unsigned long long>(key));
    return directory / name;
}

std::optional<BakedEnvironment> loadBake(const std::filesystem::path& file, std::uint64_t key, const IblSettings& s) {
    auto bytes = core::readFile(file, std::size_t(1) << 30);
    if (!bytes || bytes->size() < sizeof(Header)) return std::nullopt;
    Header h;
    std::memcpy(&h, bytes->data(), sizeof h);
    const int sourceLevels = int(std::bit_width(unsigned(s.sourceSize)));
    if (std::memcmp(h.magic, kMagic, 8) != 0 || h.version != kVersion || h.key != key ||
        h.sourceSize != std::uint32_t(s.sourceSize) || h.sourceLevels != std::uint32_t(sourceLevels) ||
        h.specularSize != std::uint32_t(s.specularSize) || h.specularLevels != std::uint32_t(s.specularLevels))
        return std::nullopt;
    BakedEnvironment out;
    for (int k = 0; k < 9; ++k) out.sh[std::size_t(k)] = vec4(h.sh[4 * k], h.sh[4 * k + 1], h.sh[4 * k + 2], h.sh[4 * k + 3]);
    out.shWindow = h.shWindow;
    out.shError = h.shError;
    if (h.irradianceSize != 0 && h.irradianceSize != std::uint32_t(s.irradianceSize)) return std::nullopt;
    if (h.irradianceSize != 0) out.irradiance = gl::TextureCube::create(s.irradianceSize, gl::Format::Rgba16F, 1);
    out.source = gl::TextureCube::create(s.sourceSize, gl::Format::Rgba16F, sourceLevels);
    out.specular = gl::TextureCube::create(s.specularSize, gl::Format::Rgba16F, s.specularLevels);
    std::size_t at = sizeof h;
    if (!readCube(*bytes, at, out.source) || !readCube(*bytes, at, out.specular) ||
        (out.irradiance && !readCube(*bytes, at, out.irradiance)) || at != bytes->size())
        return std::nullopt;
    out.fromCache = true;
    out.bytes = cubeMapBytes(s.sourceSize, sourceLevels) + cubeMapBytes(s.specularSize, s.specularLevels) +
                (out.irradiance ? cubeMapBytes(s.irradianceSize, 1) : 0);
    return out;
}

core::Expected<void> storeBake(const std::filesystem::path& file, std::uint64_t key, const BakedEnvironment& baked) {
    Header h{};
    std::memcpy(h.magic, kMagic, 8);
    h.version = kVersion;
    h.sourceSize = std::uint32_t(baked.source.size());
    h.sourceLevels = std::uint32_t(baked.source.levels());
    h.specularSize = std::uint32_t(baked.specular.size());
    h.specularLevels = std::uint32_t(baked.specular.levels());
    h.key = key;
    for (int k = 0; k < 9; ++k)
        for (int c = 0; c < 4; ++c) h.sh[4 * k + c] = baked.sh[std::size_t(k)][c];
    h.shWindow = baked.shWindow;
    h.shError = baked.shError;
    h.irradianceSize = baked.irradiance ? std::uint32_t(baked.irradiance.size()) : 0u;
    std::string out(reinterpret_cast<const char*>(&h), sizeof h);
    appendCube(out, baked.source);
    appendCube(out, baked.specular);
    if (baked.irradiance) appendCube(out, baked.irradiance);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) return core::fail(file.parent_path().string(), "", "cannot create the IBL cache directory: " + ec.message());
    return core::writeFileAtomic(file, out);
}

}  // namespace facet::render::ibl
