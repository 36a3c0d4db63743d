#include "GoldenSpec.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include <facet/core/File.hpp>

namespace facet::test {
namespace {
const std::filesystem::path kGoldenDir = std::filesystem::path(FACET_SOURCE_DIR) / "tests/golden";

// "tolerance": channel and maxError in /255, maxFailingPercent in percent; throws on a missing field.
CompareTolerance toleranceFrom(const nlohmann::json& t) {
    CompareTolerance tolerance;
    tolerance.channelThreshold = t.at("channel").get<double>() / 255.0;
    tolerance.maxFailingPercent = t.at("maxFailingPercent").get<double>();
    tolerance.maxChannelError = t.at("maxError").get<double>() / 255.0;
    return tolerance;
}
}  // namespace

std::vector<std::string> goldenNames() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(kGoldenDir))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

core::Expected<GoldenSpec> loadGoldenSpec(const std::string& name) {
    const std::filesystem::path file = kGoldenDir / (name + ".json");
    auto text = core::readFile(file);
    if (!text) return std::unexpected(text.error());
    const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return core::fail(file.string(), "", "malformed JSON");
    GoldenSpec s;
    s.name = name;
    s.image = kGoldenDir / (name + ".png");
    try {
        s.scene = j.at("scene").get<std::string>();
        if (s.scene.find('/') != std::string::npos) s.scene = (std::filesystem::path(FACET_SOURCE_DIR) / s.scene).string();
        s.width = j.at("size").at(0).get<int>();
        s.height = j.at("size").at(1).get<int>();
        s.frames = j.value("frames", 1);
        if (j.contains("exposure")) s.exposure = j["exposure"].get<float>();
        s.tonemap = j.value("tonemap", std::string("aces"));
        s.paths = j.at("paths").get<std::vector<std::string>>();
        s.driver = j.at("driver").get<std::string>();
        s.tolerance = toleranceFrom(j.at("tolerance"));
    } catch (const nlohmann::json::exception& e) {
        return core::fail(file.string(), "", e.what());
    }
    if (s.width <= 0 || s.height <= 0) return core::fail(file.string(), "/size", "must be positive");
    if (s.paths.empty()) return core::fail(file.string(), "/paths", "lists no render path");
    for (const std::string& p : s.paths)
        if (p != "forward" && p != "forward_plus" && p != "deferred")
            return core::fail(file.string(), "/paths", "unknown render path '" + p + "'");
    if (s.tonemap != "aces" && s.tonemap != "neutral" && s.tonemap != "agx")
        return core::fail(file.string(), "/tonemap", "unknown tone curve '" + s.tonemap + "'");
    return s;
}

core::Expected<GoldenCheck> loadGoldenCheck(const std::filesystem::path& file) {
    auto text = core::readFile(file);
    if (!text) return std::unexpected(text.error());
    const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return core::fail(file.string(), "", "malformed JSON");
    GoldenCheck check;
    try {
        check.driver = j.at("driver").get<std::string>();
        check.tolerance = toleranceFrom(j.at("tolerance"));
    } catch (const nlohmann::json::exception& e) {
        return core::fail(file.string(), "", e.what());
    }
    check.image = std::filesystem::path(file).replace_extension(".png");
    return check;
}

}  // namespace facet::test
