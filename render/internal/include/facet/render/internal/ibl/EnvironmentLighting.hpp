#pragma once
// Image-based lighting, baked on the GPU from a RenderEnvironment (seed 000: "cache entire hemispheres of
// incoming light on startup"):
//   source    the environment as a cube map (equirectangular image resampled, or the procedural sky), mipmapped
//   specular  GGX-prefiltered radiance, one roughness per mip (perceptual roughness = level / (levels - 1))
//   sh        9 SH coefficients of irradiance (radiance projected, convolved with the clamped cosine), windowed
//             just enough that irradiance is nowhere negative
//   irradiance a cube of irradiance by direct quadrature, kept only where the SH's band limit misrepresents the
//             environment (IblSettings::diffuse); shading then reads it instead of the SH
// and the split-sum DFG table shared by every material (also drives multiscatter energy compensation).
#include <array>
#include <cstdint>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/IblSettings.hpp>
#include <facet/render/RenderWorld.hpp>
#include <facet/render/ShaderLibrary.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render::ibl {


struct BakedEnvironment {
    gl::TextureCube source;
    gl::TextureCube specular;
    std::array<vec4, 9> sh{};  // irradiance coefficients (rgb), environment units before `intensity`
    float shWindow = 0.0f;     // window strength applied (0: none); see windowShIrradiance
    float shError = 0.0f;      // mean relative irradiance error of the SH against the quadrature cube (shError())
    gl::TextureCube irradiance;  // empty unless the SH was not accurate enough (or the settings ask for the cube)
    double bakeMs = 0.0;       // CPU wall time of the bake, including the GPU wait
    std::size_t bytes = 0;     // GPU memory of the cube maps
    bool fromCache = false;    // loaded from the disk cache instead of baked
};

core::Expected<BakedEnvironment> bakeEnvironment(const RenderEnvironment& environment, const content::AssetCache& assets,
                                                 ShaderLibrary& shaders, const IblSettings& settings = {});

// The GGX-prefiltered cube of `source` (which needs its mip chain for filtered importance sampling). With
// `gpuMs`, the wall time from submission to completion (glFinish on both sides).
core::Expected<gl::TextureCube> prefilterSpecular(ShaderLibrary& shaders, const gl::TextureCube& source,
                                                  const IblSettings& settings, double* gpuMs = nullptr);
// GPU bytes of an RGBA16F cube map with `levels` mips.
std::size_t cubeMapBytes(int size, int levels);
// Direction through the centre of texel (x, y) of cube face `face` (GL order), as cubemap.glsl's cubeDirection.
vec3 cubeTexelDirection(int face, int x, int y, int size);
// Exact solid angle of texel (x, y) of a face (as cubeTexelSolidAngle in cubemap.glsl).
double cubeTexelSolidAngle(int x, int y, int size);
// Brute-force reference of one prefiltered texel: quadrature over every texel of a source level (`faces`: six
// faces, RGBA float, GL order) of the GGX lobe with n = v. Independent of the shader's sampling.
vec3 referencePrefiltered(const std::vector<float>& faces, int size, const vec3& n, float roughness);

// Irradiance E(n) = sum of L max(0, n.w) dOmega over every texel of `source` mip `level`, as a `size`^2 RGBA16F
// cube (size a multiple of 8). With `gpuMs`, the wall time from submission to completion.
core::Expected<gl::TextureCube> bakeIrradianceCube(ShaderLibrary& shaders, const gl::TextureCube& source, int level,
                                                   int size, double* gpuMs = nullptr);
// Diffuse irradiance as shading reads it (environment.glsl's diffuseIrradiance: the SH, or `cube` when given) at
// environment directions, evaluated on the GPU by debug/irradiance_probe.comp (tests, facet bench ibl).
core::Expected<std::vector<vec3>> evaluateDiffuseIrradiance(ShaderLibrary& shaders, const std::array<vec4, 9>& coefficients,
                                                            const gl::TextureCube* cube, const std::vector<vec3>& directions);
// Rec. 709 luminance of linear RGB, in double: the scalar every IBL error measure compares.
double luminance(const vec3& c);
// Mean relative error of the luminance of SH irradiance against `faces` (an irradiance cube's six faces, RGBA
// float, GL order), each texel weighted by its solid angle, i.e. the mean over the sphere of directions.
float shError(const std::array<vec4, 9>& coefficients, const std::vector<float>& faces, int size);

// RG = (A, B) of the split sum at (n.v, perceptual roughness) texel centres; `size` x `size`, RGBA16F.
core::Expected<gl::Texture2D> bakeDfgLut(ShaderLibrary& shaders, int size = 64, std::uint32_t samples = 1024);

// Irradiance SH from radiance SH: E_lm = A_l L_lm (A = pi, 2pi/3, pi/4; Ramamoorthi and Hanrahan 2001), then a
// window w_l = exp(-s l (l + 1)) with the smallest s (found by bisection) for which E >= 0 at 2,562 directions
// on a Fibonacci sphere. A bright sun otherwise rings into negative irradiance on the far side. Returns s.
float windowShIrradiance(std::array<vec4, 9>& coefficients);
// The 9 real SH basis functions at unit direction d (the CPU mirror of shBasis in sh.glsl).
std::array<float, 9> shBasis(const vec3& d);
// n near-uniform directions on the unit sphere (golden-angle spiral).
std::vector<vec3> fibonacciSphere(int n);
// Evaluates irradiance SH at unit direction n (the CPU mirror of shIrradiance in sh.glsl, without the clamp).
vec3 evaluateShIrradiance(const std::array<vec4, 9>& coefficients, const vec3& n);

}  // namespace facet::render::ibl
