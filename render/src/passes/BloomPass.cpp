#include <algorithm>

#include <facet/render/GpuLayouts.hpp>
#include "BlurPyramid.hpp"
#include "BloomPass.hpp"

namespace facet::render {

namespace {
std::uint32_t groups(int size) { return std::uint32_t((size + 7) / 8); }
int levelSize(int size, int level) { return std::max(size >> level, 1); }
}  // namespace

bool BloomPass::wanted(const RenderWorld& world, const RendererSettings& settings) {
    return settings.bloom.enabled && world.camera.bloom > 0.0f && settings.debugView == DebugView::None;
}

void BloomPass::declare(graph::FrameGraph& graph, Frame& frame) {
    // The chain's base is the frame's half, rounded up, then padded to a multiple of 2^(levels - 1) so that
    // every level halves exactly: odd sizes would drop a row or column per level, and the coarser levels'
    // texels would then stand for more of the frame than they averaged (2.5% too much radiance at 160x90).
    const int halfW = (frame.ctx.targets.width + 1) / 2, halfH = (frame.ctx.targets.height + 1) / 2;
    const int levels = pyramidLevelCount(halfW, halfH, std::clamp(frame.settings.bloom.levels, 1, 16));
    const int pad = 1 << (levels - 1);
    const int w = (halfW + pad - 1) / pad * pad, h = (halfH + pad - 1) / pad * pad;
    struct Handles {
        graph::TextureId hdr, down, up;
    };
    auto handles = std::make_shared<Handles>();
    graph.addPass("bloom chain",
                  [&, handles](graph::PassBuilder& b) {
                      handles->hdr = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      handles->down = b.write(b.createTexture("bloom down", {w, h, gl::Format::Rgba16F, levels}));
                      handles->up = b.write(b.createTexture("bloom up", {w, h, gl::Format::Rgba16F, levels}));
                  },
                  [this, &frame, handles](const graph::PassResources& r) {
                      return downAndUp(frame, r.texture(handles->hdr), r.texture(handles->down), r.texture(handles->up));
                  });
    graph.addPass("bloom composite",
                  [&, handles](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(handles->up);
                      t.hdr = b.writeColor(t.hdr);
                      graph.blackboard().put(t);
                  },
                  [this, &frame, handles](const graph::PassResources& r) { return composite(frame, r.texture(handles->up)); });
}

core::Expected<void> BloomPass::downAndUp(const Frame& frame, const gl::Texture2D& hdr, const gl::Texture2D& down, const gl::Texture2D& up) {
    static constexpr std::string_view kDown[] = {"bloom/down.comp"};
    static constexpr std::string_view kUp[] = {"bloom/up.comp"};
    const BloomSettings& s = frame.settings.bloom;
    const bool threshold = s.threshold > 0.0f;
    std::vector<std::string> firstDefines;
    if (s.fireflyAverage) firstDefines.emplace_back("KARIS");
    if (threshold) firstDefines.emplace_back("THRESHOLD");
    auto first = frame.ctx.shaders.program(kDown, firstDefines);
    if (!first) return std::unexpected(first.error());
    auto next = frame.ctx.shaders.program(kDown, {});
    if (!next) return std::unexpected(next.error());
    static const std::vector<std::string> kLast{"LAST_LEVEL"};
    auto upLast = frame.ctx.shaders.program(kUp, kLast);
    if (!upLast) return std::unexpected(upLast.error());
    auto upNext = frame.ctx.shaders.program(kUp, {});
    if (!upNext) return std::unexpected(upNext.error());
    const float exposure = frame.world.camera.exposure;  // the threshold is in nits; the frame is pre-exposed
    for (int level = 0; level < down.levels(); ++level) {
        const gl::Program& p = **(level == 0 ? first : next);
        p.use();
        p.set(0, float(level == 0 ? 0 : level - 1));
        p.set(1, vec4(s.threshold * exposure, std::max(s.knee, 0.0f) * s.threshold * exposure, 0.0f, 0.0f));
        gl::bindTexture(unit::BloomSource, level == 0 ? hdr : down);
        gl::bindImage(unit::PyramidOutput, down, level, gl::ImageAccess::Write);
        gl::dispatchCompute(groups(levelSize(down.width(), level)), groups(levelSize(down.height(), level)), 1);
        gl::imageBarrier();
    }
    gl::bindTexture(unit::BloomSource, down);
    gl::bindTexture(unit::BloomCoarser, up);
    for (int level = up.levels() - 1; level >= 0; --level) {
        const gl::Program& p = **(level == up.levels() - 1 ? upLast : upNext);
        p.use();
        p.set(0, float(level));
        gl::bindImage(unit::PyramidOutput, up, level, gl::ImageAccess::Write);
        gl::dispatchCompute(groups(levelSize(up.width(), level)), groups(levelSize(up.height(), level)), 1);
        gl::imageBarrier();
    }
    return {};
}

core::Expected<void> BloomPass::composite(const Frame& frame, const gl::Texture2D& up) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "bloom/composite.frag"};
    auto program = frame.ctx.shaders.program(kFiles, {});
    if (!program) return std::unexpected(program.error());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Alpha, false});
    (*program)->use();
    (*program)->set(0, vec4(std::clamp(frame.world.camera.bloom, 0.0f, 1.0f), 1.0f / float(up.levels()), 0.0f, 0.0f));
    gl::bindTexture(unit::BloomSource, up);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
