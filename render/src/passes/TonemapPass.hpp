#pragma once
// TonemapPass: pre-exposed HDR -> the selected tone curve -> sRGB encoding, into the display target.
#include "PassContext.hpp"

namespace facet::render {

class TonemapPass {
public:
    core::Expected<void> execute(PassContext& ctx);

private:
    gl::VertexArray empty_;
};

}  // namespace facet::render
