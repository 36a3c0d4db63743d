#pragma once
// The engine's scene after one simulated frame (as renderScene's first frame sees it) through the reference
// path tracer, on two worker threads: the reference side of the real-time-against-reference tests.
#include <facet/core/JobSystem.hpp>
#include <facet/reference/PathTracer.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/Engine.hpp>

namespace facet::test {

inline core::Expected<reference::ReferenceImage> referenceOf(runtime::Engine& engine, int width, int height, int samplesPerPixel,
                                                             bool multipleScattering = true, int maxBounces = 1) {
    engine.update(1.0 / 60.0);
    render::ExtractSettings es;
    es.aspect = float(width) / float(height);
    const render::RenderWorld world = render::extractRenderWorld(engine.registry(), es);
    reference::ReferenceSettings rs;
    rs.width = width;
    rs.height = height;
    rs.samplesPerPixel = samplesPerPixel;
    rs.multipleScattering = multipleScattering;
    rs.maxBounces = maxBounces;
    core::JobSystem jobs(2);
    return reference::renderReference(world, engine.assets(), rs, &jobs);
}

}  // namespace facet::test
