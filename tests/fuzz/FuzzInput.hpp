#pragma once
// Shared by the fuzz targets: the importers read files, so each input is written to one scratch file per
// process (in $TMPDIR, /dev/shm when it exists: memory, not disk) with the extension the reader dispatches on.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace facet::fuzz {

// Writes `data` to this process's scratch file `<dir>/facet-fuzz-<pid>/input<extension>` and returns its path.
std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, const std::string& extension);

}  // namespace facet::fuzz
