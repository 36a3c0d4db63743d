// glTF 2.0 importer (see GltfImporter.hpp). tinygltf parses the JSON/GLB and decodes images; file reads go
// through our callback, which refuses paths outside the asset's directory. Then, in order: validate the node
// graph, build meshes and materials, and only then create entities.
#include <tiny_gltf.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include <facet/content/GltfImporter.hpp>
#include <facet/core/File.hpp>
#include <facet/core/Log.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>

#include "GltfAccessor.hpp"
#include "GltfCompat.hpp"
#include "GltfGlb.hpp"
#include "GltfTypeCheck.hpp"
#include "GltfValidator.hpp"

namespace facet::content {
namespace {

// Facet's shadow opt-out, kept in extras by its exporter (glTF has no shadow flags): true unless false there.
bool castsShadowsExtra(const tinygltf::Value& extras) {
    return !(extras.IsObject() && extras.Has("facetCastsShadows") && extras.Get("facetCastsShadows").IsBool() &&
             !extras.Get("facetCastsShadows").Get<bool>());
}


const std::set<std::string> kSupportedExtensions = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                                    "KHR_texture_transform"};

struct FsContext {
    std::filesystem::path root;
    std::string refused;  // the first refused path, for the error message
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Image decoding inside tinygltf's load: timed apart from parsing, and an image that does not decode is an
// empty image (the importer gives it the placeholder texture, as for a missing file) instead of a failed load.
struct ImageDecoding {
    double ms = 0.0;
    std::vector<std::pair<int, std::string>> failed;  // image index, the decoder's reason
};

bool tolerantImageLoader(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int w, int h,
                         const unsigned char* bytes, int size, void* user) {
    auto* decoding = static_cast<ImageDecoding*>(user);
    const auto start = Clock::now();
    std::string reason;
    const bool ok = tinygltf::LoadImageData(image, index, &reason, warn, w, h, bytes, size, nullptr);
    decoding->ms += msSince(start);
    if (!ok) {
        while (!reason.empty() && reason.back() == '\n') reason.pop_back();
        decoding->failed.emplace_back(index, reason.empty() ? "unknown format" : reason);
        image->image.clear();
        image->width = image->height = 0;
    }
    (void)err;
    return true;
}

bool fileExists(const std::string& path, void* user) {
    auto* ctx = static_cast<FsContext*>(user);
    auto rel = std::filesystem::path(path).lexically_relative(ctx->root);
    auto resolved = AssetCache::resolve(rel.generic_string(), ctx->root, "uri");
    std::error_code ec;
    return resolved && std::filesystem::is_regular_file(*resolved, ec);
}

std::string expandPath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* ctx = static_cast<FsContext*>(user);
    const auto rel = std::filesystem::path(path).lexically_relative(ctx->root);
    auto resolved = AssetCache::resolve(rel.generic_string(), ctx->root, "uri");
    if (!resolved) {
        if (ctx->refused.empty()) ctx->refused = path;
        if (err) *err += resolved.error().message + "\n";
        return false;
    }
    auto bytes = core::readFile(*resolved, std::size_t(1) << 30);
    if (!bytes) {
        if (err) *err += bytes.error().toString() + "\n";
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "writing is not supported during import";
    return false;
}

// tinygltf's decoded pixels as RGBA: 8-bit, plus the full 16-bit values for 16-bit images (stb_image decodes them
// to native-endian uint16, little-endian here).
struct DecodedImage {
    ImageRgba8 rgba8;
    std::vector<std::uint16_t> rgba16;
};
DecodedImage toRgba(const tinygltf::Image& img) {
    const std::size_t texels = std::size_t(img.width) * std::size_t(img.height);
    DecodedImage out{{img.width, img.height, std::vector<std::uint8_t>(texels * 4, 255)}, {}};
    const int c = img.component;
    const bool deep = img.bits == 16;
    const std::size_t bytes = deep ? 2 : 1;
    if (deep) out.rgba16.assign(texels * 4, 65535);
    for (std::size_t i = 0; i < texels; ++i) {
        for (int k = 0; k < 4; ++k) {
            const int src = c >= 3 ? (k < c ? k : -1) : (k < 3 ? 0 : (c == 2 ? 1 : -1));
            if (src < 0) continue;
            const std::size_t at = (i * std::size_t(c) + std::size_t(src)) * bytes;
            if (at + bytes > img.image.size()) continue;
            const std::size_t dst = i * 4 + std::size_t(k);
            if (!deep) {
                out.rgba8.pixels[dst] = img.image[at];
                continue;
            }
            const std::uint16_t v = std::uint16_t(img.image[at] | (img.image[at + 1] << 8));
            out.rgba16[dst] = v;
            out.rgba8.pixels[dst] = std::uint8_t((v * 255u + 32767u) / 65535u);
        }
    }
    return out;
}

struct Importer {
    const std::filesystem::path& file;
    const std::string fileName;
    std::string canonicalFile;  // cache key prefix shared by every import of this file
    tinygltf::Model model;
    AssetCache& assets;
    GltfImport result;
    struct PrimitiveRef {
        MeshHandle mesh;
        int material = -1;
        bool castsShadows = true;  // extras.facetCastsShadows (Facet's exporter writes it when false)
    };
    std::vector<std::vector<PrimitiveRef>> meshPrimitives;  // per glTF mesh
    std::vector<ecs::Material> materials;
    gltf::Findings findings;  // the validation's, then the import's own

    void warn(const std::string& message) {
        result.warnings.push_back(message);
        core::logWarning(fileName + ": " + message);
    }
    // The validation's warnings and notes, into the result and the log.
    void report() {
        for (const gltf::Finding& f : findings.list) {
            if (f.severity == gltf::Severity::Warn) warn(f.text());
            if (f.severity == gltf::Severity::Info) {
                result.notes.push_back(f.text());
                core::logInfo(fileName + ": " + f.text());
            }
        }
        findings.list.clear();
    }

    core::Expected<TextureHandle> texture(int index, ColorSpace cs, const std::string& field) {
        if (index < 0) return TextureHandle{};
        // A texture that does not exist, has no image, or whose image is missing or does not decode: the
        // placeholder (the validation or tinygltf warned, naming which).
        const int source = std::size_t(index) < model.textures.size() ? model.textures[std::size_t(index)].source : -1;
        if (source < 0 || std::size_t(source) >= model.images.size()) return assets.addTexture(placeholderImage(), cs, "placeholder");
        const tinygltf::Image& img = model.images[std::size_t(source)];
        if (img.width <= 0 || img.height <= 0 || img.image.empty()) {
            if (img.uri.empty() || img.uri.starts_with("data:")) return assets.addTexture(placeholderImage(), cs, "placeholder");
            warn(field + ": image " + std::to_string(source) + " (" + img.uri + ") could not be read; the placeholder texture is used [image-missing]");
            return assets.addTexture(placeholderImage(), cs, "placeholder");
        }
        if (img.width > kMaxImageDimension || img.height > kMaxImageDimension)
            return core::fail(fileName, field, "image " + std::to_string(source) + " is larger than 16384 on a side [image-size]");
        const TextureSampler sampler = textureSampler(model.textures[std::size_t(index)].sampler, field);
        char samplerKey[32];
        std::snprintf(samplerKey, sizeof samplerKey, "#s%d%d%d%d%d%d", int(sampler.wrapS), int(sampler.wrapT), sampler.magLinear,
                      sampler.minLinear, sampler.mipmaps, sampler.mipLinear);
        // Decoded once per image and sampler (the same image under two samplers is two textures).
        if (TextureHandle known = assets.findTexture(canonicalFile + "#image" + std::to_string(source) + samplerKey, cs)) return known;
        DecodedImage decoded = toRgba(img);
        return assets.addTexture(std::move(decoded.rgba8), cs, canonicalFile + "#image" + std::to_string(source) + samplerKey,
                                 std::move(decoded.rgba16), sampler);
    }

    // glTF sampler `index` (-1: none, which leaves filtering to the renderer: repeat, trilinear).
    TextureSampler textureSampler(int index, const std::string& field) {
        TextureSampler s;
        if (index < 0) return s;
        if (std::size_t(index) >= model.samplers.size()) {
            warn(field + ": sampler " + std::to_string(index) + " does not exist; using repeat and trilinear filtering");
            return s;
        }
        const tinygltf::Sampler& g = model.samplers[std::size_t(index)];
        const std::string at = "/samplers/" + std::to_string(index);
        auto wrap = [&](int mode, const char* name) {
            switch (mode) {
                case TINYGLTF_TEXTURE_WRAP_REPEAT: return TextureSampler::Wrap::Repeat;
                case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureSampler::Wrap::ClampToEdge;
                case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureSampler::Wrap::MirroredRepeat;
                default:
                    warn(at + "/" + name + ": unknown wrap mode " + std::to_string(mode) + "; using REPEAT");
                    return TextureSampler::Wrap::Repeat;
            }
        };
        s.wrapS = wrap(g.wrapS, "wrapS");
        s.wrapT = wrap(g.wrapT, "wrapT");
        if (g.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) s.magLinear = false;
        switch (g.minFilter) {
            case -1: break;  // unspecified
            case TINYGLTF_TEXTURE_FILTER_NEAREST: s.minLinear = false; s.mipmaps = false; break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR: s.mipmaps = false; break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: s.minLinear = false; s.mipLinear = false; break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: s.mipLinear = false; break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: s.minLinear = false; break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: break;
            default: warn(at + "/minFilter: unknown filter " + std::to_string(g.minFilter) + "; using trilinear");
        }
        return s;
    }

    // texCoord and KHR_texture_transform of one textureInfo. Bad values warn and fall back to the default, so a
    // model with one odd texture still loads.
    ecs::TextureTransform textureTransform(int texCoord, const tinygltf::ExtensionMap& extensions, const std::string& at) {
        ecs::TextureTransform t;
        auto useSet = [&](int set, const std::string& field) {
            if (set == 0 || set == 1) t.texCoord = set;
            else warn(field + ": TEXCOORD_" + std::to_string(set) + " is not supported (only sets 0 and 1); using TEXCOORD_0");
        };
        useSet(texCoord, at + "/texCoord");
        auto it = extensions.find("KHR_texture_transform");
        if (it == extensions.end()) return t;
        const std::string ext = at + "/extensions/KHR_texture_transform";
        const tinygltf::Value& v = it->second;
        auto number = [&](const tinygltf::Value& n, const std::string& field, float& out) {
            if (!n.IsNumber() || !std::isfinite(n.GetNumberAsDouble())) return warn(field + ": expected a finite number; ignored");
            out = float(n.GetNumberAsDouble());
        };
        auto pair = [&](const char* key, vec2& out) {
            if (!v.Has(key)) return;
            const tinygltf::Value& a = v.Get(key);
            if (!a.IsArray() || a.ArrayLen() != 2) return warn(ext + "/" + key + ": expected an array of 2 numbers; ignored");
            vec2 read = out;
            number(a.Get(0), ext + "/" + key + "/0", read.x);
            number(a.Get(1), ext + "/" + key + "/1", read.y);
            out = read;
        };
        pair("offset", t.offset);
        pair("scale", t.scale);
        if (v.Has("rotation")) number(v.Get("rotation"), ext + "/rotation", t.rotation);
        if (v.Has("texCoord")) {
            const tinygltf::Value& set = v.Get("texCoord");
            if (set.IsInt()) useSet(set.Get<int>(), ext + "/texCoord");
            else warn(ext + "/texCoord: expected an integer; ignored");
        }
        return t;
    }

    core::Expected<void> buildMaterials() {
        for (std::size_t i = 0; i < model.materials.size(); ++i) {
            const tinygltf::Material& g = model.materials[i];
            const std::string at = "/materials/" + std::to_string(i);
            ecs::Material m;
            const auto& pbr = g.pbrMetallicRoughness;
            // Factors outside [0, 1] were warned by the validation (material-factor-range) and are clamped here.
            auto unit = [](double v) { return std::isfinite(v) ? float(std::clamp(v, 0.0, 1.0)) : 0.0f; };
            for (int c = 0; c < 4 && std::size_t(c) < pbr.baseColorFactor.size(); ++c) m.baseColorFactor[c] = unit(pbr.baseColorFactor[std::size_t(c)]);
            m.metallic = unit(pbr.metallicFactor);
            m.roughness = unit(pbr.roughnessFactor);
            for (int c = 0; c < 3 && std::size_t(c) < g.emissiveFactor.size(); ++c) m.emissive[c] = unit(g.emissiveFactor[std::size_t(c)]);
            if (auto it = g.extensions.find("KHR_materials_emissive_strength"); it != g.extensions.end() &&
                                                                             it->second.Has("emissiveStrength")) {
                const double strength = it->second.Get("emissiveStrength").GetNumberAsDouble();
                if (std::isfinite(strength) && strength >= 0.0) m.emissiveStrength = float(strength);  // else 1 (warned)
            }
            m.normalScale = float(g.normalTexture.scale);
            m.occlusionStrength = unit(g.occlusionTexture.strength);
            m.alphaMode = g.alphaMode == "MASK" ? ecs::AlphaMode::Mask : g.alphaMode == "BLEND" ? ecs::AlphaMode::Blend : ecs::AlphaMode::Opaque;
            m.alphaCutoff = g.alphaCutoff >= 0.0 ? float(g.alphaCutoff) : 0.5f;
            m.doubleSided = g.doubleSided;
            struct Slot {
                int index, texCoord;
                const tinygltf::ExtensionMap* ext;
                TextureHandle* out;
                ecs::TextureTransform* transform;
                ColorSpace cs;
                const char* name;
            } slots[] = {
                {pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, &pbr.baseColorTexture.extensions, &m.baseColorTexture, &m.baseColorTransform, ColorSpace::Srgb, "pbrMetallicRoughness/baseColorTexture"},
                {pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord, &pbr.metallicRoughnessTexture.extensions, &m.metallicRoughnessTexture, &m.metallicRoughnessTransform, ColorSpace::Linear, "pbrMetallicRoughness/metallicRoughnessTexture"},
                {g.normalTexture.index, g.normalTexture.texCoord, &g.normalTexture.extensions, &m.normalTexture, &m.normalTransform, ColorSpace::Linear, "normalTexture"},
                {g.occlusionTexture.index, g.occlusionTexture.texCoord, &g.occlusionTexture.extensions, &m.occlusionTexture, &m.occlusionTransform, ColorSpace::Linear, "occlusionTexture"},
                {g.emissiveTexture.index, g.emissiveTexture.texCoord, &g.emissiveTexture.extensions, &m.emissiveTexture, &m.emissiveTransform, ColorSpace::Srgb, "emissiveTexture"},
            };
            for (const Slot& s : slots) {
                if (s.index < 0) continue;
                const std::string slotAt = at + "/" + s.name;
                *s.transform = textureTransform(s.texCoord, *s.ext, slotAt);
                auto h = texture(s.index, s.cs, slotAt);
                if (!h) return std::unexpected(h.error());
                *s.out = *h;
            }
            materials.push_back(m);
        }
        return {};
    }

    // The primitive's mesh, or nothing for one the specification says to skip (no POSITION; warned by the
    // validation) or that has no triangle of non-zero area (warned here).
    core::Expected<std::optional<MeshData>> primitive(const tinygltf::Primitive& p, const std::string& at) {
        MeshData mesh;
        auto pos = p.attributes.find("POSITION");
        if (pos == p.attributes.end()) return std::nullopt;
        auto positions = gltf::readFloats(model, pos->second, 3, fileName, at + "/attributes/POSITION");
        if (!positions) return std::unexpected(positions.error());
        const std::size_t n = positions->size() / 3;
        for (std::size_t i = 0; i < n; ++i) {
            const vec3 v((*positions)[3 * i], (*positions)[3 * i + 1], (*positions)[3 * i + 2]);
            if (!isFinite(v)) return core::fail(fileName, at + "/attributes/POSITION", "vertex " + std::to_string(i) + " is not finite [mesh-finite]");
            mesh.positions.push_back(v);
        }
        if (auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
            auto normals = gltf::readFloats(model, it->second, 3, fileName, at + "/attributes/NORMAL");
            if (!normals) return std::unexpected(normals.error());
            if (normals->size() != positions->size()) return core::fail(fileName, at + "/attributes/NORMAL", "count differs from POSITION [mesh-attribute-count]");
            std::size_t fixed = 0;
            for (std::size_t i = 0; i < n; ++i) {
                vec3 v((*normals)[3 * i], (*normals)[3 * i + 1], (*normals)[3 * i + 2]);
                const float len = glm::length(v);
                if (!std::isfinite(len) || len < 1e-6f) {
                    v = vec3(0, 1, 0);
                    ++fixed;
                } else if (std::abs(len - 1.0f) > 1e-6f) {
                    v /= len;  // already-unit normals are kept bit for bit (so export -> import is exact)
                }
                mesh.normals.push_back(v);
            }
            if (fixed) warn(at + "/attributes/NORMAL: " + std::to_string(fixed) + " zero or non-finite normals replaced");
        }
        if (auto it = p.attributes.find("TEXCOORD_0"); it != p.attributes.end()) {
            auto uvs = gltf::readFloats(model, it->second, 2, fileName, at + "/attributes/TEXCOORD_0");
            if (!uvs) return std::unexpected(uvs.error());
            if (uvs->size() / 2 != n) return core::fail(fileName, at + "/attributes/TEXCOORD_0", "count differs from POSITION [mesh-attribute-count]");
            for (std::size_t i = 0; i < n; ++i) mesh.uvs.emplace_back((*uvs)[2 * i], (*uvs)[2 * i + 1]);
        }
        if (auto it = p.attributes.find("TEXCOORD_1"); it != p.attributes.end()) {
            auto uvs = gltf::readFloats(model, it->second, 2, fileName, at + "/attributes/TEXCOORD_1");
            if (!uvs) return std::unexpected(uvs.error());
            if (uvs->size() / 2 != n) return core::fail(fileName, at + "/attributes/TEXCOORD_1", "count differs from POSITION [mesh-attribute-count]");
            for (std::size_t i = 0; i < n; ++i) mesh.uvs1.emplace_back((*uvs)[2 * i], (*uvs)[2 * i + 1]);
        }
        // Authored tangents are kept when every one is usable (unit xyz after normalising, w = +-1); otherwise
        // the whole set is regenerated, since mixing two tangent conventions in one mesh would shade seams.
        bool authoredTangents = false;
        if (auto it = p.attributes.find("TANGENT"); it != p.attributes.end() && !mesh.normals.empty()) {
            auto tangents = gltf::readFloats(model, it->second, 4, fileName, at + "/attributes/TANGENT");
            if (!tangents) return std::unexpected(tangents.error());
            if (tangents->size() / 4 != n) return core::fail(fileName, at + "/attributes/TANGENT", "count differs from POSITION [mesh-attribute-count]");
            std::size_t bad = 0;
            for (std::size_t i = 0; i < n; ++i) {
                vec3 t((*tangents)[4 * i], (*tangents)[4 * i + 1], (*tangents)[4 * i + 2]);
                const float w = (*tangents)[4 * i + 3];
                const float len = glm::length(t);
                if (!std::isfinite(len) || len < 1e-6f || (w != 1.0f && w != -1.0f)) ++bad;
                else if (std::abs(len - 1.0f) > 1e-6f) t /= len;
                mesh.tangents.emplace_back(t, w);
            }
            authoredTangents = bad == 0;
            if (bad) {
                warn(at + "/attributes/TANGENT: " + std::to_string(bad) + " tangents are zero, non-finite or have w != +-1; regenerating all");
                mesh.tangents.clear();
            }
        }
        std::vector<std::uint32_t> indices;
        if (p.indices >= 0) {
            auto read = gltf::readIndices(model, p.indices, fileName, at + "/indices");
            if (!read) return std::unexpected(read.error());
            indices = std::move(*read);
            for (std::size_t i = 0; i < indices.size(); ++i)
                if (indices[i] >= n)
                    return core::fail(fileName, at + "/indices", "index " + std::to_string(indices[i]) + " at position " +
                                                                     std::to_string(i) + " is past the vertex count " + std::to_string(n) +
                                                                     " [mesh-indices-range]");
        } else {
            for (std::size_t i = 0; i < n; ++i) indices.push_back(std::uint32_t(i));
        }
        switch (p.mode) {
            case TINYGLTF_MODE_TRIANGLES:
            case -1:
                if (indices.size() % 3 != 0)
                    warn(at + ": " + std::to_string(indices.size()) + " indices do not make whole triangles; the last " +
                         std::to_string(indices.size() % 3) + " are dropped [mesh-triangle-count]");
                indices.resize(indices.size() / 3 * 3);
                mesh.indices = std::move(indices);
                break;
            case TINYGLTF_MODE_TRIANGLE_STRIP:
                for (std::size_t i = 2; i < indices.size(); ++i) {
                    // Every other triangle of a strip is wound the other way round.
                    if (i % 2 == 0) mesh.indices.insert(mesh.indices.end(), {indices[i - 2], indices[i - 1], indices[i]});
                    else mesh.indices.insert(mesh.indices.end(), {indices[i - 1], indices[i - 2], indices[i]});
                }
                break;
            case TINYGLTF_MODE_TRIANGLE_FAN:
                for (std::size_t i = 2; i < indices.size(); ++i) mesh.indices.insert(mesh.indices.end(), {indices[0], indices[i - 1], indices[i]});
                break;
            default:
                return core::fail(fileName, at + "/mode", "points and lines are not drawn [mesh-points-lines]");
        }
        // Drop triangles that collapse to a line or point (their normals and tangents are undefined).
        std::vector<std::uint32_t> kept;
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
            if (glm::length(glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a])) > 0.0f)
                kept.insert(kept.end(), {a, b, c});
        }
        if (kept.empty()) {
            warn(at + ": " + (mesh.indices.empty() ? std::string("no triangles") : "all " + std::to_string(mesh.indices.size() / 3) + " triangles have zero area") +
                 "; the primitive is skipped [mesh-degenerate]");
            return std::nullopt;
        }
        if (kept.size() != mesh.indices.size())
            warn(at + ": " + std::to_string((mesh.indices.size() - kept.size()) / 3) + " degenerate triangles removed [mesh-degenerate]");
        mesh.indices = std::move(kept);
        if (mesh.normals.empty()) computeNormals(mesh);
        if (!authoredTangents) computeTangents(mesh);
        return std::optional<MeshData>(std::move(mesh));
    }

    core::Expected<void> buildMeshes() {
        meshPrimitives.resize(model.meshes.size());
        for (std::size_t mi = 0; mi < model.meshes.size(); ++mi) {
            for (std::size_t pi = 0; pi < model.meshes[mi].primitives.size(); ++pi) {
                const tinygltf::Primitive& p = model.meshes[mi].primitives[pi];
                const std::string at = "/meshes/" + std::to_string(mi) + "/primitives/" + std::to_string(pi);
                if (p.mode == TINYGLTF_MODE_POINTS || p.mode == TINYGLTF_MODE_LINE || p.mode == TINYGLTF_MODE_LINE_LOOP ||
                    p.mode == TINYGLTF_MODE_LINE_STRIP) {
                    warn(at + ": points and lines are not drawn; skipped [mesh-points-lines]");
                    continue;
                }
                // Importing the same file again shares its meshes (keyed by canonical path and primitive).
                const std::string key = canonicalFile + "#mesh" + std::to_string(mi) + "/" + std::to_string(pi);
                MeshHandle handle = assets.findMesh(key);
                if (!handle) {
                    auto mesh = primitive(p, at);
                    if (!mesh) return std::unexpected(mesh.error());
                    if (!*mesh) continue;
                    handle = assets.addMesh(std::move(**mesh), key);
                }
                // A material that does not exist was warned by the validation: the default material.
                const int material = p.material < int(materials.size()) ? p.material : -1;
                meshPrimitives[mi].push_back({handle, material, castsShadowsExtra(p.extras)});
                ++result.meshes;
            }
        }
        return {};
    }

    core::Expected<ecs::Transform> nodeTransform(const tinygltf::Node& n, const std::string& at) {
        ecs::Transform t;
        if (n.matrix.size() == 16) {
            mat4 m;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m[c][r] = float(n.matrix[std::size_t(c * 4 + r)]);
            if (!isFinite(m)) return core::fail(fileName, at + "/matrix", "matrix is not finite [node-transform]");
            vec3 axes[3] = {vec3(m[0]), vec3(m[1]), vec3(m[2])};
            vec3 scale(glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2]));
            if (scale.x <= 0 || scale.y <= 0 || scale.z <= 0) return core::fail(fileName, at + "/matrix", "matrix has a zero scale axis [node-transform]");
            for (int i = 0; i < 3; ++i) axes[i] /= scale[i];
            if (std::abs(glm::dot(axes[0], axes[1])) > 1e-4f || std::abs(glm::dot(axes[1], axes[2])) > 1e-4f ||
                std::abs(glm::dot(axes[0], axes[2])) > 1e-4f)
                return core::fail(fileName, at + "/matrix", "matrix has shear, which a TRS transform cannot represent [node-transform]");
            if (glm::dot(glm::cross(axes[0], axes[1]), axes[2]) < 0) {  // mirrored: put the flip into scale.x
                scale.x = -scale.x;
                axes[0] = -axes[0];
            }
            t.translation = vec3(m[3]);
            t.rotation = glm::normalize(glm::quat_cast(mat3(axes[0], axes[1], axes[2])));
            t.scale = scale;
            return t;
        }
        if (n.translation.size() == 3) t.translation = vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
        if (n.rotation.size() == 4) t.rotation = glm::normalize(quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
        if (n.scale.size() == 3) t.scale = vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
        if (!isFinite(t.translation) || !isFinite(t.rotation) || !isFinite(t.scale))
            return core::fail(fileName, at, "translation, rotation or scale is not finite [node-transform]");
        return t;
    }

    // Every node reachable from the scene roots exactly once (a node with two parents or a cycle is an error).
    core::Expected<std::vector<int>> sceneRoots() {
        std::vector<int> roots;
        const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (!model.scenes.empty() && std::size_t(sceneIndex) < model.scenes.size()) {
            roots = model.scenes[std::size_t(sceneIndex)].nodes;
        } else {
            std::vector<bool> isChild(model.nodes.size(), false);
            for (const auto& n : model.nodes)
                for (int c : n.children)
                    if (c >= 0 && std::size_t(c) < isChild.size()) isChild[std::size_t(c)] = true;
            for (std::size_t i = 0; i < model.nodes.size(); ++i)
                if (!isChild[i]) roots.push_back(int(i));
            if (!model.nodes.empty() && roots.empty()) return core::fail(fileName, "/nodes", "every node is some node's child: the node graph is cyclic [node-graph]");
        }
        std::vector<int> state(model.nodes.size(), 0);  // 0 unseen, 1 on the path, 2 done
        std::function<core::Expected<void>(int, const std::string&)> visit = [&](int i, const std::string& at) -> core::Expected<void> {
            if (i < 0 || std::size_t(i) >= model.nodes.size()) return core::fail(fileName, at, "node " + std::to_string(i) + " does not exist [reference-range]");
            if (state[std::size_t(i)] == 1) return core::fail(fileName, "/nodes/" + std::to_string(i), "node graph is cyclic [node-graph]");
            if (state[std::size_t(i)] == 2) return core::fail(fileName, "/nodes/" + std::to_string(i), "node has more than one parent [node-graph]");
            state[std::size_t(i)] = 1;
            for (int c : model.nodes[std::size_t(i)].children)
                if (auto r = visit(c, "/nodes/" + std::to_string(i) + "/children"); !r) return r;
            state[std::size_t(i)] = 2;
            return {};
        };
        for (int r : roots)
            if (auto ok = visit(r, "/scenes/" + std::to_string(sceneIndex) + "/nodes"); !ok) return std::unexpected(ok.error());
        return roots;
    }

    // The Environment that Facet's exporter keeps in the default scene's extras; invalid values warn and keep
    // their defaults.
    void createEnvironment(ecs::Registry& reg, const std::filesystem::path& root) {
        const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (model.scenes.empty() || std::size_t(sceneIndex) >= model.scenes.size()) return;
        const tinygltf::Value& extras = model.scenes[std::size_t(sceneIndex)].extras;
        if (!extras.IsObject() || !extras.Has("facetEnvironment")) return;
        const tinygltf::Value& o = extras.Get("facetEnvironment");
        const std::string at = "/scenes/" + std::to_string(sceneIndex) + "/extras/facetEnvironment";
        if (!o.IsObject()) return warn(at + ": expected an object; ignored");
        ecs::Environment env;
        auto number = [&](const char* key, float& out, double lo, double hi) {
            if (!o.Has(key)) return;
            const tinygltf::Value& v = o.Get(key);
            const double d = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
            if (std::isfinite(d) && d >= lo && d <= hi) out = float(d);
            else warn(at + "/" + key + ": expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]; ignored");
        };
        auto triple = [&](const char* key, vec3& out, double lo, double hi) {
            if (!o.Has(key)) return;
            const tinygltf::Value& v = o.Get(key);
            vec3 read = out;
            bool ok = v.IsArray() && v.ArrayLen() == 3;
            for (int i = 0; ok && i < 3; ++i) {
                const double d = v.Get(i).IsNumber() ? v.Get(i).GetNumberAsDouble() : std::nan("");
                ok = std::isfinite(d) && d >= lo && d <= hi;
                read[i] = float(d);
            }
            if (ok) out = read;
            else warn(at + "/" + key + ": expected 3 numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]; ignored");
        };
        number("intensity", env.intensity, 0.0, 1e9);
        number("rotation", env.rotation, -2 * kPi, 2 * kPi);
        triple("zenith", env.zenith, 0.0, 1e6);
        triple("horizon", env.horizon, 0.0, 1e6);
        triple("ground", env.ground, 0.0, 1e6);
        triple("sunDirection", env.sunDirection, -1.0, 1.0);
        number("sunAngularRadius", env.sunAngularRadius, 0.0, 0.5);
        number("sunRadiance", env.sunRadiance, 0.0, 1e6);
        if (o.Has("map") && o.Get("map").IsString()) {
            auto map = assets.loadTexture(o.Get("map").Get<std::string>(), root, ColorSpace::Linear, at + "/map");
            if (map) env.map = *map;
            else warn(map.error().toString());
        }
        const ecs::Entity e = reg.create(ecs::Name{"Environment"}, env);
        result.entities.push_back(e);
        result.roots.push_back(e);
    }

    ecs::Entity createNode(ecs::Registry& reg, int index, ecs::Entity parent, const ecs::Transform& t) {
        const tinygltf::Node& n = model.nodes[std::size_t(index)];
        const ecs::Entity e = reg.create(t);
        result.entities.push_back(e);
        if (!n.name.empty()) reg.emplace<ecs::Name>(e, ecs::Name{n.name});
        if (!parent.isNull()) ecs::setParent(reg, e, parent);
        if (n.camera >= 0 && std::size_t(n.camera) < model.cameras.size()) {
            const tinygltf::Camera& c = model.cameras[std::size_t(n.camera)];
            if (c.type == "perspective") {  // orthographic cameras were warned by the validation and are dropped
                ecs::Camera cam;
                cam.verticalFov = float(std::clamp(c.perspective.yfov, 1e-4, 3.1));
                cam.nearPlane = float(std::max(c.perspective.znear, 1e-6));
                // Physical exposure written by Facet's exporter (glTF itself has none), validated like the JSON format.
                auto extra = [&](const char* key, float& out, double lo, double hi) {
                    if (!c.extras.IsObject() || !c.extras.Has(key) || !c.extras.Get(key).IsNumber()) return;
                    const double v = c.extras.Get(key).GetNumberAsDouble();
                    if (std::isfinite(v) && v >= lo && v <= hi) out = float(v);
                };
                extra("facetAperture", cam.aperture, 0.5f, 128.0f);
                extra("facetShutter", cam.shutter, 1e-6f, 3600.0f);
                extra("facetIso", cam.iso, 1.0f, 1e6f);
                extra("facetSensorHeight", cam.sensorHeight, 1e-4f, 1.0f);
                extra("facetFocusDistance", cam.focusDistance, 1e-3f, 1e9f);
                extra("facetBloom", cam.bloom, 0.0f, 1.0f);
                extra("facetExposureCompensation", cam.exposureCompensation, -20.0f, 20.0f);
                extra("facetAdaptationToBright", cam.adaptationToBright, 0.0f, 100.0f);
                extra("facetAdaptationToDark", cam.adaptationToDark, 0.0f, 100.0f);
                extra("facetMeteringLow", cam.meteringLow, 0.0f, 1.0f);
                extra("facetMeteringHigh", cam.meteringHigh, 0.0f, 1.0f);
                for (auto [key, flag] : {std::pair{"facetAutoExposure", &cam.autoExposure}, std::pair{"facetCentreWeighted", &cam.centreWeighted}})
                    if (c.extras.IsObject() && c.extras.Has(key) && c.extras.Get(key).IsBool()) *flag = c.extras.Get(key).Get<bool>();
                if (c.extras.IsObject() && c.extras.Has("facetDepthOfField") && c.extras.Get("facetDepthOfField").IsBool())
                    cam.depthOfField = c.extras.Get("facetDepthOfField").Get<bool>();
                if (c.extras.IsObject() && c.extras.Has("facetAntiAliasing") && c.extras.Get("facetAntiAliasing").IsString())
                {
                    const std::string aa = c.extras.Get("facetAntiAliasing").Get<std::string>();
                    cam.antiAliasing = aa == "fxaa" ? ecs::AntiAliasing::Fxaa : aa == "taa" ? ecs::AntiAliasing::Taa : ecs::AntiAliasing::None;
                }
                if (c.extras.IsObject() && c.extras.Has("facetScreenSpaceReflections") && c.extras.Get("facetScreenSpaceReflections").IsBool())
                    cam.screenSpaceReflections = c.extras.Get("facetScreenSpaceReflections").Get<bool>();
                reg.emplace<ecs::Camera>(e, cam);
                ++result.cameras;
            }
        }
        if (auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.Has("light")) {
            const int li = it->second.Get("light").GetNumberAsInt();
            if (li >= 0 && std::size_t(li) < model.lights.size()) {
                const tinygltf::Light& g = model.lights[std::size_t(li)];
                ecs::Light l;
                l.type = g.type == "spot" ? ecs::LightType::Spot : g.type == "directional" ? ecs::LightType::Directional : ecs::LightType::Point;
                // Out-of-range values were warned by the validation (light-*): clamped here.
                auto unit = [](double v) { return std::isfinite(v) ? float(std::clamp(v, 0.0, 1.0)) : 1.0f; };
                if (g.color.size() == 3) l.color = vec3(unit(g.color[0]), unit(g.color[1]), unit(g.color[2]));
                l.intensity = std::isfinite(g.intensity) ? float(std::max(g.intensity, 0.0)) : 0.0f;
                l.range = std::isfinite(g.range) ? float(std::max(g.range, 0.0)) : 0.0f;
                constexpr double kHalfPi = 1.57079632679489661923;
                const double outer = std::clamp(std::isfinite(g.spot.outerConeAngle) ? g.spot.outerConeAngle : kHalfPi / 2, 1e-3, kHalfPi);
                l.outerConeAngle = float(outer);
                l.innerConeAngle = float(std::clamp(std::isfinite(g.spot.innerConeAngle) ? g.spot.innerConeAngle : 0.0, 0.0, outer - 1e-3));
                l.castsShadows = castsShadowsExtra(g.extras);
                reg.emplace<ecs::Light>(e, l);
                ++result.lights;
            }  // a light that does not exist was refused by the validation
        }
        if (n.mesh >= 0 && std::size_t(n.mesh) < meshPrimitives.size()) {
            for (const PrimitiveRef& ref : meshPrimitives[std::size_t(n.mesh)]) {
                const ecs::Entity prim = reg.create(ecs::Transform{}, ecs::MeshRenderer{ref.mesh, ref.castsShadows},
                                                    ref.material >= 0 ? materials[std::size_t(ref.material)] : ecs::Material{});
                ecs::setParent(reg, prim, e);
                result.entities.push_back(prim);
            }
        }
        return e;
    }
};

}  // namespace

core::Expected<GltfImport> importGltf(const std::filesystem::path& file, ecs::Registry& registry, AssetCache& assets,
                                      const GltfImportOptions& options) {
    Importer im{file, file.string(), std::filesystem::weakly_canonical(std::filesystem::absolute(file)).string(), {}, assets, {}, {}, {}, {}};
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return core::fail(file.string(), "", "file not found");
    const std::filesystem::path root = std::filesystem::weakly_canonical(std::filesystem::absolute(file).parent_path(), ec);
    const auto parseStart = Clock::now();
    auto bytes = core::readFile(file, std::size_t(1) << 31);
    if (!bytes) return std::unexpected(bytes.error());

    // The container and the JSON, checked and parsed once, before tinygltf sees them.
    gltf::Findings& findings = im.findings;
    auto refused = [&]() -> std::optional<core::Error> {
        const gltf::Finding* f = findings.firstRefusal();
        if (!f) return std::nullopt;
        return core::Error{file.string(), f->pointer, f->message + " [" + f->rule + "]"};
    };
    const bool binary = bytes->size() >= 4 && std::memcmp(bytes->data(), "glTF", 4) == 0;
    gltf::GlbLayout glb;
    std::string_view text(bytes->data(), bytes->size());
    if (binary) {
        glb = gltf::readGlb(text, findings);
        if (auto e = refused()) return std::unexpected(*e);
        text = glb.json;
    }
    const bool bom = text.starts_with("\xEF\xBB\xBF");
    if (bom) {
        findings.warn("", "json-bom", "the JSON starts with a byte order mark, which glTF forbids; skipped");
        text.remove_prefix(3);
    }
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::parse_error& e) {
        return core::fail(file.string(), "", "malformed JSON at byte " + std::to_string(e.byte) + " [json-syntax]");
    }
    if (const std::string field = gltf::oversizedDataUri(doc, options.maxDataUriBytes); !field.empty())
        return core::fail(file.string(), field, "data URI larger than " + std::to_string(options.maxDataUriBytes) +
                                                    " bytes; refused (store it in a .bin or image file) [data-uri]");
    gltf::checkJsonTypes(doc, findings);
    gltf::validateDocument(doc, {binary, glb.bin.size(), &kSupportedExtensions}, findings);
    if (auto e = refused()) return std::unexpected(*e);

    // What tinygltf reads: the file itself, or a rewrite where the file is valid but tinygltf would refuse it.
    std::vector<unsigned char> rewritten;
    const gltf::Rewrite compat = gltf::makeReadableByTinygltf(doc, binary, findings);
    const bool rewrite = compat.changed || (binary && (!glb.canonical || bom));
    std::string json;
    if (rewrite) {
        json = doc.dump();
        if (binary) rewritten = gltf::writeGlb(json, glb.bin);
    }
    FsContext fs{root, {}};
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandPath, &readWholeFile, &writeWholeFile, &fs});
    ImageDecoding decoding;
    loader.SetImageLoader(&tolerantImageLoader, &decoding);
    std::string err, warn;
    bool ok = false;
    if (binary) {
        const auto* data = rewrite ? rewritten.data() : reinterpret_cast<const unsigned char*>(bytes->data());
        const std::size_t size = rewrite ? rewritten.size() : bytes->size();
        ok = loader.LoadBinaryFromMemory(&im.model, &err, &warn, data, unsigned(size), root.string());
    } else {
        const std::string_view source = rewrite ? std::string_view(json) : text;
        ok = loader.LoadASCIIFromString(&im.model, &err, &warn, source.data(), unsigned(source.size()), root.string());
    }
    im.result.timings.decodeMs = decoding.ms;
    im.result.timings.parseMs = msSince(parseStart) - decoding.ms;
    // tinygltf's own warnings, but for missing images, which the texture import reports with its pointer.
    std::istringstream tinygltfWarnings(warn);
    for (std::string line; std::getline(tinygltfWarnings, line);)
        if (!line.empty() && line.find("for image[") == std::string::npos && !line.starts_with("File not found")) im.warn(line);
    if (!ok) {
        std::string message = err.empty() ? "not a valid glTF file" : err;
        while (!message.empty() && message.back() == '\n') message.pop_back();
        if (!fs.refused.empty()) message = "refused to read '" + fs.refused + "' outside the asset's directory; " + message;
        return core::fail(file.string(), "", message);
    }
    for (const auto& [index, reason] : decoding.failed)
        if (!compat.placeholderImages.count(index))
            findings.warn("/images/" + std::to_string(index), "image-undecodable", "could not be decoded (" + reason + "); the placeholder texture is used");
    // tinygltf treats an unreadable image as a warning; a path that leaves the asset's directory is refused outright.
    for (std::size_t i = 0; i < im.model.images.size(); ++i) {
        const std::string& uri = im.model.images[i].uri;
        if (uri.empty() || uri.starts_with("data:")) continue;
        if (auto resolved = AssetCache::resolve(uri, root, "/images/" + std::to_string(i) + "/uri"); !resolved)
            return core::fail(file.string(), resolved.error().field, resolved.error().message + " (outside the asset's directory)");
    }
    gltf::validateData(im.model, findings);
    im.report();

    auto roots = im.sceneRoots();
    if (!roots) return std::unexpected(roots.error());
    const auto sceneStart = Clock::now();
    if (auto r = im.buildMaterials(); !r) return std::unexpected(r.error());
    const auto meshStart = Clock::now();
    if (auto r = im.buildMeshes(); !r) return std::unexpected(r.error());
    im.result.timings.meshMs = msSince(meshStart);
    const auto nodesStart = Clock::now();
    // Validate every node transform before creating anything.
    std::vector<ecs::Transform> transforms;
    for (std::size_t i = 0; i < im.model.nodes.size(); ++i) {
        auto t = im.nodeTransform(im.model.nodes[i], "/nodes/" + std::to_string(i));
        if (!t) return std::unexpected(t.error());
        transforms.push_back(*t);
    }
    std::function<void(int, ecs::Entity)> create = [&](int index, ecs::Entity parent) {
        const ecs::Entity e = im.createNode(registry, index, parent, transforms[std::size_t(index)]);
        if (parent.isNull()) im.result.roots.push_back(e);
        for (int c : im.model.nodes[std::size_t(index)].children) create(c, e);
    };
    for (int r : *roots) create(r, ecs::kNullEntity);
    im.createEnvironment(registry, root);
    im.result.timings.sceneMs = msSince(nodesStart) + std::chrono::duration<double, std::milli>(meshStart - sceneStart).count();
    return std::move(im.result);
}

double tinygltfBareLoadMs(const std::filesystem::path& file) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const auto start = Clock::now();
    const bool binary = file.extension() == ".glb";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                           : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
    return ok ? msSince(start) : -1.0;
}

}  // namespace facet::content
