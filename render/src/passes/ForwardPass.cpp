// Forward pass. Shader variants come from the material's features (which texture maps it has, alpha mask), so a
// scene compiles only the variants its materials use.
#include <algorithm>
#include <numeric>

#include <facet/core/Log.hpp>

#include "ForwardPass.hpp"

namespace facet::render {
namespace {

struct MaterialTextures {
    const gl::Texture2D* baseColor = nullptr;
    const gl::Texture2D* metallicRoughness = nullptr;
    const gl::Texture2D* normal = nullptr;
    const gl::Texture2D* emissive = nullptr;
};

std::vector<std::string> variantDefines(const RenderMaterial& m, const MaterialTextures& t, DebugView debug) {
    std::vector<std::string> d;
    if (t.baseColor) d.emplace_back("HAS_BASE_COLOR_MAP");
    if (t.metallicRoughness) d.emplace_back("HAS_METALLIC_ROUGHNESS_MAP");
    if (t.normal) d.emplace_back("HAS_NORMAL_MAP");
    if (t.emissive) d.emplace_back("HAS_EMISSIVE_MAP");
    if (m.alphaMode == RenderAlphaMode::Mask) d.emplace_back("ALPHA_MASK");
    if (debug == DebugView::Lambert) d.emplace_back("DEBUG_LAMBERT");
    return d;
}

}  // namespace

std::size_t ForwardPass::execute(const RenderWorld& world, PassContext& ctx) {
    RenderTargets& t = ctx.targets;
    t.hdrFramebuffer.bind();
    gl::setViewport(0, 0, t.width, t.height);
    gl::clearColor(t.hdrFramebuffer, 0, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    gl::clearDepth(t.hdrFramebuffer, 0.0f);  // reversed-Z: 0 is infinitely far

    // Order: opaque/mask by material then near-to-far; blend far-to-near.
    const DrawList& draws = world.draws;
    std::vector<float> viewDepth(draws.size());
    for (std::size_t i = 0; i < draws.size(); ++i) viewDepth[i] = -(world.camera.view * draws.model[i][3]).z;
    std::vector<std::size_t> opaque, blended;
    for (std::size_t i = 0; i < draws.size(); ++i)
        (world.materials[draws.material[i]].alphaMode == RenderAlphaMode::Blend ? blended : opaque).push_back(i);
    std::stable_sort(opaque.begin(), opaque.end(), [&](std::size_t a, std::size_t b) { return viewDepth[a] < viewDepth[b]; });
    std::stable_sort(blended.begin(), blended.end(), [&](std::size_t a, std::size_t b) { return viewDepth[a] > viewDepth[b]; });

    static constexpr std::string_view kFiles[] = {"forward.vert", "forward.frag"};
    std::size_t skipped = 0;
    auto drawOne = [&](std::size_t i, bool blend) {
        const RenderMaterial& m = world.materials[draws.material[i]];
        const GpuMesh* mesh = ctx.gpu.mesh(draws.mesh[i], ctx.assets);
        if (!mesh) {
            ++skipped;
            return;
        }
        MaterialTextures tex{ctx.gpu.texture(m.baseColorTexture, ctx.assets),
                             ctx.gpu.texture(m.metallicRoughnessTexture, ctx.assets),
                             ctx.gpu.texture(m.normalTexture, ctx.assets), ctx.gpu.texture(m.emissiveTexture, ctx.assets)};
        const auto defines = variantDefines(m, tex, ctx.debugView);
        auto program = ctx.shaders.program(kFiles, defines);
        if (!program) {
            static bool reported = false;
            if (!reported) core::logError(program.error().toString());
            reported = true;
            ++skipped;
            return;
        }
        const gl::Program& p = **program;
        gl::applyState({gl::DepthTest::Greater, !blend, m.doubleSided ? gl::Cull::None : gl::Cull::Back,
                        blend ? gl::Blend::Alpha : gl::Blend::Off, draws.mirrored[i] != 0});
        p.use();
        p.set(0, draws.model[i]);
        p.set(1, draws.normalMatrix[i]);
        p.set(2, m.baseColor);
        p.set(3, vec4(m.emissive, 0.0f));
        p.set(4, vec4(m.metallic, m.roughness, m.normalScale, m.occlusionStrength));
        p.set(5, m.alphaCutoff);
        p.set(6, draws.mirrored[i] ? -1.0f : 1.0f);
        if (tex.baseColor) gl::bindTexture(0, *tex.baseColor);
        if (tex.metallicRoughness) gl::bindTexture(1, *tex.metallicRoughness);
        if (tex.normal) gl::bindTexture(2, *tex.normal);
        if (tex.emissive) gl::bindTexture(4, *tex.emissive);
        mesh->vertexArray.bind();
        gl::drawIndexed(mesh->indexCount);
    };
    for (std::size_t i : opaque) drawOne(i, false);
    for (std::size_t i : blended) drawOne(i, true);
    return skipped;
}

}  // namespace facet::render
