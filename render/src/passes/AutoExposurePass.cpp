#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include "AutoExposurePass.hpp"

namespace facet::render {

namespace {
constexpr int kMaxBins = 256;  // exposure_histogram.comp's shared arrays (one bin per invocation of a 16x16 group)
int binCount(const RendererSettings& s) { return std::clamp(s.autoExposure.bins, 1, kMaxBins); }
}  // namespace

bool AutoExposurePass::wanted(const RenderWorld& world, const RendererSettings& settings) {
    return settings.autoExposure.enabled && world.camera.autoExposure && settings.debugView == DebugView::None;
}

float AutoExposurePass::frameExposure(const RenderWorld& world, const RendererSettings& settings) const {
    if (!wanted(world, settings) || !valid_) return world.camera.exposure;
    return exposureFromEv100(ev100_ - world.camera.exposureCompensation);
}

void AutoExposurePass::declare(graph::FrameGraph& graph, Frame& frame) {
    auto hdr = std::make_shared<graph::TextureId>();
    graph.addPass("exposure histogram",
                  [&, hdr](graph::PassBuilder& b) {
                      *hdr = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      b.sideEffect();  // read back after the frame
                  },
                  [this, &frame, hdr](const graph::PassResources& r) { return execute(frame, r.texture(*hdr)); });
}

core::Expected<void> AutoExposurePass::execute(const Frame& frame, const gl::Texture2D& hdr) {
    static constexpr std::string_view kFiles[] = {"exposure_histogram.comp"};
    auto program = frame.ctx.shaders.program(kFiles, {});
    if (!program) return std::unexpected(program.error());
    const AutoExposureSettings& s = frame.settings.autoExposure;
    const int bins = binCount(frame.settings);
    constexpr std::size_t kBytes = 2 * kMaxBins * sizeof(std::uint32_t);
    Slot& slot = slots_[current_];
    if (!slot.buffer.name()) slot.buffer = gl::Buffer::create(kBytes, nullptr, true);
    static const std::vector<std::uint32_t> kZeros(2 * kMaxBins, 0u);
    slot.buffer.update(0, kBytes, kZeros.data());
    const float range = std::max(s.maxLog2Luminance - s.minLog2Luminance, 1e-3f);
    slot.shadedExposure = frame.exposure;
    slot.pending = true;
    (*program)->use();
    (*program)->set(0, vec4(s.minLog2Luminance, float(bins) / range, float(bins), 1.0f / frame.exposure));
    (*program)->set(1, frame.world.camera.centreWeighted ? 1 : 0);
    gl::bindTexture(unit::ExposureHdr, hdr);
    gl::bindStorageBuffer(ssbo::ExposureHistogram, slot.buffer);
    gl::dispatchCompute(std::uint32_t((hdr.width() + 15) / 16), std::uint32_t((hdr.height() + 15) / 16), 1);
    gl::storageBarrier();
    return {};
}

float AutoExposurePass::update(const RenderWorld& world, const RendererSettings& settings, bool prime) {
    const AutoExposureSettings& s = settings.autoExposure;
    // This frame's histogram (priming, or no latency: the read waits for the frame), or the previous frame's,
    // which the GPU finished while this one was submitted. The next frame bins into the other buffer.
    const bool own = prime || s.readBackLatency <= 0;
    Slot& slot = slots_[own ? current_ : current_ ^ 1u];
    current_ ^= 1u;
    if (!slot.pending || !slot.buffer.name()) return 0.0f;  // nothing binned there yet: the exposure holds
    slot.pending = false;
    const int bins = binCount(settings);
    std::vector<std::uint32_t> data(2 * kMaxBins);
    slot.buffer.read(0, data.size() * sizeof(std::uint32_t), data.data());
    histogram_.minLog2 = s.minLog2Luminance;
    histogram_.maxLog2 = s.maxLog2Luminance;
    histogram_.counts.assign(data.begin(), data.begin() + bins);
    histogram_.offsets.assign(data.begin() + kMaxBins, data.begin() + kMaxBins + bins);
    const RenderCamera& c = world.camera;
    const float before = valid_ ? ev100_ : ev100FromLog2Luminance(0.0);
    const std::optional<double> metered = meteredLog2Luminance(histogram_, c.meteringLow, c.meteringHigh);
    float target;
    if (metered) {
        target = ev100FromLog2Luminance(*metered);
    } else {
        // Nothing lit in view: keep the exposure, or when priming look 16 EV darker (brighter exposure).
        const float shadedEv100 = std::log2(1.0f / (1.2f * slot.shadedExposure)) + c.exposureCompensation;
        target = prime ? shadedEv100 - 16.0f : before;
    }
    target = std::clamp(target, s.minEv100, s.maxEv100);
    ev100_ = prime || !valid_ ? target : adaptEv100(ev100_, target, world.deltaSeconds, c.adaptationToBright, c.adaptationToDark);
    valid_ = true;
    return ev100_ - before;
}

}  // namespace facet::render
