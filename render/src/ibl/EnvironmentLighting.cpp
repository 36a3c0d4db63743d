// IBL bakes (see EnvironmentLighting.hpp). Every step runs in a compute shader; the CPU only reads back the nine
// SH coefficients to window them.
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/internal/ibl/EnvironmentLighting.hpp>

namespace facet::render::ibl {
namespace {

std::uint32_t groups(int size) { return std::uint32_t((size + 7) / 8); }

// The environment image as linear float RGBA, whatever precision its file had.
std::vector<float> linearTexels(const content::TextureAsset& t) {
    if (!t.pixelsFloat.empty()) return t.pixelsFloat;
    std::vector<float> out(t.image.pixels.size());
    const bool srgb = t.colorSpace == content::ColorSpace::Srgb;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const float c = t.pixels16.empty() ? float(t.image.pixels[i]) / 255.0f : float(t.pixels16[i]) / 65535.0f;
        out[i] = (!srgb || i % 4 == 3) ? c : content::srgbToLinear(c);
    }
    return out;
}

core::Expected<void> renderSourceCube(const RenderEnvironment& env, const content::AssetCache& assets, ShaderLibrary& shaders,
                                      const gl::TextureCube& cube) {
    const int size = cube.size();
    if (env.map) {
        const content::TextureAsset* t = assets.texture(env.map);
        if (!t) return core::fail("", "Environment/map", "stale environment texture handle");
        std::vector<float> texels = linearTexels(*t);
        for (float& v : texels) v = std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 64512.0f);
        const int w = t->image.width, h = t->image.height;
        const int levels = int(std::bit_width(unsigned(std::max(w, h))));
        gl::Texture2D equirect = gl::Texture2D::create(w, h, gl::Format::Rgba16F, levels, {true, true, true, 1.0f, true});
        equirect.uploadRgbaF(texels.data());
        equirect.generateMipmaps();
        static constexpr std::string_view kFiles[] = {"ibl/equirect_to_cube.comp"};
        auto program = shaders.program(kFiles);
        if (!program) return std::unexpected(program.error());
        (*program)->use();
        (*program)->set(0, size);
        // A face spans a quarter of the image's width; 2x2 samples per cube texel.
        (*program)->set(1, std::max(0.0f, std::log2(float(w) / (4.0f * float(size) * 2.0f))));
        gl::bindTexture(unit::BakeSource, equirect);
        gl::bindImage(unit::BakeOutput, cube, 0, gl::ImageAccess::Write);
        gl::dispatchCompute(groups(size), groups(size), 6);
        gl::imageBarrier();
        return {};
    }
    static constexpr std::string_view kFiles[] = {"ibl/sky.comp"};
    auto program = shaders.program(kFiles);
    if (!program) return std::unexpected(program.error());
    const gl::Program& p = **program;
    p.use();
    p.set(0, size);
    p.set(1, env.zenith);
    p.set(2, env.horizon);
    p.set(3, env.ground);
    p.set(4, vec4(env.sunDirection, env.sunCosRadius));
    p.set(5, vec3(env.sunRadiance));
    gl::bindImage(unit::BakeOutput, cube, 0, gl::ImageAccess::Write);
    gl::dispatchCompute(groups(size), groups(size), 6);
    gl::imageBarrier();
    return {};
}

core::Expected<std::array<vec4, 9>> projectSh(ShaderLibrary& shaders, const gl::TextureCube& source, int level) {
    static constexpr std::string_view kFiles[] = {"ibl/sh_project.comp"};
    auto program = shaders.program(kFiles);
    if (!program) return std::unexpected(program.error());
    gl::Buffer coefficients = gl::Buffer::create(9 * sizeof(vec4), nullptr, true);
    (*program)->use();
    (*program)->set(0, level);
    (*program)->set(1, std::max(1, source.size() >> level));
    gl::bindTexture(unit::BakeSource, source);
    gl::bindStorageBuffer(ssbo::ComputeOutput, coefficients);
    gl::dispatchCompute(1, 1, 1);
    gl::storageBarrier();
    std::array<vec4, 9> out{};
    coefficients.read(0, sizeof out, out.data());
    return out;
}

int bandOf(int k) { return k == 0 ? 0 : k < 4 ? 1 : 2; }

}  // namespace

std::array<float, 9> shBasis(const vec3& d) {
    return {0.282095f,
            0.488603f * d.y,
            0.488603f * d.z,
            0.488603f * d.x,
            1.092548f * d.x * d.y,
            1.092548f * d.y * d.z,
            0.315392f * (3.0f * d.z * d.z - 1.0f),
            1.092548f * d.x * d.z,
            0.546274f * (d.x * d.x - d.y * d.y)};
}

std::vector<vec3> fibonacciSphere(int n) {
    std::vector<vec3> d;
    d.reserve(std::size_t(std::max(n, 0)));
    for (int i = 0; i < n; ++i) {
        const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const float phi = float(i) * 2.39996323f;  // the golden angle
        d.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
    return d;
}

vec3 evaluateShIrradiance(const std::array<vec4, 9>& c, const vec3& d) {
    const std::array<float, 9> y = shBasis(d);
    vec3 e(0.0f);
    for (std::size_t k = 0; k < 9; ++k) e += vec3(c[k]) * y[k];
    return e;
}

float windowShIrradiance(std::array<vec4, 9>& c) {
    const float kA[3] = {kPi, 2.0f * kPi / 3.0f, kPi / 4.0f};
    for (int k = 0; k < 9; ++k) c[std::size_t(k)] *= kA[bandOf(k)];
    static const std::vector<vec3> kDirections = fibonacciSphere(2562);
    auto windowed = [&](float s) {
        std::array<vec4, 9> w = c;
        for (int k = 0; k < 9; ++k) {
            const int l = bandOf(k);
            w[std::size_t(k)] *= std::exp(-s * float(l * (l + 1)));
        }
        return w;
    };
    auto minimum = [&](const std::array<vec4, 9>& w) {
        float m = std::numeric_limits<float>::max();
        for (const vec3& d : kDirections) {
            const vec3 e = evaluateShIrradiance(w, d);
            m = std::min({m, e.x, e.y, e.z});
        }
        return m;
    };
    if (minimum(c) >= 0.0f) return 0.0f;
    float lo = 0.0f, hi = 1.0f;
    while (minimum(windowed(hi)) < 0.0f && hi < 64.0f) hi *= 2.0f;
    for (int i = 0; i < 24; ++i) {
        const float mid = 0.5f * (lo + hi);
        (minimum(windowed(mid)) < 0.0f ? lo : hi) = mid;
    }
    c = windowed(hi);
    return hi;
}

core::Expected<gl::TextureCube> prefilterSpecular(ShaderLibrary& shaders, const gl::TextureCube& source,
                                                  const IblSettings& settings, double* gpuMs) {
    gl::TextureCube specular = gl::TextureCube::create(settings.specularSize, gl::Format::Rgba16F, settings.specularLevels);
    static constexpr std::string_view kPrefilter[] = {"ibl/prefilter.comp"};
    auto program = shaders.program(kPrefilter);
    if (!program) return std::unexpected(program.error());
    const gl::Program& p = **program;
    // Timed by wall clock between two glFinish calls: GL_TIME_ELAPSED reads zero around compute dispatches on
    // llvmpipe, and this bake is one-off work where the wait is the cost.
    std::chrono::steady_clock::time_point start;
    if (gpuMs) {
        gl::finish();
        start = std::chrono::steady_clock::now();
    }
    p.use();
    gl::bindTexture(unit::BakeSource, source);
    for (int level = 0; level < settings.specularLevels; ++level) {
        const int size = std::max(1, settings.specularSize >> level);
        p.set(0, size);
        p.set(1, settings.specularLevels > 1 ? float(level) / float(settings.specularLevels - 1) : 0.0f);
        p.set(2, settings.specularSamples);
        p.set(3, source.size());
        p.set(4, settings.filteredImportanceSampling ? 1 : 0);
        gl::bindImage(unit::BakeOutput, specular, level, gl::ImageAccess::Write);
        gl::dispatchCompute(groups(size), groups(size), 6);
    }
    gl::imageBarrier();
    if (gpuMs) {
        gl::finish();
        *gpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    return specular;
}

std::size_t cubeMapBytes(int size, int levels) {
    std::size_t b = 0;
    for (int l = 0; l < levels; ++l) b += 6 * std::size_t(std::max(1, size >> l)) * std::size_t(std::max(1, size >> l)) * 8;
    return b;
}

vec3 cubeTexelDirection(int face, int x, int y, int size) {
    const float a = (float(x) + 0.5f) / float(size) * 2.0f - 1.0f, b = (float(y) + 0.5f) / float(size) * 2.0f - 1.0f;
    vec3 d;
    switch (face) {
        case 0: d = vec3(1.0f, -b, -a); break;
        case 1: d = vec3(-1.0f, -b, a); break;
        case 2: d = vec3(a, 1.0f, b); break;
        case 3: d = vec3(a, -1.0f, -b); break;
        case 4: d = vec3(a, -b, 1.0f); break;
        default: d = vec3(-a, -b, -1.0f); break;
    }
    return glm::normalize(d);
}

double cubeTexelSolidAngle(int x, int y, int size) {
    // Girard: the face-plane rectangle from the origin to (a, b) subtends atan(a b / sqrt(a^2 + b^2 + 1)).
    auto area = [](double a, double b) { return std::atan2(a * b, std::sqrt(a * a + b * b + 1.0)); };
    const double x0 = 2.0 * x / size - 1.0, x1 = 2.0 * (x + 1) / size - 1.0;
    const double y0 = 2.0 * y / size - 1.0, y1 = 2.0 * (y + 1) / size - 1.0;
    return area(x0, y0) - area(x0, y1) - area(x1, y0) + area(x1, y1);
}

core::Expected<gl::TextureCube> bakeIrradianceCube(ShaderLibrary& shaders, const gl::TextureCube& source, int level,
                                                   int size, double* gpuMs) {
    const int sourceSize = std::max(1, source.size() >> level);
    if (size < 8 || size % 8 != 0 || sourceSize % 8 != 0)
        return core::fail("", "IblSettings/irradianceSize", "the irradiance cube and its source mip need face sizes that are multiples of 8");
    static constexpr std::string_view kFiles[] = {"ibl/irradiance.comp"};
    auto program = shaders.program(kFiles);
    if (!program) return std::unexpected(program.error());
    gl::TextureCube cube = gl::TextureCube::create(size, gl::Format::Rgba16F, 1);
    std::chrono::steady_clock::time_point start;
    if (gpuMs) {
        gl::finish();
        start = std::chrono::steady_clock::now();
    }
    (*program)->use();
    (*program)->set(0, size);
    (*program)->set(1, level);
    (*program)->set(2, sourceSize);
    gl::bindTexture(unit::BakeSource, source);
    gl::bindImage(unit::BakeOutput, cube, 0, gl::ImageAccess::Write);
    gl::dispatchCompute(groups(size), groups(size), 6);
    gl::imageBarrier();
    if (gpuMs) {
        gl::finish();
        *gpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    return cube;
}

double luminance(const vec3& c) { return 0.2126 * double(c.r) + 0.7152 * double(c.g) + 0.0722 * double(c.b); }

core::Expected<std::vector<vec3>> evaluateDiffuseIrradiance(ShaderLibrary& shaders, const std::array<vec4, 9>& sh,
                                                            const gl::TextureCube* cube, const std::vector<vec3>& directions) {
    static constexpr std::string_view kFiles[] = {"debug/irradiance_probe.comp"};
    std::vector<std::string> defines;
    if (cube) defines.emplace_back("HAS_IRRADIANCE_CUBE");
    auto program = shaders.program(kFiles, defines);
    if (!program) return std::unexpected(program.error());
    EnvironmentUniforms uniforms{};
    std::copy(sh.begin(), sh.end(), uniforms.sh);
    gl::Buffer block = gl::Buffer::create(sizeof uniforms, &uniforms, false);
    std::vector<vec4> in;
    for (const vec3& d : directions) in.emplace_back(d, 0.0f);
    gl::Buffer input = gl::Buffer::create(in.size() * sizeof(vec4), in.data(), false);
    gl::Buffer output = gl::Buffer::create(in.size() * sizeof(vec4), nullptr, false);
    gl::bindUniformBuffer(ubo::Environment, block);
    if (cube) gl::bindTexture(unit::IrradianceEnvironment, *cube);
    gl::bindStorageBuffer(ssbo::ComputeInput, input);
    gl::bindStorageBuffer(ssbo::ComputeOutput, output);
    (*program)->use();
    (*program)->set(0, std::uint32_t(in.size()));
    gl::dispatchCompute(std::uint32_t((in.size() + 63) / 64), 1, 1);
    gl::storageBarrier();
    std::vector<vec4> results(in.size());
    output.read(0, results.size() * sizeof(vec4), results.data());
    std::vector<vec3> out;
    for (const vec4& r : results) out.emplace_back(r);
    return out;
}

float shError(const std::array<vec4, 9>& coefficients, const std::vector<float>& faces, int size) {
    double sum = 0.0, weight = 0.0;
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float* px = &faces[((std::size_t(face) * size + std::size_t(y)) * size + std::size_t(x)) * 4];
                const double want = luminance(vec3(px[0], px[1], px[2]));
                if (!(want > 0.0)) continue;  // no light from that hemisphere: nothing to be relatively wrong about
                const vec3 sh = glm::max(evaluateShIrradiance(coefficients, cubeTexelDirection(face, x, y, size)), vec3(0.0f));
                const double w = cubeTexelSolidAngle(x, y, size);
                sum += std::abs(luminance(sh) - want) / want * w;
                weight += w;
            }
    return weight > 0.0 ? float(sum / weight) : 0.0f;
}

vec3 referencePrefiltered(const std::vector<float>& faces, int size, const vec3& n, float roughness) {
    // The prefilter's target with v = n: E[L(l)] over l ~ D(h) / 4 restricted to n.l > 0, weighted by n.l
    // (what the importance-sampled sum estimates), by quadrature over every source texel with its exact solid
    // angle (cubeTexelSolidAngle in cubemap.glsl).
    const double r = std::max(double(roughness), 0.045), alpha = r * r, a2 = alpha * alpha;
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const vec3 l = cubeTexelDirection(face, x, y, size);
                const double NoL = glm::dot(n, l);
                if (NoL <= 0.0) continue;
                const double solidAngle = cubeTexelSolidAngle(x, y, size);
                const double NoH = glm::dot(glm::dvec3(n), glm::normalize(glm::dvec3(n) + glm::dvec3(l)));
                const double f = NoH * NoH * (a2 - 1.0) + 1.0;
                const double w = a2 / (3.14159265358979323846 * f * f) * 0.25 * NoL * solidAngle;
                const float* px = &faces[((std::size_t(face) * size + std::size_t(y)) * size + std::size_t(x)) * 4];
                sum += glm::dvec3(px[0], px[1], px[2]) * w;
                weight += w;
            }
    return weight > 0.0 ? vec3(sum / weight) : vec3(0.0f);
}

core::Expected<BakedEnvironment> bakeEnvironment(const RenderEnvironment& env, const content::AssetCache& assets,
                                                 ShaderLibrary& shaders, const IblSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    BakedEnvironment out;
    const int sourceLevels = int(std::bit_width(unsigned(settings.sourceSize)));
    out.source = gl::TextureCube::create(settings.sourceSize, gl::Format::Rgba16F, sourceLevels);
    if (auto r = renderSourceCube(env, assets, shaders, out.source); !r) return std::unexpected(r.error());
    out.source.generateMipmaps();

    auto sh = projectSh(shaders, out.source, std::min(settings.shSourceLevel, sourceLevels - 1));
    if (!sh) return std::unexpected(sh.error());
    out.sh = *sh;
    out.shWindow = windowShIrradiance(out.sh);

    // The SH are judged against exact quadrature at the texel centres of a coarse cube (8^2 per face: 384
    // directions, 11 ms on llvmpipe, estimates within a few percent of a 32^2 judge); the full-size cube is
    // integrated only where they fall short.
    // (A source mip too small to integrate in 8-texel batches leaves Automatic with the SH alone.)
    const int level = std::min(settings.shSourceLevel, sourceLevels - 1);
    const bool integrable = (std::max(1, settings.sourceSize >> level) % 8) == 0;
    if (settings.diffuse == DiffuseIrradiance::Cube || (settings.diffuse == DiffuseIrradiance::Automatic && integrable)) {
        constexpr int kJudgeSize = 8;
        auto judge = bakeIrradianceCube(shaders, out.source, level, kJudgeSize);
        if (!judge) return std::unexpected(judge.error());
        out.shError = shError(out.sh, judge->readRgbaF(0), kJudgeSize);
        if (settings.diffuse == DiffuseIrradiance::Cube || out.shError > settings.shMaxError) {
            auto irradiance = bakeIrradianceCube(shaders, out.source, level, settings.irradianceSize);
            if (!irradiance) return std::unexpected(irradiance.error());
            out.irradiance = std::move(*irradiance);
        }
    }

    auto specular = prefilterSpecular(shaders, out.source, settings);
    if (!specular) return std::unexpected(specular.error());
    out.specular = std::move(*specular);
    gl::finish();  // a one-time bake: its honest cost includes the GPU work
    out.bytes = cubeMapBytes(settings.sourceSize, sourceLevels) + cubeMapBytes(settings.specularSize, settings.specularLevels) +
                (out.irradiance ? cubeMapBytes(out.irradiance.size(), 1) : 0);
    out.bakeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
}

core::Expected<gl::Texture2D> bakeDfgLut(ShaderLibrary& shaders, int size, std::uint32_t samples) {
    static constexpr std::string_view kFiles[] = {"ibl/dfg.comp"};
    auto program = shaders.program(kFiles);
    if (!program) return std::unexpected(program.error());
    gl::Texture2D lut = gl::Texture2D::create(size, size, gl::Format::Rgba16F, 1, {true, false, false, 1.0f});
    (*program)->use();
    (*program)->set(0, size);
    (*program)->set(1, samples);
    gl::bindImage(unit::BakeOutput, lut, 0, gl::ImageAccess::Write);
    gl::dispatchCompute(groups(size), groups(size), 1);
    gl::imageBarrier();
    return lut;
}

}  // namespace facet::render::ibl
