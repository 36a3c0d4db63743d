#pragma once
// Scheduler: systems declare the components they read and write; systems whose access does not conflict run in
// parallel on a JobSystem, conflicting ones run in registration order.
//
// Two systems conflict when one writes a component the other reads or writes, or when either is `exclusive`
// (it makes structural changes, or touches the registry in undeclared ways). Each system goes into stage
// 1 + (the latest stage of an earlier system it conflicts with), or stage 0: the result is deterministic, keeps
// every conflicting pair in registration order, and packs independent systems together. Stages run one after
// another; the systems of a stage run concurrently. Systems must not make structural changes unless exclusive
// (queries assert it); non-exclusive systems record them in a CommandBuffer instead.
#include <functional>
#include <string>
#include <vector>

#include <facet/core/JobSystem.hpp>
#include <facet/ecs/ComponentMask.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

struct SystemDescription {
    std::string name;
    std::function<void(Registry&)> run;
    ComponentMask reads, writes;
    bool exclusive = false;
};

class Scheduler {
public:
    using Run = std::function<void(Registry&)>;

    class SystemBuilder {
    public:
        template <class... Ts>
        SystemBuilder& reads() {
            (s_.reads.set(componentId<Ts>()), ...);
            return *this;
        }
        template <class... Ts>
        SystemBuilder& writes() {
            (s_.writes.set(componentId<Ts>()), ...);
            return *this;
        }
        SystemBuilder& exclusive() {
            s_.exclusive = true;
            return *this;
        }

    private:
        friend class Scheduler;
        explicit SystemBuilder(SystemDescription& s) : s_(s) {}
        SystemDescription& s_;
    };

    // The builder is valid until the next add().
    SystemBuilder add(std::string name, Run run);
    // Runs every system once, stage by stage.
    void run(Registry& registry, core::JobSystem& jobs);

    // The stages as lists of system names (for tests and statistics).
    std::vector<std::vector<std::string>> stages() const;
    bool conflicts(std::size_t a, std::size_t b) const;
    std::size_t size() const { return systems_.size(); }

private:
    const std::vector<std::vector<std::size_t>>& computeStages() const;

    std::vector<SystemDescription> systems_;
    mutable std::vector<std::vector<std::size_t>> stageCache_;
};

}  // namespace facet::ecs
