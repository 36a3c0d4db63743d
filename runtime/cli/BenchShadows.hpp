#pragma once
// `facet bench shadows`: stencil shadow volumes on a field of about a million caster triangles: CPU silhouette
// extraction time (one thread and the job system), GPU time per shadowed light, and stencil fragments per pixel
// per light with and without the per-light scissor rectangle.
#include <string>
#include <vector>

namespace facet::cli {

int runBenchShadows(const std::vector<std::string>& args);

}  // namespace facet::cli
