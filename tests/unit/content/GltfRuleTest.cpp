// The glTF rule corpus (tests/gltf-rules/, written by tools/gltf-rule-corpus.py): one small file per rule of the
// validation, each with the verdict and the message it must produce (cases.json). A refused file fails naming
// the file, the JSON pointer and the rule, and creates nothing; a warned one loads and says what was done
// instead; an info one loads with a note; an ok one loads without a warning of its rule.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>

#include <facet/content/GltfImporter.hpp>
#include <facet/core/File.hpp>

#include "TestNames.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {

const fs::path kRules = fs::path(FACET_SOURCE_DIR) / "tests/gltf-rules";

struct RuleCase {
    std::string file, verdict, pointer, rule, message;
};
void PrintTo(const RuleCase& c, std::ostream* os) { *os << c.file; }

std::vector<RuleCase> ruleCases() {
    std::vector<RuleCase> out;
    auto text = core::readFile(kRules / "cases.json");
    if (!text) return out;
    for (const auto& c : nlohmann::json::parse(*text))
        out.push_back({c.at("file"), c.at("verdict"), c.at("pointer"), c.at("rule"), c.at("message")});
    return out;
}

bool anyMentions(const std::vector<std::string>& lines, const std::string& a, const std::string& b) {
    for (const std::string& l : lines)
        if (l.find(a) != std::string::npos && l.find(b) != std::string::npos) return true;
    return false;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += "\n  " + l;
    return out;
}

class GltfRuleTest : public ::testing::TestWithParam<RuleCase> {};

}  // namespace

TEST(GltfRuleCorpus, CoversEveryRuleInTheDocs) {
    const auto cases = ruleCases();
    ASSERT_GT(cases.size(), 100u);
    std::set<std::string> rules;
    for (const RuleCase& c : cases)
        if (!c.rule.empty()) rules.insert(c.rule);
    // Every rule that docs/gltf.md lists has a case (the table's first column is the rule in backticks).
    auto doc = core::readFile(fs::path(FACET_SOURCE_DIR) / "docs/gltf.md");
    ASSERT_TRUE(doc);
    std::size_t listed = 0;
    const std::size_t table = doc->find("| rule | severity |"), tableEnd = doc->find("\n\n", table);
    ASSERT_NE(table, std::string::npos) << "docs/gltf.md has no rule table";
    for (std::size_t at = doc->find("\n| `", table); at != std::string::npos && at < tableEnd; at = doc->find("\n| `", at + 1)) {
        const std::size_t start = at + 4, end = doc->find('`', start);
        const std::string rule = doc->substr(start, end - start);
        ++listed;
        EXPECT_TRUE(rules.count(rule)) << "docs/gltf.md lists rule " << rule << " but tests/gltf-rules has no case for it";
    }
    EXPECT_GE(listed, 40u);
}

TEST_P(GltfRuleTest, ProducesItsVerdictAndMessage) {
    const RuleCase& c = GetParam();
    const fs::path file = kRules / c.file;
    ecs::Registry registry;
    content::AssetCache assets;
    auto result = content::importGltf(file, registry, assets);
    const std::string tagged = "[" + c.rule + "]";
    if (c.verdict == "refuse") {
        ASSERT_FALSE(result) << c.file << " loaded; expected " << c.rule << " to refuse it";
        EXPECT_EQ(result.error().file, file.string());
        EXPECT_EQ(result.error().field, c.pointer) << result.error().toString();
        EXPECT_NE(result.error().message.find(tagged), std::string::npos) << result.error().toString();
        EXPECT_NE(result.error().message.find(c.message), std::string::npos) << result.error().toString();
        EXPECT_EQ(registry.aliveCount(), 0u) << "a refused file creates nothing";
        return;
    }
    ASSERT_TRUE(result) << result.error().toString();
    EXPECT_FALSE(result->entities.empty()) << "the model is there";
    const std::vector<std::string>& lines = c.verdict == "info" ? result->notes : result->warnings;
    if (c.verdict == "ok") {
        if (c.rule.empty()) {
            EXPECT_TRUE(result->warnings.empty()) << "the valid base warns:" << joined(result->warnings);
        } else {
            EXPECT_FALSE(anyMentions(result->warnings, tagged, "")) << joined(result->warnings);
        }
        return;
    }
    const std::string pointed = c.pointer.empty() ? "" : c.pointer + ": ";
    EXPECT_TRUE(anyMentions(lines, pointed + "", tagged)) << "expected " << pointed << "... " << tagged << " in:" << joined(lines);
    EXPECT_TRUE(anyMentions(lines, c.message, tagged)) << "expected '" << c.message << "' " << tagged << " in:" << joined(lines);
}

INSTANTIATE_TEST_SUITE_P(Rules, GltfRuleTest, ::testing::ValuesIn(ruleCases()),
                         [](const auto& param) { return test::caseName(param.param.file); });
