// Asset loading and de-duplication. Mesh files go through OpenMesh (triangulated on read); OpenMesh only gives
// what the file has, so missing normals are computed and tangents always derived from the UVs.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Log.hpp>
#include <facet/content/ProceduralMesh.hpp>
#include <facet/core/File.hpp>

#include <atomic>
#include <sstream>

#include "MeshFileCheck.hpp"

namespace facet::content {
namespace {

constexpr std::string_view kBuiltinPrefix = "builtin:";
constexpr std::size_t kMaxMeshFileBytes = std::size_t(1) << 30;  // 1 GiB: larger files are refused before reading

// Turns every "mtllib" statement of an OBJ into a comment (same length, so line numbers stay).
void neutraliseMaterialLibraries(std::string& obj) {
    for (std::size_t at = 0; (at = obj.find("mtllib", at)) != std::string::npos; at += 6) {
        std::size_t lineStart = obj.rfind('\n', at);
        lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
        if (obj.find_first_not_of(" \t\v\f\r", lineStart) == at) obj[at] = '#';
    }
}

core::Expected<MeshData> readMeshFile(const std::filesystem::path& path, const std::string& field) {
    // The file's structure is checked first (MeshFileCheck.hpp: OpenMesh trusts its input), then OpenMesh reads
    // the same bytes from memory.
    auto bytes = core::readFile(path, kMaxMeshFileBytes);
    if (!bytes) return std::unexpected(core::Error{path.string(), field, bytes.error().message});
    const std::string extension = core::lowerExtension(path);
    if (auto ok = checkMeshFile(*bytes, extension, path.string()); !ok)
        return std::unexpected(core::Error{path.string(), field + ": " + ok.error().field, ok.error().message});
    using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
    TriMesh om;
    om.request_vertex_normals();
    om.request_vertex_texcoords2D();
    OpenMesh::IO::Options opts = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
    // OpenMesh opens an OBJ's material libraries itself, relative to the working directory when it reads a
    // stream: a path the content root does not contain. Facet takes materials from the scene, so those lines go.
    if (extension == ".obj") neutraliseMaterialLibraries(*bytes);
    std::istringstream in(*bytes, std::ios::binary);
    if (!OpenMesh::IO::read_mesh(om, in, extension.substr(1), opts))
        return core::fail(path.string(), field, "cannot read mesh (supported: .obj .off .ply .stl)");
    MeshData mesh;
    mesh.positions.reserve(om.n_vertices());
    for (auto v : om.vertices()) {
        const auto p = om.point(v);
        mesh.positions.emplace_back(p[0], p[1], p[2]);
        if (opts.vertex_has_normal()) {
            const auto n = om.normal(v);
            mesh.normals.emplace_back(n[0], n[1], n[2]);
        }
        if (opts.vertex_has_texcoord()) {
            const auto t = om.texcoord2D(v);
            mesh.uvs.emplace_back(t[0], 1.0f - t[1]);  // OBJ/PLY put the UV origin bottom-left; glTF top-left
        }
    }
    for (auto f : om.faces())
        for (auto v : om.fv_range(f)) mesh.indices.push_back(static_cast<std::uint32_t>(v.idx()));
    if (mesh.normals.empty()) computeNormals(mesh);
    for (vec3& n : mesh.normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : vec3(0.0f, 1.0f, 0.0f);
    computeTangents(mesh);
    if (auto ok = validateMesh(mesh, path.string()); !ok) return std::unexpected(ok.error());
    return mesh;
}

}  // namespace

AssetCache::AssetCache() {
    static std::atomic<std::uint64_t> next{1};
    id_ = next++;
}

core::Expected<MeshData> makeBuiltinMesh(std::string_view name) {
    if (name == "sphere") return makeUvSphere();
    if (name == "cube") return makeCube();
    if (name == "plane") return makePlane();
    if (name == "torus") return makeTorus();
    if (name == "cylinder") return makeCylinder();
    return core::fail("", "", "unknown built-in mesh '" + std::string(name) +
                                  "' (expected sphere, cube, plane, torus or cylinder)");
}

core::Expected<std::filesystem::path> AssetCache::resolve(std::string_view uri, const std::filesystem::path& contentRoot,
                                                          const std::string& field, bool allowOutsideRoot) {
    const std::filesystem::path rel(uri);
    if (uri.empty()) return core::fail("", field, "empty asset path");
    std::error_code ec;
    if (allowOutsideRoot && rel.is_absolute()) return std::filesystem::weakly_canonical(rel, ec);
    if (rel.is_absolute()) return core::fail("", field, "asset path '" + std::string(uri) + "' must be relative");
    if (contentRoot.empty())
        return core::fail("", field, "asset '" + std::string(uri) + "' cannot be resolved: this scene has no directory");
    const std::filesystem::path root = std::filesystem::weakly_canonical(contentRoot, ec);
    const std::filesystem::path full = std::filesystem::weakly_canonical(root / rel, ec);
    const auto [rootEnd, fullIt] = std::mismatch(root.begin(), root.end(), full.begin(), full.end());
    if (rootEnd != root.end() && !allowOutsideRoot)
        return core::fail("", field, "asset path '" + std::string(uri) + "' escapes the content root " + root.string());
    return full;
}

core::Expected<MeshHandle> AssetCache::loadMesh(std::string_view uri, const std::filesystem::path& contentRoot,
                                                     const std::string& field) {
    const bool builtin = uri.starts_with(kBuiltinPrefix);
    std::filesystem::path file;
    std::string key;
    if (builtin) {
        key = std::string(uri);
    } else {
        auto resolved = resolve(uri, contentRoot, field, allowOutsideRoot_);
        if (!resolved) return std::unexpected(resolved.error());
        file = *resolved;
        key = file.string();
    }
    if (auto it = meshByKey_.find(key); it != meshByKey_.end()) return MeshHandle{it->second, 0};

    MeshAsset asset;
    if (builtin) {
        asset.builtinName = std::string(uri.substr(kBuiltinPrefix.size()));
        auto data = makeBuiltinMesh(asset.builtinName);
        if (!data) return core::fail("", field, data.error().message);
        asset.data = std::move(*data);
    } else {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            return core::fail(file.string(), field, "mesh file not found");
        auto data = readMeshFile(file, field);
        if (!data) return std::unexpected(data.error());
        asset.file = file;
        asset.data = std::move(*data);
    }
    const auto index = static_cast<std::uint32_t>(meshes_.size());
    meshes_.push_back(std::move(asset));
    meshByKey_.emplace(key, index);
    return MeshHandle{index, 0};
}

core::Expected<TextureHandle> AssetCache::loadTexture(std::string_view uri, const std::filesystem::path& contentRoot,
                                                           ColorSpace colorSpace, const std::string& field) {
    auto resolved = resolve(uri, contentRoot, field, allowOutsideRoot_);
    if (!resolved) return std::unexpected(resolved.error());
    const std::string key = resolved->string() + (colorSpace == ColorSpace::Srgb ? "#srgb" : "#linear");
    if (auto it = textureByKey_.find(key); it != textureByKey_.end()) return TextureHandle{it->second, 0};
    auto image = readTextureImage(*resolved);
    bool placeholder = false;
    if (!image) {
        if (image.error().field == "size") return core::fail(image.error().file, field, image.error().message);
        core::logWarning(image.error().toString() + " (" + field + "); using the placeholder texture");
        image = TextureImage{placeholderImage(), {}, {}};
        placeholder = true;
    }
    const auto index = static_cast<std::uint32_t>(textures_.size());
    textures_.push_back(TextureAsset{*resolved, colorSpace, std::move(image->rgba8), std::move(image->rgba16),
                                     std::move(image->rgbaF), placeholder, std::nullopt, {}});
    textureByKey_.emplace(key, index);
    return TextureHandle{index, 0};
}

MeshHandle AssetCache::addMesh(MeshData data) {
    const auto index = static_cast<std::uint32_t>(meshes_.size());
    meshes_.push_back(MeshAsset{"", {}, std::move(data), nullptr});
    return MeshHandle{index, 0};
}

TextureHandle AssetCache::findTexture(const std::string& key, ColorSpace colorSpace) const {
    auto it = textureByKey_.find(key + (colorSpace == ColorSpace::Srgb ? "#srgb" : "#linear"));
    return it == textureByKey_.end() ? TextureHandle{} : TextureHandle{it->second, 0};
}

MeshHandle AssetCache::findMesh(const std::string& key) const {
    auto it = meshByKey_.find(key);
    return it == meshByKey_.end() ? MeshHandle{} : MeshHandle{it->second, 0};
}

MeshHandle AssetCache::addMesh(MeshData data, const std::string& key) {
    if (MeshHandle existing = findMesh(key)) return existing;
    const MeshHandle h = addMesh(std::move(data));
    meshByKey_.emplace(key, h.index);
    return h;
}

core::Expected<TextureHandle> AssetCache::proceduralTexture(const ProceduralTexture& params, ColorSpace colorSpace,
                                                            const std::string& field) {
    const std::string key = proceduralKey(params) + (colorSpace == ColorSpace::Srgb ? "#srgb" : "#linear");
    if (auto it = textureByKey_.find(key); it != textureByKey_.end()) return TextureHandle{it->second, 0};
    auto image = generateProceduralTexture(params);
    if (!image) return core::fail("", field + "/procedural/" + image.error().field, image.error().message);
    const auto index = static_cast<std::uint32_t>(textures_.size());
    textures_.push_back(TextureAsset{{}, colorSpace, std::move(*image), {}, {}, false, params, {}});
    textureByKey_.emplace(key, index);
    return TextureHandle{index, 0};
}

TextureHandle AssetCache::addTexture(ImageRgba8 image, ColorSpace colorSpace, const std::string& key,
                                     std::vector<std::uint16_t> pixels16, const TextureSampler& sampler) {
    const std::string fullKey = key + (colorSpace == ColorSpace::Srgb ? "#srgb" : "#linear");
    if (auto it = textureByKey_.find(fullKey); it != textureByKey_.end()) return TextureHandle{it->second, 0};
    const auto index = static_cast<std::uint32_t>(textures_.size());
    textures_.push_back(TextureAsset{{}, colorSpace, std::move(image), std::move(pixels16), {}, false, std::nullopt, sampler});
    textureByKey_.emplace(fullKey, index);
    return TextureHandle{index, 0};
}

const MeshAsset* AssetCache::mesh(MeshHandle h) const {
    return !h.isNull() && h.index < meshes_.size() && h.generation == 0 ? &meshes_[h.index] : nullptr;
}

const MeshTopology* AssetCache::topology(MeshHandle h) const {
    const MeshAsset* m = mesh(h);
    if (!m) return nullptr;
    if (!m->topology) m->topology = std::make_shared<const MeshTopology>(computeTopology(m->data));
    return m->topology.get();
}

const TextureAsset* AssetCache::texture(TextureHandle h) const {
    return !h.isNull() && h.index < textures_.size() && h.generation == 0 ? &textures_[h.index] : nullptr;
}

core::Expected<std::string> AssetCache::uriFor(MeshHandle h, const std::filesystem::path& sceneDir) const {
    const MeshAsset* m = mesh(h);
    if (!m) return core::fail("", "", "stale or null mesh handle");
    if (!m->builtinName.empty()) return std::string(kBuiltinPrefix) + m->builtinName;
    if (m->file.empty()) return core::fail("", "", "in-memory mesh has no file to reference");
    std::error_code ec;
    return std::filesystem::relative(m->file, std::filesystem::weakly_canonical(sceneDir, ec), ec).generic_string();
}

core::Expected<std::string> AssetCache::uriFor(TextureHandle h, const std::filesystem::path& sceneDir) const {
    const TextureAsset* t = texture(h);
    if (!t) return core::fail("", "", "stale or null texture handle");
    if (t->file.empty()) return core::fail("", "", "embedded texture has no file to reference");
    std::error_code ec;
    return std::filesystem::relative(t->file, std::filesystem::weakly_canonical(sceneDir, ec), ec).generic_string();
}

}  // namespace facet::content
