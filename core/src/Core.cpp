// Small definitions shared by all of facet::core: error formatting, embedded file lookup, assertions, finiteness.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <facet/core/Assert.hpp>
#include <facet/core/EmbeddedFile.hpp>
#include <facet/core/Error.hpp>
#include <facet/core/Math.hpp>

namespace facet::core {

std::string Error::toString() const {
    std::string out;
    if (!file.empty()) out += file + ": ";
    if (!field.empty()) out += field + ": ";
    out += message;
    return out;
}

const EmbeddedFile* findEmbedded(std::span<const EmbeddedFile> files, std::string_view name) {
    for (const EmbeddedFile& f : files)
        if (f.name == name) return &f;
    return nullptr;
}

void assertionFailed(const char* expression, const char* file, int line) {
    std::fprintf(stderr, "facet: assertion failed: %s (%s:%d)\n", expression, file, line);
    std::fflush(stderr);
    std::abort();
}

}  // namespace facet::core

namespace facet {

bool isFinite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool isFinite(const vec4& v) { return isFinite(vec3(v)) && std::isfinite(v.w); }
bool isFinite(const quat& q) { return isFinite(vec4(q.x, q.y, q.z, q.w)); }
bool isFinite(const mat4& m) {
    for (int c = 0; c < 4; ++c)
        if (!isFinite(m[c])) return false;
    return true;
}

}  // namespace facet
