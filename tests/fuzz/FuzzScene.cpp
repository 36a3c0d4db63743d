// Fuzz target: the native JSON scene loader (parse, validation of every field through reflection, hierarchy,
// assets). A failed load names the file and creates nothing.
#include <cstdlib>
#include <string>

#include <facet/content/SceneFormat.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    facet::ecs::Registry registry;
    facet::content::AssetCache assets;
    // Asset paths resolve below a directory that holds nothing: references fail or get placeholders.
    auto result = facet::content::loadSceneFromText(text, "fuzz.json", "/nonexistent-fuzz-root", registry, assets);
    if (!result && (result.error().file != "fuzz.json" || registry.aliveCount() != 0)) std::abort();
    return 0;
}
