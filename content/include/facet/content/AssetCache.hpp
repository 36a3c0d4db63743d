#pragma once
// AssetCache: loads each mesh and texture once and hands out handles (index + generation) that components store.
// Asset references are URIs: "builtin:<name>" for procedural content (builtin:sphere, builtin:cube, builtin:plane,
// builtin:torus, builtin:cylinder) or a path relative to a content root (the directory of the scene file that
// names it). Paths may not be absolute or escape the content root. Mesh files are read with OpenMesh (.obj, .off,
// .ply, .stl); images with OpenImageIO. The same file (by canonical path) loaded twice yields the same handle.
// A missing or unreadable image is logged and replaced by a visible placeholder (the scene still loads and still
// references the file); an image of absurd size is an error.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <facet/content/Image.hpp>
#include <facet/content/MeshData.hpp>
#include <facet/content/MeshTopology.hpp>
#include <facet/content/ProceduralTexture.hpp>
#include <facet/core/Error.hpp>
#include <facet/core/AssetHandles.hpp>

namespace facet::content {

enum class ColorSpace { Srgb, Linear };

struct MeshAsset {
    std::string builtinName;      // non-empty for builtin:<name>
    std::filesystem::path file;   // canonical path for file assets
    MeshData data;
    mutable std::shared_ptr<const MeshTopology> topology;  // computed on first request (AssetCache::topology)
};

// How a texture is sampled (glTF 2.0 sampler: wrapS/wrapT, magFilter/minFilter). The default is what Facet uses
// for textures without one: repeat, trilinear.
struct TextureSampler {
    enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
    bool magLinear = true;
    bool minLinear = true;
    bool mipmaps = true;     // minification reads the mip chain
    bool mipLinear = true;   // and blends between its levels
    friend bool operator==(const TextureSampler&, const TextureSampler&) = default;
};

struct TextureAsset {
    std::filesystem::path file;  // canonical path (kept for placeholders too, so saving keeps the reference)
    ColorSpace colorSpace = ColorSpace::Srgb;
    ImageRgba8 image;  // always present (8-bit view: previews, export, the GPU copy of 8-bit sources)
    // Full-precision texels of deeper sources, uploaded instead of `image` (see TextureImage): 16-bit integer
    // files keep their 16 bits, float files (EXR, HDR) their float values. At most one is non-empty.
    std::vector<std::uint16_t> pixels16;
    std::vector<float> pixelsFloat;
    bool placeholder = false;  // the file was missing or unreadable: `image` is the magenta/black checker
    std::optional<ProceduralTexture> procedural;  // set when generated from parameters (then `file` is empty)
    TextureSampler sampler;
};

class AssetCache {
public:
    AssetCache();
    // Unique among the caches of this process: renderers key their GPU copies by it, so that a handle of one
    // cache is never taken for the same-numbered handle of another (a new scene's cache starts at 0 again).
    std::uint64_t id() const { return id_; }

    // `field` names the referencing field in errors (e.g. "/entities/2/components/MeshRenderer/mesh").
    core::Expected<MeshHandle> loadMesh(std::string_view uri, const std::filesystem::path& contentRoot,
                                             const std::string& field = "mesh");
    core::Expected<TextureHandle> loadTexture(std::string_view uri, const std::filesystem::path& contentRoot,
                                                   ColorSpace colorSpace, const std::string& field = "texture");
    // Registers an in-memory mesh (tests, generated content); it has no URI and cannot be saved by reference.
    MeshHandle addMesh(MeshData data);
    // The mesh registered under `key` (e.g. "/abs/model.glb#mesh0/1"), if any: importers share meshes this way.
    MeshHandle findMesh(const std::string& key) const;
    // The texture addTexture() registered under `key` and colour space, or a null handle.
    TextureHandle findTexture(const std::string& key, ColorSpace colorSpace) const;
    MeshHandle addMesh(MeshData data, const std::string& key);
    // Generates (once per parameter set and colour space) a procedural texture; errors name `field`.
    core::Expected<TextureHandle> proceduralTexture(const ProceduralTexture& params, ColorSpace colorSpace,
                                                    const std::string& field = "texture");
    // Registers a decoded image under `key` (e.g. "model.glb#image3"); the same key returns the same handle.
    TextureHandle addTexture(ImageRgba8 image, ColorSpace colorSpace, const std::string& key,
                             std::vector<std::uint16_t> pixels16 = {}, const TextureSampler& sampler = {});

    const MeshAsset* mesh(MeshHandle h) const;
    // The mesh's welded topology, computed once and cached with the asset; null for a stale handle.
    const MeshTopology* topology(MeshHandle h) const;
    const TextureAsset* texture(TextureHandle h) const;
    std::size_t meshCount() const { return meshes_.size(); }
    std::size_t textureCount() const { return textures_.size(); }

    // The URI that names the asset for a scene saved in `sceneDir`: builtin:<name> or a relative path.
    // Fails for in-memory meshes.
    core::Expected<std::string> uriFor(MeshHandle h, const std::filesystem::path& sceneDir) const;
    core::Expected<std::string> uriFor(TextureHandle h, const std::filesystem::path& sceneDir) const;

    // Resolves a relative URI under `contentRoot`, refusing absolute paths and escapes (`..` out of the root)
    // unless `allowOutsideRoot`.
    static core::Expected<std::filesystem::path> resolve(std::string_view uri, const std::filesystem::path& contentRoot,
                                                         const std::string& field, bool allowOutsideRoot = false);

    // Lets scene assets (meshes, textures, SceneInstance models) name files outside their content root, by
    // absolute path or `..`. Off by default: a scene from elsewhere should not read arbitrary files.
    void setAllowOutsideContentRoot(bool allow) { allowOutsideRoot_ = allow; }
    bool allowsOutsideContentRoot() const { return allowOutsideRoot_; }

private:
    bool allowOutsideRoot_ = false;
    std::uint64_t id_;
    std::vector<MeshAsset> meshes_;
    std::vector<TextureAsset> textures_;
    std::unordered_map<std::string, std::uint32_t> meshByKey_;
    std::unordered_map<std::string, std::uint32_t> textureByKey_;
};

// Builds the procedural mesh `name` (sphere, cube, plane, torus, cylinder); fails for unknown names.
core::Expected<MeshData> makeBuiltinMesh(std::string_view name);

}  // namespace facet::content
