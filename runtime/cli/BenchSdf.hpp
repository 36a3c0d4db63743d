#pragma once
// `facet bench sdf`: sphere tracing cost against error on the cages scene: GPU time of the SDF passes for max
// step counts, hit epsilons and over-relaxation, with the mean hit-distance and image error against a
// converged reference, and the node interpreter against generated GLSL.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchSdf(const std::vector<std::string>& args);

}  // namespace facet::cli
