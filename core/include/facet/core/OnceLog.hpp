#pragma once
// Reports each cause once. A frame loop meets the same broken input every frame (a scene without a camera, an
// entity with a NaN transform); it warns when the cause first appears, not 60 times a second. Whoever owns the
// loop owns the OnceLog and resets it when the input changes (a new scene).
#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_set>

#include <facet/core/Log.hpp>

namespace facet::core {

class OnceLog {
public:
    // Logs `message` at `level` the first time `cause` is seen; returns whether it logged.
    bool log(std::string_view cause, LogLevel level, std::string_view message) {
        if (!seen_.emplace(cause).second) return false;
        core::log(level, message);
        return true;
    }
    bool warn(std::string_view cause, std::string_view message) { return log(cause, LogLevel::Warning, message); }
    void reset() { seen_.clear(); }
    std::size_t causes() const { return seen_.size(); }

private:
    std::unordered_set<std::string> seen_;
};

// Logs through `once` when there is one, else every time (callers that run once, e.g. a single extraction).
inline void warnOnce(OnceLog* once, std::string_view cause, std::string_view message) {
    if (once) once->warn(cause, message);
    else logWarning(message);
}

}  // namespace facet::core
