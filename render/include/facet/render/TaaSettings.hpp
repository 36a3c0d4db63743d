#pragma once
// Temporal anti-aliasing (render/src/passes/TemporalPass.cpp, shaders/taa/, docs/architecture.md "Temporal
// anti-aliasing"): the projection jittered by a Halton (2, 3) sequence, each frame's samples reprojected into an
// accumulated history by per-pixel motion (the camera's from depth, moving meshes' from their previous matrices),
// the history read with a Catmull-Rom filter, clipped to the current neighbourhood's colour variance in YCoCg,
// rejected where it was disoccluded or off screen, and blended in tonemapped (luminance-weighted) space.
// Defaults from `facet bench aa`.
namespace facet::render {

struct TaaSettings {
    // Halton (2, 3) jitter positions before the sequence repeats. facet bench aa (160x90): 16 reaches 0.0038 of
    // error after 16 frames at rest against 8's 0.0046 and 4's 0.0064, and 0.0071 in motion against 0.0077.
    int sequenceLength = 16;
    // The weight of the current frame once the history is warm (1 / (frames + 1) before: a running mean).
    float blend = 0.1f;
    // Variance clipping box: the neighbourhood's mean +- gamma standard deviations (Salvi 2016).
    float varianceGamma = 1.0f;
    // The box's smallest half extent (tonemapped YCoCg, c / (1 + luma)): a neighbourhood whose samples all missed a
    // sub-pixel feature this frame is flat, and a box collapsed onto it erases what the history holds of the
    // feature; a floor keeps faint sub-pixel detail at the cost of trails up to that bright. facet bench aa, its
    // 1 cm bars at 160x90: 0.0101 at rest without a floor (worse than FXAA's 0.0117 only by the bars lost), 0.0060
    // with 0.03, 0.0046 with 0.1; in motion 0.0113, 0.0073, 0.0077.
    float clipFloor = 0.1f;
    // A still image (a renderer with no history, or after a cut) first renders this many frames of the same
    // world, so that `facet render` and the frame-capture tests get the accumulated image deterministically.
    int warmupFrames = 16;
    // A pixel whose reprojected depth differs from the history's by more than this fraction (of 1 / z) was
    // hidden in the previous frame: its history is dropped.
    float disocclusionThreshold = 0.02f;
};

}  // namespace facet::render
