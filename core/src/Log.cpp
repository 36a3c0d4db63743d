// Logging: one global sink guarded by a mutex (logging is rare and never on a hot path).
#include <cstdio>
#include <mutex>

#include <facet/core/Log.hpp>

namespace facet::core {
namespace {
std::mutex gMutex;
LogSink gSink;
LogLevel gMinLevel = LogLevel::Info;

const char* levelName(LogLevel level) {
    switch (level) {
        case LogLevel::Debug: return "debug";
        case LogLevel::Info: return "info";
        case LogLevel::Warning: return "warning";
        case LogLevel::Error: return "error";
    }
    return "?";
}
}  // namespace

void setLogSink(LogSink sink) {
    std::lock_guard lock(gMutex);
    gSink = std::move(sink);
}

void setMinLogLevel(LogLevel level) {
    std::lock_guard lock(gMutex);
    gMinLevel = level;
}

void log(LogLevel level, std::string_view message) {
    std::lock_guard lock(gMutex);
    if (level < gMinLevel) return;
    if (gSink) {
        gSink(level, message);
        return;
    }
    std::fprintf(stderr, "facet %s: %.*s\n", levelName(level), static_cast<int>(message.size()), message.data());
}

}  // namespace facet::core
