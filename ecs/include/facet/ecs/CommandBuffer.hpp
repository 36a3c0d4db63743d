#pragma once
// CommandBuffer: structural changes recorded during iteration (or from worker threads, one buffer each) and
// applied later at a sync point with apply(), in recorded order. Entities created through the buffer are
// placeholders until then; commands may target them. Commands aimed at entities that are stale by the time the
// buffer is applied are skipped (and counted), never a crash.
#include <functional>
#include <vector>

#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

// An entity that the buffer will create; valid as a command target inside the same buffer.
struct PendingEntity {
    std::uint32_t slot = 0;
};

class CommandBuffer {
public:
    PendingEntity create() {
        const PendingEntity p{pendingCount_++};
        commands_.push_back([p](Registry& r, std::vector<Entity>& created) { created[p.slot] = r.create(); });
        return p;
    }
    void destroy(Entity e) {
        commands_.push_back([e, this](Registry& r, std::vector<Entity>&) { skipped_ += !r.destroy(e); });
    }
    template <class T>
    void emplace(Entity e, T value) {
        commands_.push_back([e, v = std::move(value), this](Registry& r, std::vector<Entity>&) mutable {
            if (r.valid(e))
                r.emplace<T>(e, std::move(v));
            else
                ++skipped_;
        });
    }
    template <class T>
    void emplace(PendingEntity p, T value) {
        commands_.push_back([p, v = std::move(value)](Registry& r, std::vector<Entity>& created) mutable {
            r.emplace<T>(created[p.slot], std::move(v));
        });
    }
    template <class T>
    void remove(Entity e) {
        commands_.push_back([e, this](Registry& r, std::vector<Entity>&) { skipped_ += !r.remove<T>(e) && !r.valid(e); });
    }
    // A custom structural step; `created` maps PendingEntity slots to the entities made so far.
    void run(std::function<void(Registry&, const std::vector<Entity>& created)> f) {
        commands_.push_back([f = std::move(f)](Registry& r, std::vector<Entity>& created) { f(r, created); });
    }

    // Applies every command in order and clears the buffer. Returns the entities created, by PendingEntity slot.
    std::vector<Entity> apply(Registry& r) {
        FACET_ASSERT(!r.iterating() && "apply command buffers at a sync point, not inside a query");
        std::vector<Entity> created(pendingCount_);
        for (auto& c : commands_) c(r, created);
        commands_.clear();
        pendingCount_ = 0;
        return created;
    }
    std::size_t size() const { return commands_.size(); }
    bool empty() const { return commands_.empty(); }
    // Commands skipped because their target was stale when applied (since construction).
    std::size_t skipped() const { return skipped_; }

private:
    std::vector<std::function<void(Registry&, std::vector<Entity>&)>> commands_;
    std::uint32_t pendingCount_ = 0;
    std::size_t skipped_ = 0;
};

}  // namespace facet::ecs
