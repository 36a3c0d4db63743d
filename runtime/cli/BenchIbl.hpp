#pragma once
// `facet bench ibl`: the specular prefilter's GPU time against its error, per sample count, with and without
// filtered importance sampling.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchIbl(const std::vector<std::string>& args);

}  // namespace facet::cli
