#pragma once
// Bloom (render/src/passes/BloomPass.cpp, shaders/bloom/): the camera's `bloom` strength decides how much of the
// frame's radiance the glare spreads; these settings decide how it is computed.
namespace facet::render {

struct BloomSettings {
    // On: a camera with bloom > 0 gets it; off: no bloom pass or target at all.
    bool enabled = true;
    // Levels of the chain from half resolution down: the widest glare is about 2^(levels + 1) pixels across.
    int levels = 6;
    // The first downsample's luma-weighted (Karis) average: a single firefly pixel cannot flash into a glare
    // block, but every small bright source loses part of its glare: a 1000-nit square kept 0.80 of the frame's
    // radiance at strength 0.5, 40% of its glare gone (BloomTest). Off by default, so that bloom only moves
    // radiance; on for frames whose fireflies flicker.
    bool fireflyAverage = false;
    // A stylised look: only radiance above `threshold` (nits; 0: off) blooms, with a soft knee of `knee` times the
    // threshold. Off, the blur moves radiance without adding or removing any (energy-conserving).
    float threshold = 0.0f;
    float knee = 0.5f;
};

}  // namespace facet::render
