#pragma once
// Handles to assets owned by content::AssetCache. Defined in core so that components (ecs), assets (content)
// and the render world (render) can all name them without depending on each other.
#include <facet/core/Handle.hpp>

namespace facet {
using MeshHandle = core::Handle<struct MeshTag>;
using TextureHandle = core::Handle<struct TextureTag>;
}  // namespace facet
