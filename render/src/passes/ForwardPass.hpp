#pragma once
// ForwardPass: clears the HDR target and depth (reversed-Z: depth cleared to 0, test GREATER), draws opaque and
// alpha-masked geometry front-to-back by shader variant, then alpha-blended geometry back-to-front without
// depth writes. Every fragment loops over every light (the reference path that later paths must match).
#include <facet/render/RenderWorld.hpp>

#include "PassContext.hpp"

namespace facet::render {

class ForwardPass {
public:
    // Returns the number of draws skipped (missing mesh or shader variant).
    std::size_t execute(const RenderWorld& world, PassContext& ctx);
};

}  // namespace facet::render
