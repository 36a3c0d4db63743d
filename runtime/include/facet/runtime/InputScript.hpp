#pragma once
// Scripted input: timestamped events that the App plays into Input instead of (or on top of) a window's, so a
// game runs headless and deterministically, frame by frame, in a test.
//
//   { "events": [ { "time": 0.50, "press": "Right" },
//                 { "time": 1.25, "release": "Right" },
//                 { "time": 1.50, "tap": "Space" },              press and release in the same frame
//                 { "time": 1.60, "mouse": [320, 180] },          cursor position, pixels from top-left
//                 { "time": 1.70, "wheel": [0, -1] },
//                 { "time": 2.00, "gamepadAxis": "LeftX", "value": 0.8 } ],
//     "quitAt": 12.0 }
//
// Times are seconds of simulated time from the first frame, non-decreasing. With a script the App steps a fixed
// frame time (AppSettings::frameSeconds), and frame i, which covers [i dt, (i + 1) dt), receives the events whose
// time falls in it before its update. quitAt (optional) ends the run at that time.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/runtime/Input.hpp>

namespace facet::runtime {

struct InputScript {
    struct Timed {
        double time = 0.0;
        InputEvent event;
    };
    std::vector<Timed> events;
    std::optional<double> quitAt;
};

// Errors name the file and the event ("/events/3/time: times must not decrease").
core::Expected<InputScript> parseInputScript(std::string_view json, const std::string& fileName);
core::Expected<InputScript> loadInputScript(const std::string& path);

// Plays a script into an Input in time order.
class InputScriptPlayer {
public:
    explicit InputScriptPlayer(InputScript script) : script_(std::move(script)) {}
    // Applies every event with time < `until` not applied yet.
    void playUntil(double until, Input& input);
    bool finished(double now) const { return script_.quitAt && now >= *script_.quitAt; }
    const InputScript& script() const { return script_; }

private:
    InputScript script_;
    std::size_t next_ = 0;
};

}  // namespace facet::runtime
