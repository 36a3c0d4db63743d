#pragma once
// Bloom (render/src/passes/BloomPass.cpp, shaders/bloom/): the camera's `bloom` strength decides how much of the
// frame's radiance the glare spreads; these settings decide how it is computed.
namespace facet::render {

// How the chain's levels are weighted into the glare. Eye: level k weighs the share the eye's glare spread
// (CIE 146:2002, GlareSpread.hpp) puts in the band of pixels the level stands for, at the camera's pixel angle,
// so the glare has the eye's sharp core and faint wide skirt at any resolution and field of view (measured
// against a direct convolution with that spread: BloomAgainstGlareTest). Flat: every level the same (the
// classic mip-chain bloom: a wide, soft haze; a stylised look).
enum class BloomSpread { Eye, Flat };

struct BloomSettings {
    // On: a camera with bloom > 0 gets it; off: no bloom pass or target at all.
    bool enabled = true;
    BloomSpread spread = BloomSpread::Eye;
    // Levels of the chain from half resolution down: level k spreads over the band 2^(k+1) .. 2^(k+2) px (the
    // eye's spread: GlareSpread.hpp), so the glare reaches about 2^(levels + 1) px.
    int levels = 6;
    // The first downsample's luma-weighted (Karis) average: a single firefly pixel cannot flash into a glare
    // block, but every small bright source loses part of its glare: a 1000-nit square kept 0.90 of the frame's
    // radiance at strength 0.5 with 3 levels, 20% of its glare gone (BloomTest; the near field is not averaged). Off by default, so that bloom only moves
    // radiance; on for frames whose fireflies flicker.
    bool fireflyAverage = false;
    // A stylised look: only radiance above `threshold` (nits; 0: off) blooms, with a soft knee of `knee` times the
    // threshold. Off, the blur moves radiance without adding or removing any (energy-conserving).
    float threshold = 0.0f;
    float knee = 0.5f;
};

}  // namespace facet::render
