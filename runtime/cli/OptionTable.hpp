#pragma once
// The CLI's one way of reading arguments. Each subcommand lists its options in an OptionTable (names, whether a
// value follows, what to do with it) and parse() is the only loop over arguments: unknown options, missing values,
// bad values and stray arguments all become an Error whose field is the option, and report() prints every one in
// the same form, "facet: error: OPTION: MESSAGE (see facet COMMAND --help)", returning the usage-error status 2.
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/render/Renderer.hpp>

namespace facet::cli {

class OptionTable {
public:
    // What to do with an option's value (or a bare argument); an error's message is kept, its field set to the
    // option when it has none.
    using Apply = std::function<core::Expected<void>(const std::string& value)>;

    // `usage` is printed for -h / --help.
    OptionTable(std::string command, const char* usage) : command_(std::move(command)), usage_(usage) {}
    OptionTable& flag(std::initializer_list<std::string_view> names, std::function<void()> set);
    OptionTable& value(std::initializer_list<std::string_view> names, Apply apply);
    // Arguments that do not start with '-': at most `max` of them, named `what` in errors.
    OptionTable& positional(std::string what, std::size_t max, Apply apply);

    // True when -h or --help was given (the rest is then not checked).
    core::Expected<bool> parse(std::span<const std::string> args) const;
    int report(const core::Error& error) const;
    // parse() for a command's main: nothing when the command should go on, else its exit status (0 after printing
    // the usage for --help, 2 after reporting an error).
    std::optional<int> run(std::span<const std::string> args) const;
    const std::string& command() const { return command_; }

private:
    struct Option {
        std::vector<std::string> names;
        bool takesValue = false;
        std::function<void()> set;
        Apply apply;
    };
    const Option* find(std::string_view name) const;
    std::string command_;
    const char* usage_;
    std::vector<Option> options_;
    std::string positionalName_;
    std::size_t maxPositional_ = 0;
    Apply positional_;
};

// Prints a failure (bad input, a missing file, a GL error) as the CLI reports every one: "facet: error: ...".
void printError(const core::Error& error);

// Prints `error` as the CLI's usage errors read, "facet: error: OPTION: MESSAGE (see facet COMMAND --help)";
// returns 2, the usage-error exit status.
int reportUsageError(const core::Error& error, std::string_view command);

// Value parsers: each fails with a message only (parse() names the option).
core::Expected<int> integerIn(const std::string& text, long lo, long hi);
core::Expected<float> finiteNumber(const std::string& text, float lo, float hi);
core::Expected<std::pair<int, int>> imageSize(const std::string& text);  // "WxH", each side in [1, 16384]
core::Expected<std::vector<int>> integerList(const std::string& text, long lo, long hi);  // "N,N,..."
core::Expected<render::RenderPath> renderPath(const std::string& text);  // forward, forward_plus, deferred
core::Expected<std::vector<render::RenderPath>> renderPaths(const std::string& text);

template <class T>
core::Expected<T> oneOf(const std::string& text, std::initializer_list<std::pair<std::string_view, T>> choices) {
    std::string names;
    for (const auto& [name, v] : choices) {
        if (text == name) return v;
        names += (names.empty() ? "" : ", ") + std::string(name);
    }
    return core::fail("", "", "expected one of " + names + ", got '" + text + "'");
}

// An Apply that stores what `parse` makes of the value in `out`.
template <class T, class Parse>
OptionTable::Apply into(T& out, Parse parse) {
    return [&out, parse](const std::string& v) -> core::Expected<void> {
        auto parsed = parse(v);
        if (!parsed) return std::unexpected(parsed.error());
        out = std::move(*parsed);
        return {};
    };
}
inline OptionTable::Apply intoSize(int& width, int& height) {
    return [&width, &height](const std::string& v) -> core::Expected<void> {
        auto size = imageSize(v);
        if (!size) return std::unexpected(size.error());
        std::tie(width, height) = *size;
        return {};
    };
}
inline OptionTable::Apply intoInt(int& out, long lo, long hi) {
    return into(out, [lo, hi](const std::string& v) { return integerIn(v, lo, hi); });
}
inline OptionTable::Apply intoString(std::string& out) {
    return [&out](const std::string& v) -> core::Expected<void> {
        out = v;
        return {};
    };
}

}  // namespace facet::cli
