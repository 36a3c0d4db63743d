#pragma once
// GL timer queries per pass name, in a ring of three per pass so that reading a result never waits for a frame
// still in flight (Pipelined), or read back at the end of the frame when a caller wants this frame's numbers now
// (Blocking: the CLI, benchmarks and tests). llvmpipe reports garbage for the first frame a context runs, so
// the first result of each pass is dropped.
#include <array>
#include <map>
#include <string>
#include <vector>

#include <facet/render/gl/Gl.hpp>

namespace facet::render::graph {

struct PassTiming {
    std::string name;
    double gpuMs = 0.0;
    std::uint64_t frame = 0;  // the frame the measurement belongs to
};

class PassTimers {
public:
    void beginFrame(std::uint64_t frame) { frame_ = frame; }
    void setEnabled(bool enabled) { enabled_ = enabled; }
    void begin(const std::string& pass);
    void end();
    // Results that are available (waits for them when `wait`), oldest first; each is returned once.
    std::vector<PassTiming> collect(bool wait);

private:
    struct Slot {
        gl::TimerQuery query;
        std::uint64_t frame = 0;
        bool pending = false;
    };
    struct Ring {
        std::array<Slot, 3> slots;
        std::size_t next = 0;
        bool droppedFirst = false;
    };
    std::map<std::string, Ring> rings_;
    std::vector<std::pair<std::string, Slot*>> order_;  // pending slots in issue order
    Slot* current_ = nullptr;
    bool enabled_ = true;
    std::uint64_t frame_ = 0;
};

}  // namespace facet::render::graph
