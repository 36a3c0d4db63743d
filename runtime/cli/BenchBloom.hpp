#pragma once
// `facet bench bloom`: bloom's cost against what it does to the frame's radiance: GPU time of the bloom passes
// per chain length, with the share of the radiance kept and how far the glare reaches.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchBloom(const std::vector<std::string>& args);

}  // namespace facet::cli
