// Fuzz targets: the input map and the input script readers (runtime/src/input/), which games load from files
// players edit. A failed parse names the file; a parsed map or script is then used (every action and axis read,
// every event played into an Input), so what the parser accepts is also safe to use.
#include <cmath>
#include <cstdlib>
#include <string>

#include <facet/runtime/Input.hpp>
#include <facet/runtime/InputScript.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    facet::runtime::Input input;
#if defined(FACET_FUZZ_INPUT_SCRIPT)
    auto script = facet::runtime::parseInputScript(text, "fuzz.json");
    if (!script) {
        if (script.error().file != "fuzz.json") std::abort();
        return 0;
    }
    facet::runtime::InputScriptPlayer player(*script);
    for (double t = 0.0; t < 4.0; t += 0.25) {
        input.beginFrame();
        player.playUntil(t, input);
    }
    player.playUntil(1e300, input);
#else
    auto map = facet::runtime::parseInputMap(text, "fuzz.json");
    if (!map) {
        if (map.error().file != "fuzz.json") std::abort();
        return 0;
    }
    input.setMap(*map);
    input.apply(facet::runtime::InputEvent::press(facet::runtime::control(facet::runtime::Key::Space)));
    for (std::size_t i = 0; i < map->actions.size(); ++i) (void)input.actionPressed(i);
    for (std::size_t i = 0; i < map->axes.size(); ++i)
        if (!std::isfinite(input.axis(i)) || std::abs(input.axis(i)) > 1.0f) std::abort();
#endif
    return 0;
}
