// The document rules (see GltfValidator.hpp). Each check names its rule; the numbers and enumerations are the
// glTF 2.0 specification's (section 5, "Properties Reference"; KHR_lights_punctual, KHR_texture_transform and
// KHR_materials_emissive_strength for theirs). A property of the wrong JSON type is GltfTypeCheck's to report:
// the checks here skip it.
#include "GltfValidator.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "GltfAccessor.hpp"

namespace facet::content::gltf {
namespace {

using json = nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

int componentBytes(std::uint64_t componentType) {
    switch (componentType) {
        case 5120: case 5121: return 1;           // BYTE, UNSIGNED_BYTE
        case 5122: case 5123: return 2;           // SHORT, UNSIGNED_SHORT
        case 5125: case 5126: return 4;           // UNSIGNED_INT, FLOAT
        default: return 0;
    }
}

// The value of `key` in object `o` when it is of the wanted kind, else null (absent or mistyped: the type
// check reports the latter).
template <bool (json::*Is)() const noexcept>
const json* member(const json& o, const char* key) {
    auto it = o.find(key);
    return it != o.end() && ((*it).*Is)() ? &*it : nullptr;
}
const json* index(const json& o, const char* key) { return member<&json::is_number_unsigned>(o, key); }
const json* number(const json& o, const char* key) { return member<&json::is_number>(o, key); }
const json* array(const json& o, const char* key) { return member<&json::is_array>(o, key); }
const json* object(const json& o, const char* key) { return member<&json::is_object>(o, key); }
const json* string(const json& o, const char* key) { return member<&json::is_string>(o, key); }

// "meshes" -> "mesh", "bufferViews" -> "bufferView": how a message names one element of a top-level array.
std::string singular(const std::string& array) {
    if (array == "meshes") return "mesh";
    return array.ends_with('s') ? array.substr(0, array.size() - 1) : array;
}

std::string at(const std::string& base, const std::string& key) { return base + "/" + key; }
std::string at(const std::string& base, std::size_t i) { return base + "/" + std::to_string(i); }

class Validator {
public:
    Validator(const json& doc, const DocumentContext& context, Findings& findings) : doc_(doc), context_(context), f_(findings) {}

    void run() {
        if (!asset()) return;
        emptyArrays();
        buffers();
        bufferViews();
        accessors();
        meshes();
        materials();
        textures();
        samplers();
        images();
        cameras();
        lights();
        nodes();
        scenes();
        extensions();
        unsupported();
    }

private:
    const json& doc_;
    const DocumentContext& context_;
    Findings& f_;

    // The objects of top-level array `name` (an empty list when absent or mistyped).
    const json& list(const char* name) const {
        static const json kEmpty = json::array();
        const json* a = array(doc_, name);
        return a ? *a : kEmpty;
    }
    std::size_t count(const char* name) const { return list(name).size(); }
    // visit(object, its pointer) for each object of top-level array `name`.
    template <class Visit>
    void forEach(const char* name, Visit&& visit) const {
        const json& all = list(name);
        for (std::size_t i = 0; i < all.size(); ++i)
            if (all[i].is_object()) visit(all[i], at("/" + std::string(name), i));
    }
    const json* item(const char* name, std::uint64_t i) const {
        const json& a = list(name);
        return i < a.size() && a[i].is_object() ? &a[i] : nullptr;
    }

    // Whether index property `key` of `o` (at `base`) names an element of top-level array `target`; when it
    // does not, a finding of `severity` under rule reference-range saying `instead`.
    bool reference(const json& o, const char* key, const char* target, const std::string& base, Severity severity,
                   const std::string& instead = "") {
        const json* v = index(o, key);
        if (!v) return false;
        const auto i = v->get<std::uint64_t>();
        if (i < count(target)) return true;
        const std::string message = singular(target) + " " + std::to_string(i) + " does not exist (the file has " +
                                    std::to_string(count(target)) + ")" + (instead.empty() ? "" : "; " + instead);
        if (severity == Severity::Refuse) f_.refuse(at(base, key), "reference-range", message);
        else f_.warn(at(base, key), "reference-range", message);
        return false;
    }

    bool asset() {
        const json* a = object(doc_, "asset");
        if (!a) {
            f_.refuse("/asset", "asset-version", "the required asset object (with its version) is missing");
            return false;
        }
        const json* version = string(*a, "version");
        if (!version) {
            f_.refuse("/asset/version", "asset-version", "the required version string is missing");
            return false;
        }
        auto major = [](const std::string& v) {
            const auto dot = v.find('.');
            if (dot == std::string::npos || dot == 0 || dot + 1 >= v.size()) return -1;
            for (std::size_t i = 0; i < v.size(); ++i)
                if (i != dot && !std::isdigit(static_cast<unsigned char>(v[i]))) return -1;
            return std::atoi(v.substr(0, dot).c_str());
        };
        const std::string v = version->get<std::string>();
        if (major(v) != 2) {
            f_.refuse("/asset/version", "asset-version", "version \"" + v + "\": only glTF 2.x can be read");
            return false;
        }
        if (const json* min = string(*a, "minVersion")) {
            const std::string m = min->get<std::string>();
            if (major(m) != 2 || m != "2.0") {
                f_.refuse("/asset/minVersion", "asset-version", "the file needs glTF " + m + "; Facet reads 2.0");
                return false;
            }
        }
        return true;
    }

    void emptyArrays() {
        for (const char* name : {"scenes", "nodes", "meshes", "materials", "accessors", "bufferViews", "buffers", "images",
                                 "textures", "samplers", "cameras", "animations", "skins", "extensionsUsed", "extensionsRequired"})
            if (const json* a = array(doc_, name); a && a->empty())
                f_.warn("/" + std::string(name), "schema-min-items", "an empty array (the schema asks for at least one item); treated as absent");
    }

    // Which buffers and buffer views something reads, so that data-less buffers nobody reads can be told apart.
    std::set<std::uint64_t> buffersRead() const {
        std::set<std::uint64_t> read;
        for (const json& v : list("bufferViews"))
            if (v.is_object())
                if (const json* b = index(v, "buffer")) read.insert(b->get<std::uint64_t>());
        return read;
    }

    void buffers() {
        const std::set<std::uint64_t> read = buffersRead();
        const json& all = list("buffers");
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (!all[i].is_object()) continue;
            const std::string base = at("/buffers", i);
            const json* length = index(all[i], "byteLength");
            if (!length || length->get<std::uint64_t>() == 0) {
                f_.refuse(at(base, "byteLength"), "schema-required", "a buffer needs a byteLength of at least 1");
                continue;
            }
            if (string(all[i], "uri")) continue;
            if (context_.binary && i == 0) {
                // The BIN chunk holds buffer 0 (glTF 2.0 section 4.4.3.3): at least byteLength bytes, at most 3 more.
                const std::uint64_t need = length->get<std::uint64_t>();
                if (context_.binBytes < need) {
                    f_.refuse(base, "glb-bin-buffer", "buffer 0 has no uri, so its " + std::to_string(need) + " bytes are the BIN chunk's, which has " +
                                                           std::to_string(context_.binBytes));
                } else if (context_.binBytes > need + 3) {
                    f_.warn(base, "glb-bin-buffer", "the BIN chunk (" + std::to_string(context_.binBytes) + " bytes) is longer than buffer 0's byteLength plus padding; the rest is ignored");
                }
            } else if (read.count(i)) {
                f_.refuse(base, "buffer-data", "the buffer has no uri" + std::string(context_.binary ? " and only buffer 0 can be the BIN chunk" : "") +
                                                   ", so it holds no data, but buffer views read it");
            } else {
                f_.info(base, "buffer-data", "a buffer without data (no uri); nothing reads it");
            }
        }
    }

    void bufferViews() {
        forEach("bufferViews", [&](const json& v, const std::string& base) {
            if (!index(v, "buffer")) {
                f_.refuse(at(base, "buffer"), "schema-required", "a buffer view needs its buffer");
                return;
            }
            if (!reference(v, "buffer", "buffers", base, Severity::Refuse)) return;
            const json* length = index(v, "byteLength");
            if (!length || length->get<std::uint64_t>() == 0) {
                f_.refuse(at(base, "byteLength"), "schema-required", "a buffer view needs a byteLength of at least 1");
                return;
            }
            const std::uint64_t offset = index(v, "byteOffset") ? index(v, "byteOffset")->get<std::uint64_t>() : 0;
            const json* buffer = item("buffers", index(v, "buffer")->get<std::uint64_t>());
            if (buffer && index(*buffer, "byteLength")) {
                const std::uint64_t size = index(*buffer, "byteLength")->get<std::uint64_t>();
                if (offset > size || length->get<std::uint64_t>() > size - offset)
                    f_.refuse(base, "buffer-view-bounds", "bytes " + std::to_string(offset) + " to " + std::to_string(offset + length->get<std::uint64_t>()) +
                                                              " run past the end of buffer " + std::to_string(index(v, "buffer")->get<std::uint64_t>()) +
                                                              " (" + std::to_string(size) + " bytes)");
            }
            if (const json* stride = index(v, "byteStride")) {
                const std::uint64_t s = stride->get<std::uint64_t>();
                if (s == 0) f_.warn(at(base, "byteStride"), "buffer-view-stride", "0 (written by old exporters); read as tightly packed");
                else if (s < 4 || s > 252 || s % 4 != 0)
                    f_.warn(at(base, "byteStride"), "buffer-view-stride", std::to_string(s) + " is outside [4, 252] or not a multiple of 4; read as given");
            }
            if (const json* target = index(v, "target"); target && target->get<std::uint64_t>() != 34962 && target->get<std::uint64_t>() != 34963)
                f_.warn(at(base, "target"), "schema-enum", "unknown target " + std::to_string(target->get<std::uint64_t>()) + "; ignored");
        });
    }

    void accessors() {
        forEach("accessors", [&](const json& a, const std::string& base) {
            const json* componentType = index(a, "componentType");
            const json* type = string(a, "type");
            const json* countValue = index(a, "count");
            if (!componentType || !type || !countValue) {
                f_.refuse(base, "schema-required", "an accessor needs componentType, count and type");
                return;
            }
            const int bytes = componentBytes(componentType->get<std::uint64_t>());
            const int components = componentsOf(type->get<std::string>());
            if (bytes == 0) {
                f_.refuse(at(base, "componentType"), "schema-enum", "unknown componentType " + std::to_string(componentType->get<std::uint64_t>()));
                return;
            }
            if (components == 0) {
                f_.refuse(at(base, "type"), "schema-enum", "unknown type \"" + type->get<std::string>() + "\"");
                return;
            }
            const std::uint64_t n = countValue->get<std::uint64_t>();
            if (n == 0 || n > kMaxAccessorCount) {
                f_.refuse(at(base, "count"), "accessor-count", "count " + std::to_string(n) + " is outside [1, " + std::to_string(kMaxAccessorCount) + "]");
                return;
            }
            if (a.value("normalized", false) && (componentType->get<std::uint64_t>() == 5126 || componentType->get<std::uint64_t>() == 5125))
                f_.warn(at(base, "normalized"), "accessor-normalized", "only byte and short components can be normalized; ignored");
            for (const char* bound : {"min", "max"})
                if (const json* b = array(a, bound); b && b->size() != std::size_t(components))
                    f_.warn(at(base, bound), "accessor-min-max", std::to_string(b->size()) + " values for " + std::to_string(components) + " components; ignored");
            const std::uint64_t offset = index(a, "byteOffset") ? index(a, "byteOffset")->get<std::uint64_t>() : 0;
            if (!index(a, "bufferView")) {
                if (index(a, "byteOffset"))
                    f_.warn(at(base, "byteOffset"), "accessor-byte-offset", "byteOffset without a bufferView (the accessor is all zeros" +
                                                                                 std::string(object(a, "sparse") ? " before its sparse values" : "") + "); ignored");
            } else if (reference(a, "bufferView", "bufferViews", base, Severity::Refuse)) {
                const json* view = item("bufferViews", index(a, "bufferView")->get<std::uint64_t>());
                if (view && index(*view, "byteLength")) {
                    const std::uint64_t viewOffset = index(*view, "byteOffset") ? index(*view, "byteOffset")->get<std::uint64_t>() : 0;
                    if ((offset + viewOffset) % std::uint64_t(bytes) != 0)
                        f_.warn(at(base, "byteOffset"), "accessor-alignment", "the data does not start on a multiple of its " + std::to_string(bytes) +
                                                                                  "-byte component size; read unaligned");
                    const std::uint64_t element = std::uint64_t(bytes) * std::uint64_t(components);
                    const std::uint64_t stride = index(*view, "byteStride") && index(*view, "byteStride")->get<std::uint64_t>() > 0
                                                     ? index(*view, "byteStride")->get<std::uint64_t>()
                                                     : element;
                    const std::uint64_t needed = offset + stride * (n - 1) + element;
                    if (stride < element)
                        f_.refuse(base, "accessor-bounds", "bufferView " + std::to_string(index(a, "bufferView")->get<std::uint64_t>()) + "'s byteStride " +
                                                               std::to_string(stride) + " is shorter than an element (" + std::to_string(element) + " bytes)");
                    else if (needed > index(*view, "byteLength")->get<std::uint64_t>())
                        f_.refuse(base, "accessor-bounds", std::to_string(n) + " elements need " + std::to_string(needed) + " bytes of bufferView " +
                                                               std::to_string(index(a, "bufferView")->get<std::uint64_t>()) + ", which has " +
                                                               std::to_string(index(*view, "byteLength")->get<std::uint64_t>()));
                }
            }
            if (const json* sparse = object(a, "sparse")) {
                const std::string sb = at(base, "sparse");
                const json* sc = index(*sparse, "count");
                const json* si = object(*sparse, "indices");
                const json* sv = object(*sparse, "values");
                if (!sc || !si || !sv || !index(*si, "bufferView") || !index(*si, "componentType") || !index(*sv, "bufferView")) {
                    f_.refuse(sb, "schema-required", "sparse storage needs count, indices (bufferView, componentType) and values (bufferView)");
                    return;
                }
                if (sc->get<std::uint64_t>() == 0 || sc->get<std::uint64_t>() > n)
                    f_.refuse(at(sb, "count"), "accessor-sparse", "sparse count " + std::to_string(sc->get<std::uint64_t>()) + " is outside [1, " + std::to_string(n) + "]");
                const std::uint64_t ict = index(*si, "componentType")->get<std::uint64_t>();
                if (ict != 5121 && ict != 5123 && ict != 5125)
                    f_.refuse(at(sb, "indices/componentType"), "schema-enum", "sparse indices must be unsigned byte, short or int");
                reference(*si, "bufferView", "bufferViews", at(sb, "indices"), Severity::Refuse);
                reference(*sv, "bufferView", "bufferViews", at(sb, "values"), Severity::Refuse);
            }
        });
    }

    // The accessor behind an attribute or indices reference, when it exists.
    const json* accessorOf(const json& v) const { return v.is_number_unsigned() ? item("accessors", v.get<std::uint64_t>()) : nullptr; }

    void meshes() {
        const json& all = list("meshes");
        bool quantized = false;
        if (const json* used = array(doc_, "extensionsUsed"))
            for (const json& e : *used) quantized |= e.is_string() && e.get<std::string>() == "KHR_mesh_quantization";
        for (std::size_t m = 0; m < all.size(); ++m) {
            if (!all[m].is_object()) continue;
            const std::string base = at("/meshes", m);
            const json* primitives = array(all[m], "primitives");
            if (!primitives) {
                f_.refuse(at(base, "primitives"), "schema-required", "a mesh needs its primitives");
                continue;
            }
            if (primitives->empty()) f_.warn(at(base, "primitives"), "schema-min-items", "a mesh without primitives; it draws nothing");
            for (std::size_t p = 0; p < primitives->size(); ++p) {
                const json& prim = (*primitives)[p];
                if (!prim.is_object()) continue;
                const std::string pb = at(at(base, "primitives"), p);
                const json* attributes = object(prim, "attributes");
                if (!attributes) {
                    f_.refuse(at(pb, "attributes"), "schema-required", "a primitive needs its attributes");
                    continue;
                }
                if (const json* mode = index(prim, "mode"); mode && mode->get<std::uint64_t>() > 6)
                    f_.refuse(at(pb, "mode"), "schema-enum", "unknown mode " + std::to_string(mode->get<std::uint64_t>()));
                reference(prim, "material", "materials", pb, Severity::Warn, "the default material is used");
                // Every attribute has POSITION's count (the first attribute's when there is no POSITION).
                std::uint64_t vertices = 0;
                bool first = true;
                std::string reference = "the first attribute";
                if (const json* position = accessorOf(attributes->value("POSITION", json())); position && index(*position, "count")) {
                    vertices = index(*position, "count")->get<std::uint64_t>();
                    first = false;
                    reference = "POSITION";
                }
                for (auto it = attributes->begin(); it != attributes->end(); ++it) {
                    const std::string ab = at(at(pb, "attributes"), it.key());
                    if (!it->is_number_unsigned()) continue;
                    if (it->get<std::uint64_t>() >= count("accessors")) {
                        f_.refuse(ab, "reference-range", "accessor " + std::to_string(it->get<std::uint64_t>()) + " does not exist (the file has " +
                                                             std::to_string(count("accessors")) + ")");
                        continue;
                    }
                    const json* a = accessorOf(*it);
                    if (!a || !index(*a, "count") || !string(*a, "type") || !index(*a, "componentType")) continue;
                    const std::uint64_t n = index(*a, "count")->get<std::uint64_t>();
                    if (first) vertices = n;
                    else if (n != vertices)
                        f_.refuse(ab, "mesh-attribute-count", std::to_string(n) + " elements where " + reference + " has " + std::to_string(vertices));
                    first = false;
                    attributeType(it.key(), *a, ab, quantized);
                }
                if (!attributes->contains("POSITION"))
                    f_.warn(at(pb, "attributes"), "mesh-position-missing", "no POSITION attribute; the primitive is skipped (as the specification says)");
                if (const json* indices = index(prim, "indices")) {
                    if (indices->get<std::uint64_t>() >= count("accessors")) {
                        f_.refuse(at(pb, "indices"), "reference-range", "accessor " + std::to_string(indices->get<std::uint64_t>()) + " does not exist (the file has " +
                                                                            std::to_string(count("accessors")) + ")");
                    } else if (const json* a = accessorOf(*indices); a && string(*a, "type") && index(*a, "componentType")) {
                        const std::uint64_t ct = index(*a, "componentType")->get<std::uint64_t>();
                        if (string(*a, "type")->get<std::string>() != "SCALAR" || (ct != 5121 && ct != 5123 && ct != 5125))
                            f_.refuse(at(pb, "indices"), "mesh-indices-type", "indices must be SCALAR unsigned byte, short or int");
                        else if (a->value("normalized", false))
                            f_.warn(at(pb, "indices"), "mesh-indices-type", "indices are never normalized; read as integers");
                    }
                }
                if (const json* targets = array(prim, "targets"))
                    for (std::size_t t = 0; t < targets->size(); ++t)
                        if ((*targets)[t].is_object())
                            for (auto it = (*targets)[t].begin(); it != (*targets)[t].end(); ++it)
                                if (it->is_number_unsigned() && it->get<std::uint64_t>() >= count("accessors"))
                                    f_.refuse(at(at(at(pb, "targets"), t), it.key()), "reference-range",
                                              "accessor " + std::to_string(it->get<std::uint64_t>()) + " does not exist");
            }
        }
    }

    // The element types of the attributes Facet reads (glTF 2.0 section 3.7.2.1; KHR_mesh_quantization widens
    // them to normalised and integer components).
    void attributeType(const std::string& name, const json& a, const std::string& pointer, bool quantized) {
        const std::string type = string(a, "type")->get<std::string>();
        const std::uint64_t ct = index(a, "componentType")->get<std::uint64_t>();
        const bool normalized = a.value("normalized", false);
        auto expectType = [&](const char* want) {
            if (type == want) return true;
            f_.refuse(pointer, "mesh-attribute-type", name + " must be " + want + "; the accessor is " + type);
            return false;
        };
        if (name == "POSITION" || name == "NORMAL" || name == "TANGENT") {
            if (!expectType(name == "TANGENT" ? "VEC4" : "VEC3")) return;
            if (ct != 5126 && !quantized)
                f_.warn(pointer, "mesh-attribute-type", name + " must be float (or quantized with KHR_mesh_quantization declared); read by its componentType");
        } else if (name == "TEXCOORD_0" || name == "TEXCOORD_1") {
            if (!expectType("VEC2")) return;
            if (ct != 5126 && !((ct == 5121 || ct == 5123) && normalized) && !quantized)
                f_.warn(pointer, "mesh-attribute-type", name + " must be float or normalized unsigned byte or short; read by its componentType");
        }
    }

    // A textureInfo object at `pointer`: its index in range (else no texture, warned), its texCoord set.
    void textureInfo(const json& info, const std::string& pointer) {
        if (!index(info, "index")) {
            if (!info.contains("index")) f_.warn(at(pointer, "index"), "schema-required", "a texture reference needs its index; the material has no such texture");
            return;
        }
        reference(info, "index", "textures", pointer, Severity::Warn, "the placeholder texture is used");
    }

    void materials() {
        forEach("materials", [&](const json& m, const std::string& base) {
            auto unit = [&](const json& o, const char* key, const std::string& pointer) {
                if (const json* v = number(o, key); v && (v->get<double>() < 0.0 || v->get<double>() > 1.0))
                    f_.warn(at(pointer, key), "material-factor-range", std::to_string(v->get<double>()) + " is outside [0, 1]; clamped");
            };
            auto unitArray = [&](const json& o, const char* key, const std::string& pointer) {
                const json* a = array(o, key);
                if (!a) return;
                for (std::size_t c = 0; c < a->size(); ++c)
                    if ((*a)[c].is_number() && ((*a)[c].get<double>() < 0.0 || (*a)[c].get<double>() > 1.0))
                        f_.warn(at(at(pointer, key), c), "material-factor-range", std::to_string((*a)[c].get<double>()) + " is outside [0, 1]; clamped");
            };
            if (const json* pbr = object(m, "pbrMetallicRoughness")) {
                const std::string pb = at(base, "pbrMetallicRoughness");
                unitArray(*pbr, "baseColorFactor", pb);
                unit(*pbr, "metallicFactor", pb);
                unit(*pbr, "roughnessFactor", pb);
                for (const char* slot : {"baseColorTexture", "metallicRoughnessTexture"})
                    if (const json* t = object(*pbr, slot)) textureInfo(*t, at(pb, slot));
            }
            unitArray(m, "emissiveFactor", base);
            for (const char* slot : {"normalTexture", "occlusionTexture", "emissiveTexture"})
                if (const json* t = object(m, slot)) textureInfo(*t, at(base, slot));
            if (const json* occlusion = object(m, "occlusionTexture")) unit(*occlusion, "strength", at(base, "occlusionTexture"));
            if (const json* mode = string(m, "alphaMode"); mode && mode->get<std::string>() != "OPAQUE" && mode->get<std::string>() != "MASK" &&
                                                           mode->get<std::string>() != "BLEND")
                f_.warn(at(base, "alphaMode"), "schema-enum", "unknown alphaMode \"" + mode->get<std::string>() + "\"; OPAQUE is used");
            if (const json* cutoff = number(m, "alphaCutoff"); cutoff && cutoff->get<double>() < 0.0)
                f_.warn(at(base, "alphaCutoff"), "material-factor-range", "a negative cutoff; 0.5 is used");
            if (const json* ext = object(m, "extensions"))
                if (const json* es = object(*ext, "KHR_materials_emissive_strength"))
                    if (const json* s = number(*es, "emissiveStrength"); s && s->get<double>() < 0.0)
                        f_.warn(at(base, "extensions/KHR_materials_emissive_strength/emissiveStrength"), "material-emissive-strength",
                                std::to_string(s->get<double>()) + " is negative; 1 is used");
        });
    }

    void textures() {
        forEach("textures", [&](const json& item, const std::string& base) {
            if (!item.contains("source")) {
                const json* ext = object(item, "extensions");
                f_.warn(base, "texture-source", std::string("no source image") + (ext && !ext->empty() ? " (only an extension's, which Facet does not read)" : "") +
                                                     "; the placeholder texture is used");
            } else {
                reference(item, "source", "images", base, Severity::Warn, "the placeholder texture is used");
            }
            reference(item, "sampler", "samplers", base, Severity::Warn, "repeat and trilinear filtering are used");
        });
    }

    void samplers() {
        forEach("samplers", [&](const json& item, const std::string& base) {
            auto check = [&](const char* key, std::initializer_list<std::uint64_t> allowed, const char* instead) {
                const json* v = index(item, key);
                if (v && std::find(allowed.begin(), allowed.end(), v->get<std::uint64_t>()) == allowed.end())
                    f_.warn(at(base, key), "schema-enum", "unknown value " + std::to_string(v->get<std::uint64_t>()) + "; " + instead);
            };
            check("magFilter", {9728, 9729}, "linear is used");
            check("minFilter", {9728, 9729, 9984, 9985, 9986, 9987}, "trilinear is used");
            check("wrapS", {33071, 33648, 10497}, "REPEAT is used");
            check("wrapT", {33071, 33648, 10497}, "REPEAT is used");
        });
    }

    void images() {
        forEach("images", [&](const json& img, const std::string& base) {
            const bool uri = string(img, "uri") != nullptr, view = index(img, "bufferView") != nullptr;
            if (uri && view) f_.warn(base, "image-source", "both a uri and a bufferView; the uri is used");
            if (!uri && !view) f_.warn(base, "image-source", "neither a uri nor a bufferView; the placeholder texture is used");
            if (view && !uri) {
                reference(img, "bufferView", "bufferViews", base, Severity::Warn, "the placeholder texture is used");
                if (!string(img, "mimeType")) f_.warn(at(base, "mimeType"), "image-source", "an image in a bufferView needs its mimeType; decoded by its content");
            }
            if (const json* mime = string(img, "mimeType"); mime && mime->get<std::string>() != "image/jpeg" && mime->get<std::string>() != "image/png")
                f_.warn(at(base, "mimeType"), "schema-enum", "\"" + mime->get<std::string>() + "\" is neither image/jpeg nor image/png; decoded by its content");
        });
    }

    void cameras() {
        forEach("cameras", [&](const json& c, const std::string& base) {
            const json* type = string(c, "type");
            if (!type || (type->get<std::string>() != "perspective" && type->get<std::string>() != "orthographic")) {
                f_.refuse(at(base, "type"), "camera-type", "a camera's type must be \"perspective\" or \"orthographic\"");
                return;
            }
            const std::string kind = type->get<std::string>();
            const json* params = object(c, kind.c_str());
            if (!params) {
                f_.refuse(at(base, kind), "camera-type", "a " + kind + " camera needs its " + kind + " object");
                return;
            }
            const std::string pb = at(base, kind);
            const double znear = number(*params, "znear") ? number(*params, "znear")->get<double>() : -1.0;
            if (kind == "perspective") {
                const json* yfov = number(*params, "yfov");
                if (!yfov || !(yfov->get<double>() > 0.0 && yfov->get<double>() < kPi))
                    f_.refuse(at(pb, "yfov"), "camera-perspective", "the vertical field of view must be in (0, pi) radians");
                if (!(znear > 0.0)) f_.refuse(at(pb, "znear"), "camera-perspective", "znear must be greater than 0");
                if (const json* zfar = number(*params, "zfar"); zfar && !(zfar->get<double>() > znear))
                    f_.warn(at(pb, "zfar"), "camera-perspective", "zfar must be greater than znear; ignored (Facet renders to infinity)");
                if (const json* aspect = number(*params, "aspectRatio"); aspect && !(aspect->get<double>() > 0.0))
                    f_.warn(at(pb, "aspectRatio"), "camera-perspective", "the aspect ratio must be positive; the viewport's is used");
            } else {
                for (const char* key : {"xmag", "ymag"})
                    if (const json* mag = number(*params, key); !mag || mag->get<double>() == 0.0)
                        f_.warn(at(pb, key), "camera-orthographic", std::string(key) + " must be a non-zero number");
                const json* zfar = number(*params, "zfar");
                if (!(znear >= 0.0) || !zfar || !(zfar->get<double>() > znear))
                    f_.warn(pb, "camera-orthographic", "needs 0 <= znear < zfar");
            }
        });
    }

    const json* punctualLights() const {
        const json* ext = object(doc_, "extensions");
        const json* lights = ext ? object(*ext, "KHR_lights_punctual") : nullptr;
        return lights ? array(*lights, "lights") : nullptr;
    }

    void lights() {
        const json* all = punctualLights();
        if (!all) return;
        for (std::size_t i = 0; i < all->size(); ++i) {
            if (!(*all)[i].is_object()) continue;
            const json& l = (*all)[i];
            const std::string base = at("/extensions/KHR_lights_punctual/lights", i);
            const json* type = string(l, "type");
            const std::string kind = type ? type->get<std::string>() : "";
            if (kind != "point" && kind != "spot" && kind != "directional") {
                f_.refuse(at(base, "type"), "light-type", "a light's type must be \"point\", \"spot\" or \"directional\"");
                continue;
            }
            if (const json* intensity = number(l, "intensity"); intensity && intensity->get<double>() < 0.0)
                f_.warn(at(base, "intensity"), "light-intensity", "a negative intensity; 0 is used");
            if (const json* range = number(l, "range"); range && !(range->get<double>() > 0.0))
                f_.warn(at(base, "range"), "light-range", "the range must be positive; the light is unlimited");
            if (const json* color = array(l, "color")) {
                bool inRange = color->size() == 3;
                for (const json& c : *color) inRange &= c.is_number() && c.get<double>() >= 0.0 && c.get<double>() <= 1.0;
                if (!inRange) f_.warn(at(base, "color"), "light-color", "a color is 3 numbers in [0, 1]; clamped (white if malformed)");
            }
            if (kind == "spot") {
                const json* spot = object(l, "spot");
                const double inner = spot && number(*spot, "innerConeAngle") ? number(*spot, "innerConeAngle")->get<double>() : 0.0;
                const double outer = spot && number(*spot, "outerConeAngle") ? number(*spot, "outerConeAngle")->get<double>() : kPi / 4;
                if (!(inner >= 0.0 && inner < outer && outer <= kPi / 2))
                    f_.warn(at(base, "spot"), "light-spot-cones", "needs 0 <= innerConeAngle < outerConeAngle <= pi/2 (" + std::to_string(inner) + ", " +
                                                                      std::to_string(outer) + "); clamped into that order");
            } else if (l.contains("range") && kind == "directional") {
                f_.info(at(base, "range"), "light-range", "a directional light has no range; ignored");
            }
        }
    }

    void nodes() {
        forEach("nodes", [&](const json& n, const std::string& base) {
            if (const json* children = array(n, "children")) {
                if (children->empty()) f_.warn(at(base, "children"), "schema-min-items", "an empty array; treated as absent");
                for (std::size_t c = 0; c < children->size(); ++c)
                    if ((*children)[c].is_number_unsigned() && (*children)[c].get<std::uint64_t>() >= count("nodes"))
                        f_.refuse(at(at(base, "children"), c), "reference-range", "node " + std::to_string((*children)[c].get<std::uint64_t>()) +
                                                                                    " does not exist (the file has " + std::to_string(count("nodes")) + ")");
            }
            reference(n, "mesh", "meshes", base, Severity::Refuse);
            reference(n, "camera", "cameras", base, Severity::Refuse);
            reference(n, "skin", "skins", base, Severity::Refuse);
            if (n.contains("matrix") && (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
                f_.warn(base, "node-matrix-and-trs", "both a matrix and translation/rotation/scale; the matrix is used");
            if (const json* matrix = array(n, "matrix"); matrix && matrix->size() != 16)
                f_.warn(at(base, "matrix"), "node-matrix-and-trs", "a matrix has 16 numbers; ignored");
            if (const json* r = array(n, "rotation"); r && r->size() == 4) {
                double len2 = 0.0;
                bool numbers = true;
                for (const json& c : *r) {
                    numbers &= c.is_number();
                    if (c.is_number()) len2 += c.get<double>() * c.get<double>();
                }
                // The validator's tolerance for a unit quaternion is a length within 0.000005 of 1 in single
                // precision; 1e-3 here, as Facet's own scene format, so that float round-off never warns.
                if (numbers && std::abs(std::sqrt(len2) - 1.0) > 1e-3)
                    f_.warn(at(base, "rotation"), "node-rotation-unit", "the quaternion's length is " + std::to_string(std::sqrt(len2)) + "; normalised");
            }
            if (const json* ext = object(n, "extensions"))
                if (const json* light = object(*ext, "KHR_lights_punctual"))
                    if (const json* li = index(*light, "light"); li) {
                        const json* all_lights = punctualLights();
                        const std::size_t count_ = all_lights ? all_lights->size() : 0;
                        if (li->get<std::uint64_t>() >= count_)
                            f_.refuse(at(base, "extensions/KHR_lights_punctual/light"), "reference-range",
                                      "light " + std::to_string(li->get<std::uint64_t>()) + " does not exist (the file has " + std::to_string(count_) + ")");
                    }
        });
    }

    void scenes() {
        const json& all = list("scenes");
        if (const json* s = index(doc_, "scene"); s && s->get<std::uint64_t>() >= all.size())
            f_.refuse("/scene", "reference-range", "scene " + std::to_string(s->get<std::uint64_t>()) + " does not exist (the file has " +
                                                       std::to_string(all.size()) + ")");
        std::vector<bool> isChild(count("nodes"), false);
        for (const json& n : list("nodes"))
            if (n.is_object())
                if (const json* children = array(n, "children"))
                    for (const json& c : *children)
                        if (c.is_number_unsigned() && c.get<std::uint64_t>() < isChild.size()) isChild[c.get<std::uint64_t>()] = true;
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (!all[i].is_object()) continue;
            const std::string base = at("/scenes", i);
            const json* roots = array(all[i], "nodes");
            if (!roots) continue;
            if (roots->empty()) f_.warn(at(base, "nodes"), "schema-min-items", "an empty array; the scene is empty");
            for (std::size_t r = 0; r < roots->size(); ++r) {
                const json& v = (*roots)[r];
                if (!v.is_number_unsigned()) continue;
                const auto node = v.get<std::uint64_t>();
                if (node >= isChild.size())
                    f_.refuse(at(at(base, "nodes"), r), "reference-range", "node " + std::to_string(node) + " does not exist (the file has " +
                                                                                std::to_string(isChild.size()) + ")");
                else if (isChild[node])
                    f_.refuse(at(at(base, "nodes"), r), "node-scene-root", "node " + std::to_string(node) +
                                                                                " is listed as a root but is another node's child");
            }
        }
    }

    // Where each supported extension may appear (JSON pointer patterns with '*' for an index).
    static bool allowedAt(const std::string& name, const std::string& owner) {
        auto matches = [&](std::initializer_list<const char*> patterns) {
            for (const char* p : patterns) {
                std::size_t i = 0, j = 0;
                const std::string pattern = p;
                bool ok = true;
                while (ok && i < pattern.size() && j <= owner.size()) {
                    if (pattern[i] == '*') {
                        const std::size_t start = j;
                        while (j < owner.size() && std::isdigit(static_cast<unsigned char>(owner[j]))) ++j;
                        ok = j > start;
                        ++i;
                    } else {
                        ok = j < owner.size() && owner[j] == pattern[i];
                        ++i;
                        ++j;
                    }
                }
                if (ok && i == pattern.size() && j == owner.size()) return true;
            }
            return false;
        };
        if (name == "KHR_lights_punctual") return matches({"", "/nodes/*"});
        if (name == "KHR_materials_emissive_strength") return matches({"/materials/*"});
        if (name == "KHR_texture_transform")
            return matches({"/materials/*/pbrMetallicRoughness/baseColorTexture", "/materials/*/pbrMetallicRoughness/metallicRoughnessTexture",
                            "/materials/*/normalTexture", "/materials/*/occlusionTexture", "/materials/*/emissiveTexture"});
        return true;  // unknown to Facet: where it may appear is the extension's business
    }

    void extensionObjects(const json& value, const std::string& pointer, const std::set<std::string>& used, std::set<std::string>& undeclared) {
        if (value.is_object()) {
            if (const json* ext = object(value, "extensions")) {
                for (auto it = ext->begin(); it != ext->end(); ++it) {
                    const std::string ep = at(at(pointer, "extensions"), it.key());
                    if (!used.count(it.key()) && undeclared.insert(it.key()).second)
                        f_.warn(ep, "extension-undeclared", it.key() + " is used but not listed in extensionsUsed" +
                                                                (isSupported(it.key()) ? "; read anyway" : "; ignored"));
                    if (isSupported(it.key()) && !allowedAt(it.key(), pointer))
                        f_.warn(ep, "extension-misplaced", it.key() + " does not belong here; ignored");
                }
            }
            for (auto it = value.begin(); it != value.end(); ++it)
                if (it.key() != "extensions" && it.key() != "extras") extensionObjects(*it, at(pointer, it.key()), used, undeclared);
        } else if (value.is_array()) {
            for (std::size_t i = 0; i < value.size(); ++i) extensionObjects(value[i], at(pointer, i), used, undeclared);
        }
    }

    bool isSupported(const std::string& name) const { return context_.supportedExtensions && context_.supportedExtensions->count(name); }

    void extensions() {
        std::set<std::string> used, required;
        if (const json* u = array(doc_, "extensionsUsed"))
            for (const json& e : *u)
                if (e.is_string()) used.insert(e.get<std::string>());
        if (const json* r = array(doc_, "extensionsRequired"))
            for (std::size_t i = 0; i < r->size(); ++i) {
                if (!(*r)[i].is_string()) continue;
                const std::string name = (*r)[i].get<std::string>();
                required.insert(name);
                if (!isSupported(name))
                    f_.refuse(at("/extensionsRequired", i), "extension-required-unsupported", "the file requires " + name + ", which Facet does not support");
                if (!used.count(name)) f_.warn(at("/extensionsRequired", i), "extension-required-not-used", name + " is required but not listed in extensionsUsed");
            }
        if (const json* u = array(doc_, "extensionsUsed"))
            for (std::size_t i = 0; i < u->size(); ++i)
                if ((*u)[i].is_string() && !isSupported((*u)[i].get<std::string>()) && !required.count((*u)[i].get<std::string>()))
                    f_.warn(at("/extensionsUsed", i), "extension-unsupported", (*u)[i].get<std::string>() + " is not supported; ignored");
        std::set<std::string> undeclared;
        extensionObjects(doc_, "", used, undeclared);
    }

    void unsupported() {
        if (const std::size_t n = count("animations"))
            f_.warn("/animations", "unsupported-animation", std::to_string(n) + " animation" + (n > 1 ? "s" : "") + " dropped: Facet does not play glTF animations");
        if (const std::size_t n = count("skins"))
            f_.warn("/skins", "unsupported-skin", std::to_string(n) + " skin" + (n > 1 ? "s" : "") + " dropped: skinned meshes are drawn in their bind pose");
        std::size_t morphed = 0, orthographic = 0;
        std::string firstMorph, firstOrtho;
        const json& meshes = list("meshes");
        for (std::size_t m = 0; m < meshes.size(); ++m)
            if (meshes[m].is_object())
                if (const json* prims = array(meshes[m], "primitives"))
                    for (std::size_t p = 0; p < prims->size(); ++p)
                        if ((*prims)[p].is_object() && array((*prims)[p], "targets") && !array((*prims)[p], "targets")->empty()) {
                            if (!morphed++) firstMorph = at(at(at(at("/meshes", m), "primitives"), p), "targets");
                        }
        if (morphed)
            f_.warn(firstMorph, "unsupported-morph-targets", "morph targets of " + std::to_string(morphed) + " primitive" + (morphed > 1 ? "s" : "") +
                                                                  " dropped: the base meshes are imported");
        const json& cams = list("cameras");
        for (std::size_t c = 0; c < cams.size(); ++c)
            if (cams[c].is_object() && string(cams[c], "type") && string(cams[c], "type")->get<std::string>() == "orthographic")
                if (!orthographic++) firstOrtho = at("/cameras", c);
        if (orthographic)
            f_.warn(firstOrtho, "unsupported-orthographic-camera", std::to_string(orthographic) + " orthographic camera" + (orthographic > 1 ? "s" : "") +
                                                                        " dropped: Facet renders perspective cameras only");
    }
};

}  // namespace

int componentsOf(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

void validateDocument(const json& doc, const DocumentContext& context, Findings& findings) {
    if (!doc.is_object()) {
        findings.refuse("", "json-syntax", "the document is not a JSON object");
        return;
    }
    Validator(doc, context, findings).run();
}

void validateData(const tinygltf::Model& model, Findings& findings) {
    // Each accessor a mesh primitive reads as an attribute, once. The specification asks for exact bounds; they are
    // compared in float, with a relative tolerance of 1e-6 for writers that printed them with fewer digits.
    std::set<int> seen;
    for (const tinygltf::Mesh& mesh : model.meshes)
        for (const tinygltf::Primitive& p : mesh.primitives)
            for (const auto& [name, accessor] : p.attributes) {
                if (!seen.insert(accessor).second || accessor < 0 || std::size_t(accessor) >= model.accessors.size()) continue;
                const tinygltf::Accessor& a = model.accessors[std::size_t(accessor)];
                const std::string pointer = "/accessors/" + std::to_string(accessor);
                const int components = componentsOf(a.type == TINYGLTF_TYPE_SCALAR ? "SCALAR" : a.type == TINYGLTF_TYPE_VEC2 ? "VEC2"
                                                    : a.type == TINYGLTF_TYPE_VEC3 ? "VEC3" : a.type == TINYGLTF_TYPE_VEC4 ? "VEC4" : "");
                if (components == 0) continue;
                if (name == "POSITION" && (a.minValues.empty() || a.maxValues.empty()))
                    findings.warn(pointer, "accessor-position-bounds", "a POSITION accessor must give min and max; computed from the data");
                if (a.minValues.size() != std::size_t(components) && a.maxValues.size() != std::size_t(components)) continue;
                auto values = readFloats(model, accessor, components, "", pointer);
                if (!values) continue;  // the mesh import reports unreadable accessors
                std::vector<float> lo(std::size_t(components), INFINITY), hi(std::size_t(components), -INFINITY);
                for (std::size_t i = 0; i < values->size(); ++i) {
                    const std::size_t c = i % std::size_t(components);
                    lo[c] = std::min(lo[c], (*values)[i]);
                    hi[c] = std::max(hi[c], (*values)[i]);
                }
                auto compare = [&](const std::vector<double>& declared, const std::vector<float>& actual, const char* which) {
                    if (declared.size() != actual.size()) return;
                    for (std::size_t c = 0; c < declared.size(); ++c) {
                        const double d = double(float(declared[c])), v = double(actual[c]);
                        if (std::abs(d - v) > 1e-6 * std::max(1.0, std::abs(v))) {
                            findings.warn(pointer + "/" + which + "/" + std::to_string(c), "accessor-min-max",
                                          "declared " + std::to_string(declared[c]) + " but the data's " + which + " is " + std::to_string(v) +
                                              "; the data is used");
                            return;
                        }
                    }
                };
                compare(a.minValues, lo, "min");
                compare(a.maxValues, hi, "max");
            }
}

}  // namespace facet::content::gltf
