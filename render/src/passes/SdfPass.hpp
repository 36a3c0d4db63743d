#pragma once
// SDF shapes: prepare() uploads the frame's SDF programs (RenderWorld::sdf) to storage buffers 6-9; march()
// sphere traces every pixel in one full-screen pass (sdf_march.frag), writing depth and either the G-buffer
// (deferred) or the id of the SDF root hit (forward paths); shade() then lights the forward paths' SDF pixels
// with the mesh lighting code (sdf_shade.frag). Scenes without SDF entities declare none of these passes.
#include <cstdint>
#include <unordered_map>

#include <facet/render/SdfSettings.hpp>

#include "Frame.hpp"

namespace facet::render {

class SdfPass {
public:
    void prepare(const RenderWorld& world, const SdfSettings& settings);
    bool active() const { return roots_ > 0; }

    // The SDF feature's passes. The march (into the G-buffer on the deferred path, else into its own id and normal
    // targets) puts SdfSurfaces on the blackboard, and SdfShadowCasting when a root casts shadows; the forward
    // paths' shading pass then lights the SDF pixels.
    void declareMarch(graph::FrameGraph& graph, Frame& frame);
    void declareShading(graph::FrameGraph& graph, Frame& frame);
    // Into `target` (bound by the frame graph): the G-buffer attachments + HDR + depth when `gbuffer`, else the
    // id target (cleared here) + the normal target + depth.
    core::Expected<void> march(PassContext& ctx, const RenderWorld& world, const SdfSettings& settings, bool gbuffer, bool reflectionSurfaces,
                               const gl::Framebuffer& target);
    core::Expected<void> shade(PassContext& ctx, const RenderWorld& world, const SdfSettings& settings,
                               const gl::Texture2D& depth, const gl::Texture2D& ids, const gl::Texture2D& normals,
                               std::uint32_t lightBits);
    std::size_t bytes() const { return nodes_.size() + program_.size() + roots_buffer_.size() + materials_.size(); }
    // Whether any root casts shadows (then ShadowPass traces SDF shadow rays for every shadowed light).
    bool castsShadows() const { return castsShadows_; }
    // The stack-size defines every SDF shader of this frame needs, and its march uniform (steps, pixel
    // half-angle, relaxation, root count).
    std::vector<std::string> defines(bool gbuffer) const;
    vec4 marchUniform(const RenderWorld& world, const SdfSettings& settings, int height) const;

private:
    gl::Buffer nodes_, program_, roots_buffer_, materials_;
    std::uint32_t roots_ = 0;
    bool castsShadows_ = false;
    std::size_t stackDepth_ = 1, pointDepth_ = 1;
    std::string generated_;  // SdfSettings::generatedShader: the scene's distance function
    gl::VertexArray empty_;
};

}  // namespace facet::render
