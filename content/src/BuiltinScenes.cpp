// Built-in scenes: JSON files under content/scenes/, embedded at build time. Their names are the file stems.
#include <nlohmann/json.hpp>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/core/EmbeddedFile.hpp>

namespace facet::content {
namespace detail {
std::span<const core::EmbeddedFile> embeddedScenes();
}

namespace {
std::string stem(std::string_view file) { return std::string(file.substr(0, file.rfind('.'))); }
}  // namespace

std::vector<BuiltinScene> builtinScenes() {
    std::vector<BuiltinScene> out;
    for (const core::EmbeddedFile& f : detail::embeddedScenes()) {
        const auto doc = nlohmann::json::parse(f.data, nullptr, false);
        std::string description;
        if (doc.is_object() && doc.contains("description") && doc["description"].is_string())
            description = doc["description"].get<std::string>();
        out.push_back({stem(f.name), description});
    }
    return out;
}

bool isBuiltinScene(std::string_view name) {
    for (const core::EmbeddedFile& f : detail::embeddedScenes())
        if (stem(f.name) == name) return true;
    return false;
}

core::Expected<std::vector<ecs::Entity>> loadBuiltinScene(std::string_view name, ecs::Registry& registry,
                                                          AssetCache& assets) {
    for (const core::EmbeddedFile& f : detail::embeddedScenes())
        if (stem(f.name) == name)
            return loadSceneFromText(f.data, "builtin:" + std::string(name), {}, registry, assets);
    std::string known;
    for (const auto& s : builtinScenes()) known += (known.empty() ? "" : ", ") + s.name;
    return core::fail("", "", "no built-in scene named '" + std::string(name) + "' (built-in: " + known + ")");
}

}  // namespace facet::content
