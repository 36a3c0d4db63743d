#pragma once
// `facet bench lights`: many small lights over a field of objects, every render path, GPU time per frame and
// light evaluations per pixel against the exact count.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchLights(const std::vector<std::string>& args);

}  // namespace facet::cli
