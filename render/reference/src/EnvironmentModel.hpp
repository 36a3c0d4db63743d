#pragma once
// The scene's distant light for the reference tracer: the procedural sky evaluated exactly (the same function
// the GL bake renders into its cube, render/shaders/ibl/sky.comp) or an equirectangular image read at full
// resolution, with the environment's rotation and intensity; and its importance sampling (a sun cone and the
// sphere for the sky; the image's texels by luminance times sin(theta) for maps).
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include <facet/content/AssetCache.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::reference {

using glm::dvec3;

struct EnvironmentSample {
    dvec3 direction{0.0, 1.0, 0.0};  // world, unit, towards the environment
    dvec3 radiance{0.0};
    double pdf = 0.0;  // solid angle
};

class EnvironmentModel {
public:
    // No environment: black, never sampled.
    EnvironmentModel() = default;
    EnvironmentModel(const render::RenderEnvironment& environment, const content::AssetCache& assets);
    bool present() const { return present_; }
    dvec3 radiance(const dvec3& worldDirection) const;
    double pdf(const dvec3& worldDirection) const;
    EnvironmentSample sample(double u0, double u1, double u2) const;

private:
    dvec3 toEnvironment(const dvec3& d) const;
    dvec3 toWorld(const dvec3& e) const;
    dvec3 sky(const dvec3& e) const;
    dvec3 texel(int x, int y) const;
    dvec3 mapRadiance(const dvec3& e) const;
    bool present_ = false;
    render::RenderEnvironment env_;
    double cosRotation_ = 1.0, sinRotation_ = 0.0;
    double sunProbability_ = 0.0;
    // Equirectangular map: linear rgb texels, top row first, and the sampling distribution over them.
    int width_ = 0, height_ = 0;
    std::vector<float> rgb_;
    std::vector<double> rowCdf_, columnCdf_;  // marginal over rows; conditional per row (width_ + 1 each)
    std::vector<double> texelProbability_;
};

}  // namespace facet::reference
