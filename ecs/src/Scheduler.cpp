#include <algorithm>

#include <facet/ecs/Scheduler.hpp>

namespace facet::ecs {

Scheduler::SystemBuilder Scheduler::add(std::string name, Run run) {
    systems_.push_back({std::move(name), std::move(run), {}, {}, false});
    stageCache_.clear();
    return SystemBuilder(systems_.back());
}

bool Scheduler::conflicts(std::size_t a, std::size_t b) const {
    const SystemDescription& x = systems_[a];
    const SystemDescription& y = systems_[b];
    return x.exclusive || y.exclusive || x.writes.intersects(y.writes) || x.writes.intersects(y.reads) ||
           y.writes.intersects(x.reads);
}

const std::vector<std::vector<std::size_t>>& Scheduler::computeStages() const {
    if (!stageCache_.empty() || systems_.empty()) return stageCache_;
    std::vector<std::size_t> stageOf(systems_.size(), 0);
    for (std::size_t i = 0; i < systems_.size(); ++i) {
        std::size_t stage = 0;
        for (std::size_t j = 0; j < i; ++j)
            if (conflicts(i, j)) stage = std::max(stage, stageOf[j] + 1);
        stageOf[i] = stage;
        if (stageCache_.size() <= stage) stageCache_.resize(stage + 1);
        stageCache_[stage].push_back(i);
    }
    return stageCache_;
}

std::vector<std::vector<std::string>> Scheduler::stages() const {
    std::vector<std::vector<std::string>> out;
    for (const auto& stage : computeStages()) {
        out.emplace_back();
        for (std::size_t i : stage) out.back().push_back(systems_[i].name);
    }
    return out;
}

void Scheduler::run(Registry& registry, core::JobSystem& jobs) {
    for (const auto& stage : computeStages()) {
        if (stage.size() == 1) {
            systems_[stage.front()].run(registry);
            continue;
        }
        std::vector<std::function<void()>> tasks;
        tasks.reserve(stage.size());
        for (std::size_t i : stage) tasks.emplace_back([&, i] { systems_[i].run(registry); });
        jobs.run(tasks);
    }
}

}  // namespace facet::ecs
