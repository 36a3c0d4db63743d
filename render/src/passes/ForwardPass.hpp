#pragma once
// ForwardPass: clears the HDR target and depth (reversed-Z: depth cleared to 0, test GREATER), draws opaque and
// alpha-masked geometry front-to-back by shader variant, then alpha-blended geometry back-to-front without
// depth writes. Every fragment loops over every light (the reference path that later paths must match).
#include <cstdint>
#include <functional>
#include <unordered_map>

#include <facet/render/RenderWorld.hpp>

#include "PassContext.hpp"

namespace facet::render {

class ForwardPass {
public:
    // Returns the number of draws skipped (missing mesh or shader variant). `beforeBlended` runs between the
    // opaque and the blended draws (the sky background, which blended surfaces must cover).
    std::size_t execute(const RenderWorld& world, PassContext& ctx, const std::function<void()>& beforeBlended = {});

private:
    // Program per variant bit set (null: failed to build); programs are owned by the ShaderLibrary, which
    // outlives the pass.
    std::unordered_map<std::uint32_t, const gl::Program*> programs_;
};

}  // namespace facet::render
