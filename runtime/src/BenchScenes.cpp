#include <cmath>
#include <random>

#include <facet/ecs/Components.hpp>
#include <facet/runtime/BenchScenes.hpp>

namespace facet::runtime {

void buildLightField(Engine& engine, int lights, std::uint32_t seed) {
    auto& r = engine.registry();
    r.create(ecs::Name{"Camera"}, ecs::Transform{vec3(0, 6, 14), glm::angleAxis(-0.45f, vec3(1, 0, 0))},
             ecs::Camera{0.9f, 0.1f, 2.0f, 1.0f / 60.0f, 100.0f});
    ecs::Material ground;
    ground.metallic = 0.0f;
    ground.roughness = 0.6f;
    r.create(ecs::Name{"Ground"}, ecs::Transform{vec3(0), quat(1, 0, 0, 0), vec3(40, 1, 40)},
             ecs::MeshRenderer{*engine.assets().loadMesh("builtin:plane", {})}, ground);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    ecs::Material box = ground;
    box.roughness = 0.3f;
    for (int i = 0; i < 40; ++i)
        r.create(ecs::Transform{vec3(u(rng) * 12, 0.5f, u(rng) * 12 - 2)}, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:cube", {})}, box);
    const float rangeScale = std::sqrt(1024.0f / float(std::max(lights, 1)));
    for (int i = 0; i < lights; ++i) {
        ecs::Light l;
        l.type = i % 3 == 0 ? ecs::LightType::Spot : ecs::LightType::Point;
        l.color = vec3(0.5f + 0.5f * u(rng), 0.5f + 0.5f * u(rng), 0.5f + 0.5f * u(rng));
        l.range = (1.5f + u(rng)) * rangeScale;
        l.intensity = (2.0f + 2.0f * u(rng)) * rangeScale * rangeScale;  // same illuminance at the same fraction of range
        l.outerConeAngle = 0.6f;
        r.create(ecs::Transform{vec3(u(rng) * 14, 0.6f + 0.5f * u(rng), u(rng) * 14 - 2), glm::angleAxis(-1.3f, vec3(1, 0, 0))}, l);
    }
}

}  // namespace facet::runtime
