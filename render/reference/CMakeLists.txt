# The reference path tracer: a CPU renderer of the same RenderWorld the GL renderer draws, the ground truth the
# real-time techniques are measured against. It reads the render world and the asset cache only, never the GL
# renderer. Triangle meshes are traced with Embree (Debian's libembree-dev 3.13: a well-kept BVH instead of a
# hand-written one).
facet_module(NAME reference DEPS facet::render facet::content facet::core PRIVATE_DEPS embree)
# The tracer works in double from the render world's floats throughout: the promotions are the point.
target_compile_options(facet_reference PRIVATE -Wno-double-promotion)
