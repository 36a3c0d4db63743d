#pragma once
// The headless GL context the bench commands run in; prints the reason and returns null when it cannot be made.
#include <cstdio>
#include <memory>

#include <facet/runtime/GlContext.hpp>

namespace facet::cli {

inline std::unique_ptr<runtime::GlContext> headlessContextOrReport() {
    runtime::ContextOptions options;
    options.kind = runtime::ContextKind::Headless;
    auto context = runtime::createGlContext(options);
    if (!context) {
        std::fprintf(stderr, "facet: error: %s\n", context.error().toString().c_str());
        return nullptr;
    }
    return std::move(*context);
}

}  // namespace facet::cli
