#include <mutex>

#include <facet/ecs/Reflection.hpp>

namespace facet::ecs {

void registerEngineComponents();  // EngineComponents.cpp

namespace {
std::vector<ComponentInfo>& table() {
    static std::vector<ComponentInfo> t;
    return t;
}
bool gRegisteringEngine = false;
void ensureEngineComponents() {
    static std::once_flag once;
    if (gRegisteringEngine) return;  // reflect<>() calls from inside registerEngineComponents itself
    std::call_once(once, [] {
        gRegisteringEngine = true;
        registerEngineComponents();
        gRegisteringEngine = false;
    });
}
}  // namespace

namespace detail {
ComponentInfo& addReflected(ComponentInfo info) {
    ensureEngineComponents();
    auto& t = table();
    for (auto& existing : t)
        if (existing.id == info.id) return existing = std::move(info);
    t.push_back(std::move(info));
    return t.back();
}
}  // namespace detail

const std::vector<ComponentInfo>& reflectedComponents() {
    ensureEngineComponents();
    return table();
}

const ComponentInfo* findReflected(std::string_view name) {
    for (const auto& c : reflectedComponents())
        if (c.name == name) return &c;
    return nullptr;
}

const ComponentInfo* findReflected(ComponentId id) {
    for (const auto& c : reflectedComponents())
        if (c.id == id) return &c;
    return nullptr;
}

}  // namespace facet::ecs
