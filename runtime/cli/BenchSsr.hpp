#pragma once
// `facet bench ssr`: screen-space reflections' cost against their error: GPU time of the reflection passes for
// max steps, pyramid levels and roughness cutoffs, with the error against the reference tracer's one-bounce specular.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchSsr(const std::vector<std::string>& args);

}  // namespace facet::cli
