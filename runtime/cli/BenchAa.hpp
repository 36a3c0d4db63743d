#pragma once
// `facet bench aa`: anti-aliasing's error against a 16x supersampled render of the same frame, at rest over the
// frames and in motion, with its GPU time, for none, FXAA and TAA settings.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchAa(const std::vector<std::string>& args);

}  // namespace facet::cli
