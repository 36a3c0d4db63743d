#include <algorithm>
#include <cmath>

#include "EnvironmentModel.hpp"
#include "Frames.hpp"

namespace facet::reference {
namespace {

double luminance(const dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

std::size_t upperBound(const std::vector<double>& cdf, std::size_t first, std::size_t count, double u) {
    const auto begin = cdf.begin() + std::ptrdiff_t(first);
    const auto it = std::upper_bound(begin, begin + std::ptrdiff_t(count) + 1, u);
    return std::size_t(std::clamp<std::ptrdiff_t>(it - begin - 1, 0, std::ptrdiff_t(count) - 1));
}

}  // namespace

EnvironmentModel::EnvironmentModel(const render::RenderEnvironment& environment, const content::AssetCache& assets)
    : present_(true), env_(environment), cosRotation_(std::cos(environment.rotation)), sinRotation_(std::sin(environment.rotation)) {
    const content::TextureAsset* map = environment.map.isNull() ? nullptr : assets.texture(environment.map);
    if (map && map->image.width > 0 && map->image.height > 0) {
        width_ = map->image.width;
        height_ = map->image.height;
        const std::size_t n = std::size_t(width_) * std::size_t(height_);
        rgb_.resize(n * 3);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < 3; ++c)
                rgb_[3 * i + c] = map->pixelsFloat.size() == n * 4 ? map->pixelsFloat[4 * i + c] : float(map->image.pixels[4 * i + c]) / 255.0f;
        // Texel weights: luminance times the solid angle of the row (sin theta), plus a floor so that every
        // texel bilinear filtering reaches keeps some density.
        std::vector<double> weight(n);
        double total = 0.0;
        for (int y = 0; y < height_; ++y) {
            const double sinTheta = std::sin(kPi * (double(y) + 0.5) / double(height_));
            for (int x = 0; x < width_; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
                weight[i] = luminance(texel(x, y)) * sinTheta;
                total += weight[i];
            }
        }
        const double floor = std::max(1e-3 * total / double(n), 1e-30);
        columnCdf_.assign(std::size_t(height_) * std::size_t(width_ + 1), 0.0);
        rowCdf_.assign(std::size_t(height_ + 1), 0.0);
        texelProbability_.resize(n);
        for (int y = 0; y < height_; ++y) {
            const double sinTheta = std::sin(kPi * (double(y) + 0.5) / double(height_));
            double row = 0.0;
            const std::size_t base = std::size_t(y) * std::size_t(width_ + 1);
            for (int x = 0; x < width_; ++x) {
                row += weight[std::size_t(y) * std::size_t(width_) + std::size_t(x)] + floor * sinTheta;
                columnCdf_[base + std::size_t(x) + 1] = row;
            }
            for (int x = 0; x <= width_; ++x) columnCdf_[base + std::size_t(x)] /= std::max(row, 1e-300);
            rowCdf_[std::size_t(y) + 1] = rowCdf_[std::size_t(y)] + row;
        }
        const double sum = rowCdf_.back();
        for (double& c : rowCdf_) c /= sum;
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) {
                const std::size_t base = std::size_t(y) * std::size_t(width_ + 1);
                texelProbability_[std::size_t(y) * std::size_t(width_) + std::size_t(x)] =
                    (rowCdf_[std::size_t(y) + 1] - rowCdf_[std::size_t(y)]) * (columnCdf_[base + std::size_t(x) + 1] - columnCdf_[base + std::size_t(x)]);
            }
    } else if (environment.sunCosRadius < 1.0f && environment.sunRadiance > 0.0f) {
        // The sun's share of the sky's power, estimated: its radiance times its solid angle against the sky's mean.
        const double sun = double(environment.sunRadiance) * 2.0 * kPi * (1.0 - double(environment.sunCosRadius));
        const double sky = 4.0 * kPi * luminance((dvec3(environment.zenith) + dvec3(environment.horizon) + dvec3(environment.ground)) / 3.0);
        sunProbability_ = std::clamp(sun / std::max(sun + sky, 1e-300), 0.0, 0.9);
    }
}

// World -> environment direction: the environment is rotated by +rotation about +Y (environment.glsl).
dvec3 EnvironmentModel::toEnvironment(const dvec3& d) const {
    return dvec3(cosRotation_ * d.x - sinRotation_ * d.z, d.y, sinRotation_ * d.x + cosRotation_ * d.z);
}
dvec3 EnvironmentModel::toWorld(const dvec3& e) const {
    return dvec3(cosRotation_ * e.x + sinRotation_ * e.z, e.y, -sinRotation_ * e.x + cosRotation_ * e.z);
}

dvec3 EnvironmentModel::sky(const dvec3& e) const {
    dvec3 l;
    if (e.y >= 0.0) {
        l = glm::mix(dvec3(env_.zenith), dvec3(env_.horizon), std::pow(1.0 - e.y, 4.0));
    } else {
        const double t = std::clamp(-e.y / 0.1, 0.0, 1.0);
        l = glm::mix(dvec3(env_.horizon), dvec3(env_.ground), t * t * (3.0 - 2.0 * t));
    }
    if (env_.sunCosRadius < 1.0f && glm::dot(e, dvec3(env_.sunDirection)) >= double(env_.sunCosRadius)) l += dvec3(env_.sunRadiance);
    return l;
}

dvec3 EnvironmentModel::texel(int x, int y) const {
    x = ((x % width_) + width_) % width_;
    y = std::clamp(y, 0, height_ - 1);
    const std::size_t i = 3 * (std::size_t(y) * std::size_t(width_) + std::size_t(x));
    return dvec3(rgb_[i], rgb_[i + 1], rgb_[i + 2]);
}

// Bilinear, repeating in longitude and clamped in latitude, as the GPU samples the map. u = 0.5 + atan(x, -z) /
// 2pi, v = acos(y) / pi (render/shaders/ibl/equirect_to_cube.comp).
dvec3 EnvironmentModel::mapRadiance(const dvec3& e) const {
    const double u = 0.5 + std::atan2(e.x, -e.z) / (2.0 * kPi), v = std::acos(std::clamp(e.y, -1.0, 1.0)) / kPi;
    const double fx = u * double(width_) - 0.5, fy = v * double(height_) - 0.5;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const double tx = fx - double(x0), ty = fy - double(y0);
    return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), tx), glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx), ty);
}

dvec3 EnvironmentModel::radiance(const dvec3& worldDirection) const {
    if (!present_) return dvec3(0.0);
    const dvec3 e = toEnvironment(worldDirection);
    return (width_ ? mapRadiance(e) : sky(e)) * double(env_.intensity);
}

double EnvironmentModel::pdf(const dvec3& worldDirection) const {
    if (!present_) return 0.0;
    const dvec3 e = toEnvironment(worldDirection);
    if (width_) {
        const double u = 0.5 + std::atan2(e.x, -e.z) / (2.0 * kPi), v = std::acos(std::clamp(e.y, -1.0, 1.0)) / kPi;
        const int x = std::clamp(int(u * double(width_)), 0, width_ - 1), y = std::clamp(int(v * double(height_)), 0, height_ - 1);
        const double sinTheta = std::sqrt(std::max(0.0, 1.0 - e.y * e.y));
        // Uniform in (u, v) within a texel: d(omega) = 2 pi^2 sin(theta) du dv at the direction itself.
        return texelProbability_[std::size_t(y) * std::size_t(width_) + std::size_t(x)] * double(width_) * double(height_) /
               (2.0 * kPi * kPi * std::max(sinTheta, 1e-12));
    }
    double p = (1.0 - sunProbability_) / (4.0 * kPi);
    if (sunProbability_ > 0.0 && glm::dot(e, dvec3(env_.sunDirection)) >= double(env_.sunCosRadius))
        p += sunProbability_ / (2.0 * kPi * (1.0 - double(env_.sunCosRadius)));
    return p;
}

EnvironmentSample EnvironmentModel::sample(double u0, double u1, double u2) const {
    EnvironmentSample s;
    if (!present_) return s;
    dvec3 e;
    if (width_) {
        const std::size_t y = upperBound(rowCdf_, 0, std::size_t(height_), u1);
        const std::size_t base = y * std::size_t(width_ + 1);
        const std::size_t x = upperBound(columnCdf_, base, std::size_t(width_), u2);
        // Uniform within the texel (the pdf above is constant over it): where u fell inside its bucket, rescaled.
        auto within = [](const std::vector<double>& cdf, std::size_t i, double u) {
            return std::clamp((u - cdf[i]) / std::max(cdf[i + 1] - cdf[i], 1e-300), 0.0, 1.0 - 1e-12);
        };
        const double u = (double(x) + within(columnCdf_, base + x, u2)) / double(width_);
        const double v = (double(y) + within(rowCdf_, y, u1)) / double(height_);
        const double phi = (u - 0.5) * 2.0 * kPi, theta = v * kPi;
        e = dvec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
    } else if (u0 < sunProbability_) {
        // Uniform in the sun's cone.
        const double cosT = 1.0 - u1 * (1.0 - double(env_.sunCosRadius)), sinT = std::sqrt(std::max(0.0, 1.0 - cosT * cosT));
        const double phi = 2.0 * kPi * u2;
        dvec3 t, b;
        const dvec3 n = glm::normalize(dvec3(env_.sunDirection));
        orthonormalFrame(n, t, b);
        e = glm::normalize(t * (sinT * std::cos(phi)) + b * (sinT * std::sin(phi)) + n * cosT);
    } else {
        const double z = 1.0 - 2.0 * u1, r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = 2.0 * kPi * u2;
        e = dvec3(r * std::cos(phi), z, r * std::sin(phi));
    }
    s.direction = toWorld(e);
    s.radiance = radiance(s.direction);
    s.pdf = pdf(s.direction);
    return s;
}

}  // namespace facet::reference
