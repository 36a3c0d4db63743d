#pragma once
// Minimal levelled logging to stderr. A sink can be installed (tests capture messages; the editor shows them).
#include <functional>
#include <string_view>

namespace facet::core {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = std::function<void(LogLevel, std::string_view)>;

void setLogSink(LogSink sink);  // nullptr restores the default stderr sink
void setMinLogLevel(LogLevel level);
void log(LogLevel level, std::string_view message);

inline void logDebug(std::string_view m) { log(LogLevel::Debug, m); }
inline void logInfo(std::string_view m) { log(LogLevel::Info, m); }
inline void logWarning(std::string_view m) { log(LogLevel::Warning, m); }
inline void logError(std::string_view m) { log(LogLevel::Error, m); }

}  // namespace facet::core
