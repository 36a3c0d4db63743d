#pragma once
// File IO that reports errors by value. Saves are atomic: the bytes go to a temporary file beside the target,
// are flushed, then renamed over it, so a failed or interrupted save never corrupts the old file.
#include <filesystem>
#include <string>
#include <string_view>

#include <facet/core/Error.hpp>

namespace facet::core {

// Reads a whole file. Fails with the path and the OS reason; refuses files over `maxBytes`.
Expected<std::string> readFile(const std::filesystem::path& path, std::size_t maxBytes = std::size_t(1) << 31);

// The path's extension in lower case ("Model.GLB" -> ".glb"): formats are chosen by extension in any case.
std::string lowerExtension(const std::filesystem::path& path);

// Writes `bytes` to `path` atomically (temporary + fsync + rename).
Expected<void> writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace facet::core
