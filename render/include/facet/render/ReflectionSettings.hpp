#pragma once
// Screen-space reflections (render/src/passes/ReflectionPass.cpp, shaders/ssr_trace.frag): rays from the opaque
// surfaces' mirror-to-dominant direction traced through a hierarchical-Z pyramid of the frame's depth, shaded
// from a pre-filtered pyramid of the previous frame's HDR colour at the level the GGX lobe's cone covers, and
// blended into the image-based specular light as IBL (1 - a) + SSR a. Defaults from `facet bench ssr`
// (docs/architecture.md, "Screen-space reflections").
namespace facet::render {

struct ReflectionSettings {
    // On: a camera with screenSpaceReflections gets them; off: no SSR pass, target or shader variant at all.
    bool enabled = true;
    // Hierarchical-Z iterations per ray (a ray that runs out is a miss). facet bench ssr: the error stops falling
    // at 32 on its floors (16 leaves 16% more on the mirror), and 64 or 128 cost no more there.
    int maxSteps = 32;
    // A ray point behind the depth buffer counts as a hit while it is within this fraction of the surface's
    // distance behind it (relative, so the test is the same at every scene scale); farther, the ray passed behind.
    float thickness = 0.05f;
    // Perceptual roughness above which the IBL alone carries the reflection; SSR fades out over the last 20%.
    // Measured against the reference tracer (ReflectionsAgainstReferenceTest): without a cutoff, SSR's error on
    // a glossy floor meets the IBL's at 0.6 and exceeds it above (a single cone-filtered sample of a wide lobe).
    float roughnessCutoff = 0.6f;
    float maxDistance = 1.0e4f;    // metres a reflection ray is traced (fades out over its last 20%)
    float edgeFade = 0.05f;        // fraction of the screen over which hits near its border fade out
    int pyramidLevels = 7;         // levels of the colour pyramid
    // Trace one ray per 2x2 pixels (from the block's lower-left pixel) into a half-size target that shading reads
    // nearest. facet bench ssr: half the GPU time at the same error over its floors; off by default because a
    // mirror's reflected edges move by up to 0.8 px with it (still within 1 px; ReflectionsAgainstReferenceTest).
    bool halfResolution = false;
    // At half resolution, start each block's ray from a pixel of the block picked by a hash instead of its
    // lower-left one (include/ssr_start.glsl), turning that corner's bias into noise for the resolve to remove.
    // Measured (ReflectionsAgainstReferenceTest's mirror, with the resolve): reflected edges' centroids within 0.46
    // px against 0.39 without the jitter, 2 pixels past 1 px against 1: a spatial filter does not average a
    // per-block choice away (accumulation over frames would), so it is off.
    bool jitter = false;
    // Filter the traced reflections into a full-resolution target before shading reads them (ssr/resolve.frag: a
    // joint bilateral over the rays started around each pixel, by distance, depth and normal). Measured: at half
    // resolution the mirror's centroids move by 0.39 px at most instead of 0.83 (1 of 782 pixels past 1 px, its
    // edge softened); at full resolution nothing on the mirror and 1% less error on the glossy floors (facet
    // bench ssr: 0.0705 / 0.1034 against 0.0712 / 0.1037) for ~5 ms more of llvmpipe's frame, so it is off.
    bool resolve = false;
    // Where reflected radiance is read. PreviousFrame: the last frame's final HDR colour, reprojected with the
    // camera's motion, so that shading blends the reflections in as it runs (a priming frame when there is no
    // history). ThisFrame: this frame's lit opaque colour; shading runs with the IBL alone and writes its specular
    // albedo and environment light to two more targets, and a composite after it swaps the environment for the
    // reflections by their confidence (the same blend, after the fact). Measured (facet bench ssr,
    // ReflectionsAgainstReferenceTest): the same error against the reference on every floor (0.046 / 0.065 /
    // 0.104 and 0.046 / 0.065 / 0.104) and the same mirror geometry; this frame's is exact under camera motion
    // (the previous frame's: within 0.0041 of the floor's radiance after a 10 px move) and needs no priming
    // frame, but costs two RGBA16F targets (16 bytes a pixel) and 1-8 ms more of llvmpipe's ~30 ms frame, and
    // reflects one bounce where the previous frame's colour accumulates more. Hence the previous frame.
    enum class Source { PreviousFrame, ThisFrame } source = Source::PreviousFrame;
};

}  // namespace facet::render
