#pragma once
// The eye's glare: the CIE General Disability Glare equation (CIE 146:2002; Vos, "On the cause of disability
// glare and its dependence on glare angle, age and ocular pigmentation", Clin Exp Optom 86(6), 2003), the
// veiling luminance a point source scatters across the retina per lux at the eye, as a function of the angle
// from the source:
//     L_veil / E_glare = 10 / t^3 + (5 / t^2 + 0.1 p / t) (1 + (A / 62.5)^4) + 0.0025 p   [sr^-1, t in degrees]
// valid for 0.1 .. 100 degrees. It is the shape bloom's levels are weighted to (BloomSettings::spread) and the
// kernel of the CPU reference bloom is measured against (`glareReference`; `facet render --bloom reference`).
#include <vector>

#include <facet/content/Image.hpp>

namespace facet::render {

// The observer: the CIE report's age (years) and pigmentation factor (0 very dark eyes, 0.5 brown, 1 light
// blue-green, 1.2 very light). A 25-year-old with brown eyes by default.
struct EyeGlare {
    double age = 25.0;
    double pigment = 0.5;
};

// The angle one pixel subtends at the frame's centre for a vertical field of view over `height` pixels.
double radiansPerPixel(double verticalFov, int height);

// L_veil / E_glare at `thetaDegrees` from the source, per steradian, within the equation's domain of 0.1 .. 100
// degrees and 0 outside it: below 0.1 degrees is the image of the source itself, not glare (the eye resolves
// about 0.02 degrees), and extrapolating the t^-3 core there would put more light in the neighbouring pixels of
// a fine frame (1280x720 at 46 degrees: 0.064 degrees a pixel) than the eye scatters at all.
double cieGlareSpread(double thetaDegrees, const EyeGlare& eye = {});

// The share of a point source's light the eye scatters to angles between theta0 and theta1 (degrees): the
// spread integrated over that annulus of the sphere. 0.1 .. 100 degrees holds 0.274 for the default observer.
double glareShare(double theta0Degrees, double theta1Degrees, const EyeGlare& eye = {});

// The share of a point source's light the eye scatters into the pixel at offset (dx, dy) from the source's
// pixel: the spread integrated over that pixel (small angles: solid angle = area x radiansPerPixel^2), sampled
// 8x8 within 4 px of the source, where theta^-3 changes across a pixel, at the pixel's centre beyond.
double glarePixelShare(int dx, int dy, double radiansPerPixel, const EyeGlare& eye = {});

// The radial band of the frame (pixels from the source) bloom's chain level k stands for: [2^(k+1), 2^(k+2)) px.
// Level k's texels are 2^(k+1) px; its blur puts about half of what it spreads there and the rest in the
// neighbouring bands (measured one level at a time: GlareSpread.cpp's levelSpread). Half resolution cannot hold
// the glare of the eight pixels around a source (the eye's sharp core, at coarse pixel angles most of its
// glare): the near field does, at full resolution.
double bloomLevelInnerRadius(int level);

// How bloom spreads the eye's glare: the near field's weights (each of the four edge and four corner neighbours
// of a pixel, at full resolution) and each chain level's (the finest first), all summing to 1 so that bloom
// stays energy-conserving, solved so that the levels' measured spread over the bands gives each band the eye's
// share; `share` is how much of the light the eye scatters over all of them (the physical bloom strength at
// this pixel angle and chain length).
struct EyeGlareWeights {
    float edge = 0.0f, corner = 0.0f;
    std::vector<float> levels;
    double share = 0.0;
};
EyeGlareWeights eyeGlareWeights(double radiansPerPixel, int levels, const EyeGlare& eye = {});

// Bloom's reference: `frame` (linear HDR) convolved directly, pixel by pixel, with the eye's glare spread over
// the pixels 1 .. reachPixels px from each (glarePixelShare, normalised to 1 over the whole disc), blended as the bloom composite does: frame (1 - strength) + glare
// strength. Nothing comes in from beyond the frame's border and what spreads past it is gone. O(pixels x disc):
// a test and picture tool, not a real-time path.
content::ImageRgbaF glareReference(const content::ImageRgbaF& frame, double radiansPerPixel, float strength, double reachPixels,
                                   const EyeGlare& eye = {});

}  // namespace facet::render
