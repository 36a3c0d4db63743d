#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <facet/content/Image.hpp>

#include "OptionTable.hpp"

namespace facet::cli {

OptionTable& OptionTable::flag(std::initializer_list<std::string_view> names, std::function<void()> set) {
    options_.push_back({std::vector<std::string>(names.begin(), names.end()), false, std::move(set), {}});
    return *this;
}

OptionTable& OptionTable::value(std::initializer_list<std::string_view> names, Apply apply) {
    options_.push_back({std::vector<std::string>(names.begin(), names.end()), true, {}, std::move(apply)});
    return *this;
}

OptionTable& OptionTable::positional(std::string what, std::size_t max, Apply apply) {
    positionalName_ = std::move(what);
    maxPositional_ = max;
    positional_ = std::move(apply);
    return *this;
}

const OptionTable::Option* OptionTable::find(std::string_view name) const {
    for (const Option& o : options_)
        for (const std::string& n : o.names)
            if (n == name) return &o;
    return nullptr;
}

core::Expected<bool> OptionTable::parse(std::span<const std::string> args) const {
    for (const std::string& a : args)
        if (a == "-h" || a == "--help") return true;
    std::size_t positionals = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto named = [&](core::Expected<void> r, const std::string& field) -> core::Expected<void> {
            if (!r && r.error().field.empty()) r.error().field = field;
            return r;
        };
        if (a.size() > 1 && a[0] == '-') {
            const Option* o = find(a);
            if (!o) return core::fail("", a, "unknown option");
            if (!o->takesValue) {
                o->set();
                continue;
            }
            if (i + 1 >= args.size()) return core::fail("", a, "needs a value");
            if (auto r = named(o->apply(args[++i]), a); !r) return std::unexpected(r.error());
        } else {
            if (++positionals > maxPositional_)
                return core::fail("", a, maxPositional_ ? "unexpected argument: only " + std::to_string(maxPositional_) + " " + positionalName_ + " may be given"
                                                        : "unexpected argument");
            if (auto r = named(positional_(a), positionalName_); !r) return std::unexpected(r.error());
        }
    }
    return false;
}

std::optional<int> OptionTable::run(std::span<const std::string> args) const {
    auto parsed = parse(args);
    if (!parsed) return report(parsed.error());
    if (*parsed) {
        std::fputs(usage_, stdout);
        return 0;
    }
    return std::nullopt;
}

int OptionTable::report(const core::Error& error) const { return reportUsageError(error, command_); }

void printError(const core::Error& error) { std::fprintf(stderr, "facet: error: %s\n", error.toString().c_str()); }

int reportUsageError(const core::Error& error, std::string_view command) {
    std::fprintf(stderr, "facet: error: %s (see facet %.*s --help)\n", error.toString().c_str(), int(command.size()), command.data());
    return 2;
}

core::Expected<int> integerIn(const std::string& text, long lo, long hi) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE) return core::fail("", "", "expected an integer, got '" + text + "'");
    if (v < lo || v > hi) return core::fail("", "", std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return int(v);
}

core::Expected<float> finiteNumber(const std::string& text, float lo, float hi) {
    char* end = nullptr;
    const float v = std::strtof(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) return core::fail("", "", "expected a finite number, got '" + text + "'");
    if (v < lo || v > hi) {
        std::ostringstream range;
        range << "[" << lo << ", " << hi << "]";
        return core::fail("", "", text + " is outside " + range.str());
    }
    return v;
}

core::Expected<std::pair<int, int>> imageSize(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) return core::fail("", "", "expected WIDTHxHEIGHT, got '" + text + "'");
    auto w = integerIn(text.substr(0, x), 1, content::kMaxImageDimension);
    if (!w) return std::unexpected(w.error());
    auto h = integerIn(text.substr(x + 1), 1, content::kMaxImageDimension);
    if (!h) return std::unexpected(h.error());
    return std::pair<int, int>{*w, *h};
}

core::Expected<std::vector<int>> integerList(const std::string& text, long lo, long hi) {
    std::vector<int> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        auto v = integerIn(item, lo, hi);
        if (!v) return std::unexpected(v.error());
        out.push_back(*v);
    }
    if (out.empty()) return core::fail("", "", "expected a comma-separated list of integers, got '" + text + "'");
    return out;
}

core::Expected<render::RenderPath> renderPath(const std::string& text) {
    return oneOf<render::RenderPath>(text, {{"forward", render::RenderPath::Forward},
                                            {"forward_plus", render::RenderPath::ForwardPlus},
                                            {"deferred", render::RenderPath::Deferred}});
}

core::Expected<std::vector<render::RenderPath>> renderPaths(const std::string& text) {
    std::vector<render::RenderPath> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        auto p = renderPath(item);
        if (!p) return std::unexpected(p.error());
        out.push_back(*p);
    }
    if (out.empty()) return core::fail("", "", "expected a comma-separated list of paths, got '" + text + "'");
    return out;
}

}  // namespace facet::cli
