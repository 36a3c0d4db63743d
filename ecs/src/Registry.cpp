// Entity slot allocation with a free list; versions bump on destroy so stale ids are detected.
#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

Entity Registry::create() {
    ++aliveCount_;
    if (!freeList_.empty()) {
        const std::uint32_t index = freeList_.back();
        freeList_.pop_back();
        alive_[index] = 1;
        return Entity{index, versions_[index]};
    }
    const auto index = static_cast<std::uint32_t>(versions_.size());
    versions_.push_back(0);
    alive_.push_back(1);
    return Entity{index, 0};
}

bool Registry::destroy(Entity e) {
    if (!valid(e)) return false;
    for (auto& s : storages_)
        if (s) s->remove(e);
    alive_[e.index] = 0;
    ++versions_[e.index];
    freeList_.push_back(e.index);
    --aliveCount_;
    return true;
}

void Registry::clear() {
    storages_.clear();
    for (std::uint32_t i = 0; i < versions_.size(); ++i) {
        if (alive_[i]) {
            alive_[i] = 0;
            ++versions_[i];
            freeList_.push_back(i);
        }
    }
    aliveCount_ = 0;
}

}  // namespace facet::ecs
