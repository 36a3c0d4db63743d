#pragma once
// Anti-aliasing measured against a 16x supersampled render of the same frame (facet bench aa, TaaTest): the
// anti-aliasing scene (buildAntiAliasingScene) rendered through one renderer frame after frame, at rest and
// then with its square moving or its camera panning, each frame's display image against the supersampled one of
// that frame.
#include <functional>
#include <vector>

#include <facet/ecs/Components.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/runtime/Engine.hpp>

namespace facet::bench {

struct AntiAliasingRun {
    std::vector<double> atRest;    // mean display error after each of the frames at rest (1, 2, ...)
    std::vector<double> inMotion;  // each frame's while the square moves
    double gpuMs = -1.0;           // GPU ms of the anti-aliasing passes (fxaa, taa*), mean over frames 2.. at rest
};

// Which scene and which motion: the bars or the sub-pixel lights, a mesh or an SDF square; the square moving `step` metres a frame at
// 2 m, or the camera turning step / 2 radians a frame (the same pixels a frame, everything moving).
struct AntiAliasingCase {
    bool subpixelLights = false;
    bool panCamera = false;
    bool sdfSquare = false;  // the square an SDF box (its motion vectors from TemporalPass's SDF motion)
};

// The supersampled references: one at rest, one per frame of motion (square at step, 2 step, ...).
struct AntiAliasingReferences {
    std::vector<double> atRest;
    std::vector<std::vector<double>> inMotion;
};
// Rendered at 4x the width and height without anti-aliasing, box-filtered 4x4 after tonemapping.
AntiAliasingReferences antiAliasingReferences(int width, int height, int motionFrames, float step, const AntiAliasingCase& which = {});

// `settings` sized and with its anti-aliasing choice (antiAliasing, taa); warm-up frames are not counted (a
// renderer's first frame is frame 1 here: TaaSettings::warmupFrames should be 1 to see the history grow).
AntiAliasingRun measureAntiAliasing(const render::RendererSettings& settings, ecs::AntiAliasing cameraAntiAliasing,
                                    const AntiAliasingReferences& references, int restFrames, float step, const AntiAliasingCase& which = {});

// Still frames of any scene (the cages, the normal-mapped floor): `load` fills an engine; the reference is the
// frame rendered at 4x `settings`' width and height without anti-aliasing and box-filtered 4x4 after tonemapping
// (`settings`' other choices kept); the error is a frame's mean absolute display error against it, the frame
// rendered with `settings` (its antiAliasing choice and, for TAA, its warm-up frames). Empty / -1 on failure.
std::vector<double> supersampledStill(const std::function<bool(runtime::Engine&)>& load, const render::RendererSettings& settings);
double stillFrameError(const std::function<bool(runtime::Engine&)>& load, const render::RendererSettings& settings,
                       const std::vector<double>& reference);

}  // namespace facet::bench
