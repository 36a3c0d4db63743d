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
        graph::TextureId hdr, down, up, nearField;
    };
    auto handles = std::make_shared<Handles>();
    const bool eye = frame.settings.bloom.spread == BloomSpread::Eye;
    const int width = frame.ctx.targets.width, height = frame.ctx.targets.height;
    graph.addPass("bloom chain",
                  [&, handles](graph::PassBuilder& b) {
                      handles->hdr = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      handles->down = b.write(b.createTexture("bloom down", {w, h, gl::Format::Rgba16F, levels}));
                      handles->up = b.write(b.createTexture("bloom up", {w, h, gl::Format::Rgba16F, levels}));
                      if (eye) handles->nearField = b.write(b.createTexture("bloom near", {width, height, gl::Format::Rgba16F, 1}));
                  },
                  [this, &frame, handles, eye](const graph::PassResources& r) {
                      const gl::Texture2D* nearField = eye ? &r.texture(handles->nearField) : nullptr;
                      return downAndUp(frame, r.texture(handles->hdr), r.texture(handles->down), r.texture(handles->up), nearField);
                  });
    graph.addPass("bloom composite",
                  [&, handles](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(handles->up);
                      if (eye) b.read(handles->nearField);
                      t.hdr = b.writeColor(t.hdr);
                      graph.blackboard().put(t);
                  },
                  [this, &frame, handles, eye](const graph::PassResources& r) {
                      return composite(frame, r.texture(handles->up), eye ? &r.texture(handles->nearField) : nullptr);
                  });
}

core::Expected<void> BloomPass::downAndUp(const Frame& frame, const gl::Texture2D& hdr, const gl::Texture2D& down, const gl::Texture2D& up,
                                          const gl::Texture2D* nearField) {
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
    // Each level's weight in the sum: the eye's (eyeGlareWeights at the pixel angle of the frame's centre, the
    // near field taking the eight neighbours' share), or the same for all levels; they sum to 1, so the
    // composite's blend keeps the radiance. The eye's are solved once per pixel angle and chain length.
    std::vector<float> weights(std::size_t(up.levels()), 1.0f / float(up.levels()));
    if (nearField) {
        const double angle = radiansPerPixel(frame.world.camera.verticalFov, frame.ctx.targets.height);
        if (angle != eyeAngle_ || int(eye_.levels.size()) != up.levels()) {
            eye_ = eyeGlareWeights(angle, up.levels());
            eyeAngle_ = angle;
        }
        weights = eye_.levels;
        static constexpr std::string_view kNear[] = {"bloom/near.comp"};
        auto nearProgram = frame.ctx.shaders.program(kNear, {});
        if (!nearProgram) return std::unexpected(nearProgram.error());
        (*nearProgram)->use();
        (*nearProgram)->set(0, vec2(eye_.edge, eye_.corner));
        gl::bindTexture(unit::BloomSource, hdr);
        gl::bindImage(unit::PyramidOutput, *nearField, 0, gl::ImageAccess::Write);
        gl::dispatchCompute(groups(nearField->width()), groups(nearField->height()), 1);
        gl::imageBarrier();
    }
    gl::bindTexture(unit::BloomSource, down);
    gl::bindTexture(unit::BloomCoarser, up);
    for (int level = up.levels() - 1; level >= 0; --level) {
        const gl::Program& p = **(level == up.levels() - 1 ? upLast : upNext);
        p.use();
        p.set(0, float(level));
        p.set(1, weights[std::size_t(level)]);
        gl::bindImage(unit::PyramidOutput, up, level, gl::ImageAccess::Write);
        gl::dispatchCompute(groups(levelSize(up.width(), level)), groups(levelSize(up.height(), level)), 1);
        gl::imageBarrier();
    }
    return {};
}

core::Expected<void> BloomPass::composite(const Frame& frame, const gl::Texture2D& up, const gl::Texture2D* nearField) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "bloom/composite.frag"};
    static const std::vector<std::string> kNear{"NEAR"};
    auto program = frame.ctx.shaders.program(kFiles, nearField ? kNear : std::vector<std::string>{});
    if (!program) return std::unexpected(program.error());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Alpha, false});
    (*program)->use();
    (*program)->set(0, vec4(std::clamp(frame.world.camera.bloom, 0.0f, 1.0f), 0.0f, 0.0f, 0.0f));
    gl::bindTexture(unit::BloomSource, up);
    if (nearField) gl::bindTexture(unit::BloomCoarser, *nearField);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
