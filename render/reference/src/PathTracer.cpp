// The reference path tracer's integrator and image loop (facet/reference/PathTracer.hpp). Each camera sample is a
// path: at every surface the lights are sampled directly (punctual lights exactly, the environment by its
// importance with MIS against BRDF sampling), then the BRDF picks the next direction. Radiance and its square
// are accumulated per pixel in double precision for the mean and its standard error.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include <facet/content/ImageMetrics.hpp>
#include <facet/reference/BrdfModel.hpp>
#include <facet/reference/PathTracer.hpp>

#include "CameraRays.hpp"
#include "EnvironmentModel.hpp"
#include "PixelFilter.hpp"
#include "Frames.hpp"
#include "Random.hpp"
#include "TraceScene.hpp"

namespace facet::reference {
namespace {

constexpr int kMaxPassThroughs = 64;  // alpha-masked, blended and back-facing surfaces a ray may cross

// A surface's material inputs at a hit: factors times texture maps (bilinear, repeating, KHR_texture_transform).
struct Material {
    dvec3 baseColor{1.0};
    double alpha = 1.0;
    double metallic = 1.0, roughness = 1.0;
    dvec3 emissive{0.0};
    dvec3 normal{0.0, 0.0, 1.0};  // shading normal, the normal map applied, on the side the ray came from
};

dvec3 textureRgb(const content::TextureAsset& t, dvec2 uv, double& alpha) {
    const content::ImageRgba8& im = t.image;
    const double fx = uv.x * double(im.width) - 0.5, fy = uv.y * double(im.height) - 0.5;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const double tx = fx - double(x0), ty = fy - double(y0);
    glm::dvec4 sum(0.0);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const int x = (((x0 + i) % im.width) + im.width) % im.width, y = (((y0 + j) % im.height) + im.height) % im.height;
            const std::uint8_t* p = &im.pixels[4 * (std::size_t(y) * std::size_t(im.width) + std::size_t(x))];
            glm::dvec4 c(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, p[3] / 255.0);
            if (t.colorSpace == content::ColorSpace::Srgb)
                for (int k = 0; k < 3; ++k) c[k] = content::srgbToLinear(float(c[k]));
            sum += c * ((i ? tx : 1.0 - tx) * (j ? ty : 1.0 - ty));
        }
    alpha = sum.w;
    return dvec3(sum);
}

class Shading {
public:
    explicit Shading(const content::AssetCache& assets) : assets_(assets) {}
    Material at(const SurfaceHit& h) const {
        const render::RenderMaterial& m = h.surfaceMaterial();
        Material out;
        out.baseColor = dvec3(m.baseColor);
        out.alpha = m.baseColor.a;
        out.metallic = m.metallic;
        out.roughness = m.roughness;
        out.emissive = dvec3(m.emissive);
        double a = 1.0;
        if (const auto* t = texture(m.baseColorTexture)) {
            out.baseColor *= textureRgb(*t, slotUv(m, 0, h), a);
            out.alpha *= a;
        }
        if (const auto* t = texture(m.metallicRoughnessTexture)) {
            const dvec3 mr = textureRgb(*t, slotUv(m, 1, h), a);
            out.roughness *= mr.y;
            out.metallic *= mr.z;
        }
        if (const auto* t = texture(m.emissiveTexture)) out.emissive *= textureRgb(*t, slotUv(m, 4, h), a);
        out.normal = h.shadingNormal;
        if (const auto* t = texture(m.normalTexture); t && h.tangent.w != 0.0) out.normal = mapped(*t, m, h);
        return out;
    }

private:
    // glTF's tangent-space normal map: n = normalize(T tn.x s + B tn.y s + N tn.z) with the interpolated normal N
    // of the front side, T made orthogonal to it, B = cross(N, T) * handedness (glTF 2.0, 3.9.3); then flipped
    // to the side the ray came from, as the shading normal is. A zero-length texel keeps the interpolated normal.
    static dvec3 mapped(const content::TextureAsset& t, const render::RenderMaterial& m, const SurfaceHit& h) {
        double a = 1.0;
        dvec3 tn = textureRgb(t, slotUv(m, 2, h), a) * 2.0 - 1.0;
        tn.x *= m.normalScale;
        tn.y *= m.normalScale;
        const dvec3 n = h.frontFace ? h.shadingNormal : -h.shadingNormal;
        const dvec3 tangent = dvec3(h.tangent) - n * glm::dot(n, dvec3(h.tangent));
        if (glm::dot(tn, tn) < 1e-8 || glm::dot(tangent, tangent) < 1e-24) return h.shadingNormal;
        const dvec3 tu = glm::normalize(tangent), bu = glm::cross(n, tu) * h.tangent.w;
        const dvec3 mappedNormal = glm::normalize(tu * tn.x + bu * tn.y + n * tn.z);
        return h.frontFace ? mappedNormal : -mappedNormal;
    }
    const content::TextureAsset* texture(TextureHandle h) const {
        const content::TextureAsset* t = h.isNull() ? nullptr : assets_.texture(h);
        return t && t->image.width > 0 && t->image.height > 0 ? t : nullptr;
    }
    static dvec2 slotUv(const render::RenderMaterial& m, int slot, const SurfaceHit& h) {
        const glm::vec4 r0 = m.uvTransforms[std::size_t(2 * slot)], r1 = m.uvTransforms[std::size_t(2 * slot + 1)];
        const dvec2 uv = r0.w > 0.5f ? h.uv1 : h.uv;
        return dvec2(r0.x * uv.x + r0.y * uv.y + r0.z, r1.x * uv.x + r1.y * uv.y + r1.z);
    }
    const content::AssetCache& assets_;
};

// Illuminance (lux per channel) a punctual light delivers at p perpendicular to l (unit, towards the light), and
// the distance to it (infinite for directional lights). The engine's conventions (docs/architecture.md, Lights):
// inverse square clamped at range / 1000 (1 cm without a range), KHR_lights_punctual's range window and smooth
// cone, or constant-linear-quadratic falloff.
dvec3 illuminance(const render::RenderLight& light, const dvec3& p, dvec3& l, double& distance) {
    if (light.kind == render::LightKind::Directional) {
        l = -glm::normalize(dvec3(light.direction));
        distance = std::numeric_limits<double>::infinity();
        return dvec3(light.radiance);
    }
    const dvec3 toLight = dvec3(light.position) - p;
    const double d2 = std::max(glm::dot(toLight, toLight), 1e-300);
    distance = std::sqrt(d2);
    l = toLight / distance;
    const double range = light.range;
    double falloff;
    if (light.constantLinearQuadratic) {
        const dvec3 k(light.attenuation);
        falloff = 1.0 / std::max(k.x + k.y * distance + k.z * d2, 1e-4);
    } else {
        falloff = 1.0 / std::max(d2, range > 0.0 ? 1e-6 * range * range : 1e-4);
    }
    if (range > 0.0) {
        const double r = d2 / (range * range), w = std::clamp(1.0 - r * r, 0.0, 1.0);
        falloff *= w * w;
    }
    if (light.kind == render::LightKind::Spot) {
        const double cd = glm::dot(glm::normalize(dvec3(light.direction)), -l);
        const double cone = std::clamp(cd * light.coneScale + light.coneOffset, 0.0, 1.0);
        falloff *= cone * cone;
    }
    return dvec3(light.radiance) * falloff;
}

double powerHeuristic(double a, double b) { return a * a / std::max(a * a + b * b, 1e-300); }

class Integrator {
public:
    Integrator(const render::RenderWorld& world, const TraceScene& scene, const EnvironmentModel& env, const Shading& shading,
               int maxBounces, bool multipleScattering)
        : world_(world), scene_(scene), env_(env), shading_(shading), maxBounces_(maxBounces), multipleScattering_(multipleScattering) {}

    dvec3 radiance(dvec3 origin, dvec3 direction, Random& rng, std::uint64_t& rays) const {
        dvec3 result(0.0), throughput(1.0);
        double lastBrdfPdf = 0.0;  // 0: the ray did not come from BRDF sampling (camera ray): no MIS on what it hits
        int bounce = 0, crossings = 0;
        SurfaceHit hit;
        while (true) {
            ++rays;
            if (!scene_.intersect(origin, direction, std::numeric_limits<double>::infinity(), hit)) {
                const dvec3 le = env_.radiance(direction);
                result += throughput * le * (lastBrdfPdf > 0.0 ? powerHeuristic(lastBrdfPdf, env_.pdf(direction)) : 1.0);
                break;
            }
            const double eps = offset(hit);
            const Material m = shading_.at(hit);
            const render::RenderMaterial& rm = hit.surfaceMaterial();
            const bool invisible = (!hit.frontFace && !rm.doubleSided) ||
                                   (rm.alphaMode == render::RenderAlphaMode::Mask && m.alpha < rm.alphaCutoff) ||
                                   (rm.alphaMode == render::RenderAlphaMode::Blend && rng.next() >= m.alpha);
            if (invisible) {
                if (++crossings > kMaxPassThroughs) break;
                origin = hit.position - hit.geometricNormal * eps;  // continue past the surface, same direction
                continue;
            }
            result += throughput * m.emissive;
            if (bounce >= maxBounces_) break;
            dvec3 t, b;
            const dvec3 n = m.normal;
            orthonormalFrame(n, t, b);
            auto toLocal = [&](const dvec3& d) { return dvec3(glm::dot(d, t), glm::dot(d, b), glm::dot(d, n)); };
            dvec3 v = toLocal(-direction);
            v.z = std::max(v.z, 1e-4);  // n.v clamped as the real-time shading does
            v = glm::normalize(v);
            const BrdfModel brdf({m.baseColor, m.metallic, m.roughness, multipleScattering_});
            const dvec3 from = hit.position + hit.geometricNormal * eps;
            // Light arrives wherever the shading normal faces it; shadow rays leave from the shading point.
            result += throughput * directLight(brdf, hit, hit.shadingPoint + hit.geometricNormal * eps, v, toLocal, rng, rays);
            const BrdfSample s = brdf.sample(v, rng.next(), rng.next(), rng.next());
            if (s.pdf <= 0.0 || s.l.z <= 0.0) break;
            const dvec3 next = glm::normalize(t * s.l.x + b * s.l.y + n * s.l.z);
            if (glm::dot(next, hit.geometricNormal) <= 0.0) break;  // below the true surface: the path ends
            throughput *= brdf.evaluate(v, s.l) * (s.l.z / s.pdf);
            lastBrdfPdf = s.pdf;
            origin = from;
            direction = next;
            ++bounce;
            crossings = 0;
            if (bounce >= 3) {  // Russian roulette (Arvo and Kirk 1990) on the path's throughput
                const double survive = std::clamp(std::max({throughput.x, throughput.y, throughput.z}), 0.05, 0.95);
                if (rng.next() >= survive) break;
                throughput /= survive;
            }
        }
        return result;
    }

private:
    static double offset(const SurfaceHit& h) {
        const double scale = std::max({std::abs(h.position.x), std::abs(h.position.y), std::abs(h.position.z)});
        return std::max(1e-5 * scale, 1e-3 * h.extent) + 1e-9;
    }

    template <class ToLocal>
    dvec3 directLight(const BrdfModel& brdf, const SurfaceHit& hit, const dvec3& from, const dvec3& v, const ToLocal& toLocal,
                      Random& rng, std::uint64_t& rays) const {
        dvec3 sum(0.0);
        for (std::size_t i = 0; i < world_.lights.size(); ++i) {
            dvec3 l;
            double distance;
            const dvec3 e = illuminance(world_.lights[i], hit.position, l, distance);
            if (e == dvec3(0.0)) continue;
            const dvec3 ll = toLocal(l);
            if (ll.z <= 0.0) continue;
            const bool shadowed = i < world_.lightCastsShadows.size() && world_.lightCastsShadows[i];
            if (shadowed) {
                ++rays;
                if (scene_.occluded(from, l, distance * (1.0 - 1e-6))) continue;
            }
            sum += brdf.evaluate(v, ll) * e * ll.z;
        }
        if (env_.present()) {
            const EnvironmentSample s = env_.sample(rng.next(), rng.next(), rng.next());
            const dvec3 ll = toLocal(s.direction);
            if (s.pdf > 0.0 && ll.z > 0.0 && s.radiance != dvec3(0.0)) {
                ++rays;
                if (!scene_.occluded(from, s.direction, std::numeric_limits<double>::infinity()))
                    sum += brdf.evaluate(v, ll) * s.radiance * (ll.z * powerHeuristic(s.pdf, brdf.pdf(v, ll)) / s.pdf);
            }
        }
        return sum;
    }

    const render::RenderWorld& world_;
    const TraceScene& scene_;
    const EnvironmentModel& env_;
    const Shading& shading_;
    int maxBounces_;
    bool multipleScattering_;
};

// The rows [first, last) tile `tileIndex` of `tileCount` covers.
std::pair<std::size_t, std::size_t> tileRows(const ReferenceSettings& s) {
    const std::size_t h = std::size_t(s.height), n = std::size_t(s.tileCount), i = std::size_t(s.tileIndex);
    return {h * i / n, h * (i + 1) / n};
}

// The accumulated sums as the mean and its standard error per channel (alpha: the sample count), for the rows
// the render sampled; other rows stay 0.
void resolve(const std::vector<glm::dvec3>& sum, const std::vector<glm::dvec3>& sumSquares, int taken,
             std::pair<std::size_t, std::size_t> rows, ReferenceImage& out) {
    const int w = out.radiance.width;
    const double n = double(taken);
    for (std::size_t i = rows.first * std::size_t(w); i < rows.second * std::size_t(w); ++i) {
        const glm::dvec3 mean = sum[i] / n;
        for (int c = 0; c < 3; ++c) {
            out.radiance.pixels[4 * i + std::size_t(c)] = float(mean[c]);
            const double variance = taken > 1 ? std::max(0.0, (sumSquares[i][c] - n * mean[c] * mean[c]) / (n - 1.0)) : 0.0;
            out.standardError.pixels[4 * i + std::size_t(c)] = float(std::sqrt(variance / n));
        }
        out.radiance.pixels[4 * i + 3] = 1.0f;
        out.standardError.pixels[4 * i + 3] = float(taken);
    }
}

}  // namespace

core::Expected<ReferenceImage> renderReference(const render::RenderWorld& world, const content::AssetCache& assets,
                                               const ReferenceSettings& settings, core::JobSystem* jobs) {
    if (settings.width < 1 || settings.height < 1 || settings.width > content::kMaxImageDimension || settings.height > content::kMaxImageDimension)
        return core::fail("", "size", "expected 1 to " + std::to_string(content::kMaxImageDimension) + " pixels a side");
    if (settings.samplesPerPixel < 1) return core::fail("", "samplesPerPixel", "expected at least 1");
    if (settings.maxBounces < 1) return core::fail("", "maxBounces", "expected at least 1");
    if (settings.tileCount < 1 || settings.tileIndex < 0 || settings.tileIndex >= settings.tileCount || settings.tileCount > settings.height)
        return core::fail("", "tile", "expected a tile index below a count from 1 to the image height");
    if (settings.firstSample < 0) return core::fail("", "firstSample", "expected 0 or more");
    const auto start = std::chrono::steady_clock::now();
    ReferenceImage out;
    const TraceScene scene(world, assets);
    const EnvironmentModel env = world.environment ? EnvironmentModel(*world.environment, assets) : EnvironmentModel();
    const Shading shading(assets);
    const Integrator integrator(world, scene, env, shading, settings.maxBounces, settings.multipleScattering);
    const PixelFilterSampler filter(settings.filter);

    const int w = settings.width, h = settings.height;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    std::vector<glm::dvec3> sum(pixels, glm::dvec3(0.0)), sumSquares(pixels, glm::dvec3(0.0));
    std::atomic<std::uint64_t> rays{0};
    const CameraRays camera(world.camera);

    // Passes of samples, so that a time limit can stop between them and the progress line has something to say.
    const int passSamples = std::max(1, settings.samplesPerPixel / 16);
    int taken = 0;
    while (taken < settings.samplesPerPixel) {
        const int first = settings.firstSample + taken, count = std::min(passSamples, settings.samplesPerPixel - taken);
        auto rows = [&](std::size_t begin, std::size_t end) {
            std::uint64_t localRays = 0;
            for (std::size_t y = begin; y < end; ++y)
                for (int x = 0; x < w; ++x) {
                    const std::size_t pixel = y * std::size_t(w) + std::size_t(x);
                    for (int k = first; k < first + count; ++k) {
                        Random rng(settings.seed, pixel, std::uint32_t(k));
                        // Around the pixel's centre by the filter. Row 0 is the top of the image (ndc y = +1).
                        const double ndcX = (double(x) + 0.5 + filter.offset(rng.next())) / double(w) * 2.0 - 1.0;
                        const double ndcY = 1.0 - (double(y) + 0.5 + filter.offset(rng.next())) / double(h) * 2.0;
                        dvec3 origin, direction;
                        if (camera.thinLens()) {
                            const double u1 = rng.next(), u2 = rng.next();
                            camera.ray(ndcX, ndcY, u1, u2, origin, direction);
                        } else {
                            camera.ray(ndcX, ndcY, 0.0, 0.0, origin, direction);
                        }
                        dvec3 l = integrator.radiance(origin, direction, rng, localRays);
                        if (!std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.z)) l = dvec3(0.0);
                        sum[pixel] += l;
                        sumSquares[pixel] += l * l;
                    }
                }
            rays += localRays;
        };
        const auto [rowBegin, rowEnd] = tileRows(settings);
        auto inTile = [&, rowBegin = rowBegin](std::size_t begin, std::size_t end) { rows(rowBegin + begin, rowBegin + end); };
        if (jobs && jobs->threadCount() > 1) jobs->parallelFor(rowEnd - rowBegin, 1, inTile);
        else inTile(0, rowEnd - rowBegin);
        taken += count;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (settings.progress) {
            const double eta = elapsed / double(taken) * double(settings.samplesPerPixel - taken);
            std::fprintf(stderr, "\rreference: %d/%d samples per pixel, %.1f s, ETA %.1f s   ", taken, settings.samplesPerPixel, elapsed, eta);
            if (taken == settings.samplesPerPixel) std::fputc('\n', stderr);
        }
        if (settings.onPass && taken < settings.samplesPerPixel) {
            ReferenceImage preview;
            preview.samplesPerPixel = taken;
            preview.radiance = {w, h, std::vector<float>(pixels * 4, 0.0f)};
            preview.standardError = {w, h, std::vector<float>(pixels * 4, 0.0f)};
            resolve(sum, sumSquares, taken, tileRows(settings), preview);
            preview.rays = rays.load();
            preview.seconds = elapsed;
            settings.onPass(preview);
        }
        if (settings.timeLimitSeconds > 0.0 && elapsed >= settings.timeLimitSeconds && taken < settings.samplesPerPixel) {
            if (settings.progress) std::fputc('\n', stderr);
            out.warnings.push_back("time limit reached after " + std::to_string(taken) + " of " + std::to_string(settings.samplesPerPixel) +
                                   " samples per pixel");
            break;
        }
    }
    out.samplesPerPixel = taken;
    out.radiance = {w, h, std::vector<float>(pixels * 4, 0.0f)};
    out.standardError = {w, h, std::vector<float>(pixels * 4, 0.0f)};
    resolve(sum, sumSquares, taken, tileRows(settings), out);
    out.rays = rays.load();
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

double expectedRelativeRmse(const ReferenceImage& image) {
    const std::size_t n = std::size_t(image.radiance.width) * std::size_t(image.radiance.height);
    if (image.standardError.pixels.size() != n * 4 || image.radiance.pixels.size() != n * 4) return 0.0;
    double sum = 0.0;
    std::size_t counted = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (image.standardError.pixels[4 * i + 3] < 1.0f) continue;  // no samples here (another tile's rows)
        for (std::size_t c = 0; c < 3; ++c) {
            const double se = image.standardError.pixels[4 * i + c], r = image.radiance.pixels[4 * i + c];
            sum += se * se / (r * r + content::kRelativeMseFloor);
        }
        counted += 3;
    }
    return counted ? std::sqrt(sum / double(counted)) : 0.0;
}

}  // namespace facet::reference
