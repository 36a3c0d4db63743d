#pragma once
// Procedural textures: material channels generated from parameters instead of files (seed 000: "albedo, metallic
// and roughness varying according to noise and 2D SDFs"). A pattern gives a scalar t in [0, 1] per texel, which is
// remapped to a colour between `low` and `high` (linear values, or the stored values of an sRGB slot). Patterns:
//   noise    gradient noise (Perlin 2002 "Improving Noise" fade curve, hashed gradients), `scale` cells per side
//   fbm      fractal sum of `octaves` noise layers, lacunarity 2, gain 0.5 (Musgrave)
//   checker  `scale` x `scale` squares          stripes  `scale` stripes along U
//   circles  a `scale` x `scale` grid of discs of radius `radius` (fraction of a cell), a 2D SDF
//   shapes   per cell, up to 16 2D SDF shapes (circles and rounded boxes) folded left to right with union,
//            subtraction, intersection or their smooth variants (polynomial smooth min of radius k; Quilez,
//            "Smooth minimum", 2013), in cell coordinates centred on the cell (-0.5 to 0.5)
// `edge` softens SDF patterns (fraction of a cell). The image tiles seamlessly for noise and fbm (the lattice
// wraps). Generated once per parameter set and cached like file textures (AssetCache::proceduralTexture).
#include <cstdint>
#include <string>
#include <vector>

#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/core/Math.hpp>

namespace facet::content {

// One shape of the `shapes` pattern and how it combines with the shapes before it (ignored for the first).
struct SdfShape2D {
    enum class Kind { Circle, Box };
    enum class Op { Union, Subtract, Intersect, SmoothUnion, SmoothSubtract, SmoothIntersect };
    Kind kind = Kind::Circle;
    vec2 center{0.0f};        // cell coordinates, the cell's centre is (0, 0)
    vec2 size{0.25f, 0.25f};  // circle: radius in x; box: half extents
    float rounding = 0.0f;    // box corner radius
    Op op = Op::Union;
    float k = 0.05f;          // smooth ops: blend radius (fraction of a cell)
    friend bool operator==(const SdfShape2D&, const SdfShape2D&) = default;
};

inline constexpr std::size_t kMaxSdfShapes2D = 16;

struct ProceduralTexture {
    enum class Pattern { Noise, Fbm, Checker, Stripes, Circles, Shapes };
    Pattern pattern = Pattern::Fbm;
    int resolution = 256;  // texels per side, [8, 4096]
    float scale = 8.0f;    // cells per side, [1, 256]
    int octaves = 5;       // fbm, [1, 12]
    float radius = 0.35f;  // circles, fraction of a cell
    float edge = 0.02f;    // SDF edge softness, fraction of a cell
    std::uint32_t seed = 1;
    vec4 low{0.0f, 0.0f, 0.0f, 1.0f};
    vec4 high{1.0f};
    std::vector<SdfShape2D> shapes;  // Pattern::Shapes, 1 to 16

    friend bool operator==(const ProceduralTexture&, const ProceduralTexture&) = default;
};

// Validates the parameters (errors name the field) and renders the texture as 8-bit RGBA.
core::Expected<ImageRgba8> generateProceduralTexture(const ProceduralTexture& p);
// A stable key for caching: every parameter, printed exactly.
std::string proceduralKey(const ProceduralTexture& p);

}  // namespace facet::content
