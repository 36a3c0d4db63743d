#pragma once
// `facet bench dof`: depth of field's cost against its error: GPU time of the gather for sample counts and
// largest blur radii, with the mean error against the reference tracer's thin lens on edge scenes.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchDof(const std::vector<std::string>& args);

}  // namespace facet::cli
