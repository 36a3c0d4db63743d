#pragma once
// What the glTF checks report: each finding has a severity, the JSON pointer of the property (RFC 6901,
// "/meshes/0/primitives/1/indices"), the rule it broke (docs/gltf.md lists every rule) and what was wrong and,
// for a warning, what the importer does instead.
//
//   refuse  the file cannot be loaded correctly: the import fails with this message, nothing is created
//   warn    loaded, with what was done instead (a default, a placeholder, a skipped primitive)
//   info    loaded as the file says; worth knowing (an ignored unknown chunk, an unused buffer without data)
#include <string>
#include <vector>

namespace facet::content::gltf {

enum class Severity { Refuse, Warn, Info };

struct Finding {
    Severity severity;
    std::string pointer;
    std::string rule;
    std::string message;

    // "pointer: message [rule]" (the pointer left out when empty).
    std::string text() const { return (pointer.empty() ? "" : pointer + ": ") + message + " [" + rule + "]"; }
};

struct Findings {
    std::vector<Finding> list;

    void refuse(std::string pointer, std::string rule, std::string message) {
        list.push_back({Severity::Refuse, std::move(pointer), std::move(rule), std::move(message)});
    }
    void warn(std::string pointer, std::string rule, std::string message) {
        list.push_back({Severity::Warn, std::move(pointer), std::move(rule), std::move(message)});
    }
    void info(std::string pointer, std::string rule, std::string message) {
        list.push_back({Severity::Info, std::move(pointer), std::move(rule), std::move(message)});
    }
    // The first refusal, or null.
    const Finding* firstRefusal() const {
        for (const Finding& f : list)
            if (f.severity == Severity::Refuse) return &f;
        return nullptr;
    }
};

}  // namespace facet::content::gltf
