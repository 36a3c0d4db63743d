#pragma once
// Procedural textures: material channels generated from parameters instead of files (seed 000: "albedo, metallic
// and roughness varying according to noise and 2D SDFs"). A pattern gives a scalar t in [0, 1] per texel, which is
// remapped to a colour between `low` and `high` (linear values, or the stored values of an sRGB slot). Patterns:
//   noise    gradient noise (Perlin 2002 "Improving Noise" fade curve, hashed gradients), `scale` cells per side
//   fbm      fractal sum of `octaves` noise layers, lacunarity 2, gain 0.5 (Musgrave)
//   checker  `scale` x `scale` squares          stripes  `scale` stripes along U
//   circles  a `scale` x `scale` grid of discs of radius `radius` (fraction of a cell), a 2D SDF
// `edge` softens SDF patterns (fraction of a cell). The image tiles seamlessly for noise and fbm (the lattice
// wraps). Generated once per parameter set and cached like file textures (AssetCache::proceduralTexture).
#include <cstdint>
#include <string>

#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/core/Math.hpp>

namespace facet::content {

struct ProceduralTexture {
    enum class Pattern { Noise, Fbm, Checker, Stripes, Circles };
    Pattern pattern = Pattern::Fbm;
    int resolution = 256;  // texels per side, [8, 4096]
    float scale = 8.0f;    // cells per side, [1, 256]
    int octaves = 5;       // fbm, [1, 12]
    float radius = 0.35f;  // circles, fraction of a cell
    float edge = 0.02f;    // SDF edge softness, fraction of a cell
    std::uint32_t seed = 1;
    vec4 low{0.0f, 0.0f, 0.0f, 1.0f};
    vec4 high{1.0f};

    friend bool operator==(const ProceduralTexture&, const ProceduralTexture&) = default;
};

// Validates the parameters (errors name the field) and renders the texture as 8-bit RGBA.
core::Expected<ImageRgba8> generateProceduralTexture(const ProceduralTexture& p);
// A stable key for caching: every parameter, printed exactly.
std::string proceduralKey(const ProceduralTexture& p);

}  // namespace facet::content
