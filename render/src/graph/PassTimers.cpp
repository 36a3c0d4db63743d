#include <algorithm>

#include <facet/render/internal/graph/PassTimers.hpp>

namespace facet::render::graph {

void PassTimers::begin(const std::string& pass) {
    if (!enabled_) return;
    Ring& ring = rings_[pass];
    Slot& slot = ring.slots[ring.next];
    if (slot.pending) {
        // All three in flight: this pass outran the GPU by three frames; drop the oldest result rather than stall.
        order_.erase(std::remove_if(order_.begin(), order_.end(), [&](const auto& p) { return p.second == &slot; }), order_.end());
    }
    if (!slot.query) slot.query = gl::TimerQuery::create();
    ring.next = (ring.next + 1) % ring.slots.size();
    slot.frame = frame_;
    slot.pending = true;
    slot.query.begin();
    current_ = &slot;
    order_.emplace_back(pass, &slot);
}

void PassTimers::end() {
    if (current_) current_->query.end();
    current_ = nullptr;
}

std::vector<PassTiming> PassTimers::collect(bool wait) {
    std::vector<PassTiming> out;
    std::vector<std::pair<std::string, Slot*>> still;
    for (auto& [name, slot] : order_) {
        if (!wait && !slot->query.resultAvailable()) {
            still.emplace_back(name, slot);
            continue;
        }
        slot->pending = false;
        Ring& ring = rings_[name];
        const double ms = slot->query.milliseconds();
        if (!ring.droppedFirst) {
            ring.droppedFirst = true;
            continue;
        }
        out.push_back({name, ms, slot->frame});
    }
    order_ = std::move(still);
    return out;
}

}  // namespace facet::render::graph
