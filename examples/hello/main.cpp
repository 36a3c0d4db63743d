// hello: the smallest Facet game. A Spin component (described once, by reflection, so the scene file and the
// editor know it), a fixed-step system that turns every spinning entity, and an action that reverses them.
//
//   hello SCENE [--headless] [--frames N]
#include <cstdio>
#include <cstdlib>
#include <string>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Reflection.hpp>
#include <facet/runtime/App.hpp>

using namespace facet;

struct Spin {
    float speed = 1.0f;  // rad/s around +Y
};

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: hello SCENE [--headless] [--frames N]\n");
        return 2;
    }
    runtime::AppSettings settings;
    settings.scene = argv[1];
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--headless") settings.context.kind = runtime::ContextKind::Headless;
        if (a == "--frames" && i + 1 < argc) settings.frames = std::atoi(argv[++i]);
    }

    // Describe the component before the scene loads: the scene file names it.
    ecs::reflect<Spin>("Spin", "Turns the entity around +Y").field("speed", &Spin::speed, {.unit = "rad/s"});

    auto app = runtime::App::create(settings);
    if (!app) {
        std::fprintf(stderr, "hello: %s\n", app.error().toString().c_str());
        return 1;
    }
    // An action needs no input map for a single key: read the key itself.
    (*app)->engine().addFixedSystem("spin", [](ecs::Registry& r, double dt) {
        const auto& input = r.context<runtime::Input>();
        if (input.pressed(runtime::Key::Escape)) r.context<runtime::AppControl>().quit(0);
        r.each<Spin, ecs::Transform>([&](ecs::Entity e, Spin& spin, ecs::Transform& t) {
            if (input.pressed(runtime::Key::Space)) spin.speed = -spin.speed;
            t.rotation = glm::angleAxis(spin.speed * float(dt), vec3(0, 1, 0)) * t.rotation;
            r.markChanged<ecs::Transform>(e);  // so the world transform follows
        });
    });
    auto ran = (*app)->run();
    if (!ran) {
        std::fprintf(stderr, "hello: %s\n", ran.error().toString().c_str());
        return 1;
    }
    std::printf("hello: %llu frames\n", static_cast<unsigned long long>((*app)->frameCount()));
    return *ran;
}
