#pragma once
// FACET_ASSERT: checked in Debug builds and in builds with FACET_ASSERTIONS=ON (CI); compiled out otherwise.
// A failed assertion logs the expression and location, then aborts: it marks a programming error, not bad input.

namespace facet::core {
[[noreturn]] void assertionFailed(const char* expression, const char* file, int line);
}

#if defined(FACET_ENABLE_ASSERTS)
#define FACET_ASSERT(expr) \
    ((expr) ? static_cast<void>(0) : ::facet::core::assertionFailed(#expr, __FILE__, __LINE__))
#else
#define FACET_ASSERT(expr) static_cast<void>(0)
#endif
