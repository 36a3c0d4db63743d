#pragma once
// `facet bench draws`: draw submission against entity count. CPU ms per frame of the renderer and of the passes
// that draw meshes, extraction, GPU ms, the batch count, and the cost per entity.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchDraws(const std::vector<std::string>& args);

}  // namespace facet::cli
