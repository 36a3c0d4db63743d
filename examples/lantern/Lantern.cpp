// Lantern's components and systems (Lantern.hpp says what the game is).
#include <algorithm>
#include <cmath>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Reflection.hpp>
#include <facet/runtime/App.hpp>
#include <facet/runtime/Input.hpp>

#include "Lantern.hpp"

namespace lantern {
namespace {

using namespace facet;

// The lantern's colour warms to white as gems are collected: from a dim amber to a bright, cool white.
constexpr vec3 kLanternEmpty{1.0f, 0.45f, 0.15f};
constexpr vec3 kLanternFull{0.85f, 0.95f, 1.0f};
constexpr vec3 kGateClosed{1.0f, 0.12f, 0.08f};
constexpr vec3 kGateOpen{0.15f, 1.0f, 0.3f};

// The Light on the entity or, failing that, on its first child that has one.
ecs::Light* lightOf(ecs::Registry& r, ecs::Entity e) {
    if (auto* l = r.tryGet<ecs::Light>(e)) return l;
    for (ecs::Entity c : ecs::childrenOf(r, e))
        if (auto* l = r.tryGet<ecs::Light>(c)) return l;
    return nullptr;
}

void movePlayer(ecs::Registry& r, double dt) {
    const auto& in = r.context<runtime::Input>();
    vec2 stick(in.axis("moveX"), in.axis("moveZ"));
    if (glm::length(stick) > 1.0f) stick = glm::normalize(stick);  // diagonals are no faster
    r.each<Player, ecs::Transform>([&](ecs::Entity e, Player& p, ecs::Transform& t) {
        t.translation.x = std::clamp(t.translation.x + stick.x * p.speed * float(dt), -p.arenaHalfSize, p.arenaHalfSize);
        t.translation.z = std::clamp(t.translation.z + stick.y * p.speed * float(dt), -p.arenaHalfSize, p.arenaHalfSize);
        r.markChanged<ecs::Transform>(e);
        // Each press flashes the lantern once, however many fixed steps the frame runs (Input.hpp).
        if (in.actionPressed("pulse")) {
            ++p.pulses;
            p.flash = 0.3f;
        }
        p.flash = std::max(0.0f, p.flash - float(dt));
    });
}

void collectGems(ecs::Registry& r, double) {
    r.each<Player, ecs::Transform>([&](ecs::Entity, Player& p, const ecs::Transform& pt) {
        r.each<Gem, ecs::Transform>([&](ecs::Entity gem, Gem& g, ecs::Transform& gt) {
            if (g.taken || glm::distance(pt.translation, gt.translation) > g.radius) return;
            g.taken = true;
            ++p.gems;
            gt.scale = vec3(0.0f);  // gone from view
            r.markChanged<ecs::Transform>(gem);
            if (ecs::Light* l = lightOf(r, gem)) l->intensity = 0.0f;
        });
    });
}

void reactLights(ecs::Registry& r, double) {
    const Outcome& outcome = r.context<Outcome>();
    r.each<Player>([&](ecs::Entity e, const Player& p) {
        const float share = outcome.gemsTotal > 0 ? float(p.gems) / float(outcome.gemsTotal) : 1.0f;
        if (ecs::Light* l = lightOf(r, e)) {
            l->color = glm::mix(kLanternEmpty, kLanternFull, share);
            l->intensity = (4.0f + 16.0f * share) * (p.flash > 0.0f ? 3.0f : 1.0f);  // candela
        }
        if (auto* m = r.tryGet<ecs::Material>(e)) m->emissive = glm::mix(kLanternEmpty, kLanternFull, share);
    });
    int taken = 0;
    r.each<Gem>([&](ecs::Entity, const Gem& g) { taken += g.taken ? 1 : 0; });
    r.each<Gate>([&](ecs::Entity e, Gate& gate) {
        gate.open = taken == outcome.gemsTotal;
        const vec3 colour = gate.open ? kGateOpen : kGateClosed;
        if (ecs::Light* l = lightOf(r, e)) l->color = colour;
        if (auto* m = r.tryGet<ecs::Material>(e)) m->emissive = colour;
    });
}

void checkWin(ecs::Registry& r, double) {
    Outcome& outcome = r.context<Outcome>();
    if (outcome.won) return;
    r.each<Player, ecs::Transform>([&](ecs::Entity, const Player&, const ecs::Transform& pt) {
        r.each<Gate, ecs::Transform>([&](ecs::Entity, const Gate& gate, const ecs::Transform& gt) {
            const vec2 d(pt.translation.x - gt.translation.x, pt.translation.z - gt.translation.z);
            if (gate.open && glm::length(d) <= gate.radius) {
                outcome.won = true;
                outcome.wonAt = r.context<runtime::Time>().elapsed;
                r.context<runtime::AppControl>().quit(0);
            }
        });
    });
}

void spinGems(ecs::Registry& r, double dt) {
    r.each<Gem, ecs::Transform>([&](ecs::Entity e, const Gem& g, ecs::Transform& t) {
        t.rotation = glm::normalize(glm::angleAxis(g.spin * float(dt), vec3(0, 1, 0)) * t.rotation);
        r.markChanged<ecs::Transform>(e);
    });
}

}  // namespace

void registerComponents() {
    ecs::reflect<Player>("Player", "Lantern: the orb the player steers")
        .field("speed", &Player::speed, {.min = 0.0f, .max = 50.0f, .unit = "m/s"})
        .field("arenaHalfSize", &Player::arenaHalfSize, {.min = 0.0f, .max = 1000.0f, .unit = "m"});
    ecs::reflect<Gem>("Gem", "Lantern: a collectible; its light goes out when taken")
        .field("radius", &Gem::radius, {.min = 0.0f, .max = 10.0f, .unit = "m"})
        .field("spin", &Gem::spin, {.min = -20.0f, .max = 20.0f, .unit = "rad/s"});
    ecs::reflect<Gate>("Gate", "Lantern: the goal; opens when every gem is taken")
        .field("radius", &Gate::radius, {.min = 0.0f, .max = 10.0f, .unit = "m"});
}

void addSystems(facet::runtime::Engine& engine) {
    engine.addFixedSystem("lantern.move", movePlayer);
    engine.addFixedSystem("lantern.collect", collectGems);
    engine.addFixedSystem("lantern.lights", reactLights);
    engine.addFixedSystem("lantern.win", checkWin);
    engine.addFrameSystem("lantern.spin", spinGems);
}

void startLevel(facet::ecs::Registry& r) {
    Outcome& outcome = r.context<Outcome>();
    outcome = Outcome{};
    r.each<Gem>([&](facet::ecs::Entity, const Gem&) { ++outcome.gemsTotal; });
}

}  // namespace lantern
