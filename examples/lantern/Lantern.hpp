#pragma once
// Lantern, Facet's sample game: steer a glowing orb around a night-time courtyard, collect every gem (each
// one's light goes out as you take it, and your lantern brightens), then reach the gate, which turns from red
// to green once it opens. Built only on Facet's public headers and its CMake package.
//
// The game's components are registered by reflection (registerComponents), so the scene file
// (data/level.json) holds them like the engine's own and the editor edits them; its systems run in the fixed
// step and read named actions and axes from data/controls.json.
#include <facet/ecs/Registry.hpp>
#include <facet/runtime/Engine.hpp>

namespace lantern {

// The player's orb: moved by the "moveX"/"moveZ" axes at up to `speed`, inside the courtyard.
struct Player {
    float speed = 4.0f;        // m/s
    float arenaHalfSize = 4.0f;  // m: the orb stays within +-this on X and Z
    int gems = 0;              // collected so far
    int pulses = 0;            // "pulse" presses seen (each flashes the lantern)
    float flash = 0.0f;        // seconds of flash left
};

// A gem: taken when the orb comes within `radius`; its Light and glow go out.
struct Gem {
    float radius = 0.6f;  // m
    float spin = 1.5f;    // rad/s, around +Y
    bool taken = false;
};

// The gate: opens (red to green) when every gem is taken; reaching it open wins.
struct Gate {
    float radius = 0.8f;  // m
    bool open = false;
};

// The run's outcome, a registry resource (registry.context<Outcome>()).
struct Outcome {
    bool won = false;
    double wonAt = 0.0;  // simulated seconds
    int gemsTotal = 0;
};

// Registers Player, Gem and Gate for the scene format and the editor; call before loading a level.
void registerComponents();
// Adds the game's systems to the engine (all fixed-step but the gems' spin).
void addSystems(facet::runtime::Engine& engine);
// Counts the level's gems and resets the outcome (after every level load).
void startLevel(facet::ecs::Registry& registry);

}  // namespace lantern
