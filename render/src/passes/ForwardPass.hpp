#pragma once
// ForwardPass: clears the HDR target and depth (reversed-Z: depth cleared to 0, test GREATER), draws opaque and
// alpha-masked geometry front-to-back by shader variant, then alpha-blended geometry back-to-front without
// depth writes. Every fragment loops over every light (the reference path that later paths must match).
#include <cstdint>
#include <unordered_map>

#include <facet/render/RenderWorld.hpp>

#include "PassContext.hpp"

namespace facet::render {

class ForwardPass {
public:
    // Returns the number of draws skipped (missing mesh or shader variant).
    std::size_t execute(const RenderWorld& world, PassContext& ctx);

private:
    // Program per variant bit set (null: failed to build); programs are owned by the ShaderLibrary, which
    // outlives the pass.
    std::unordered_map<std::uint32_t, const gl::Program*> programs_;
};

}  // namespace facet::render
