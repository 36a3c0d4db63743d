// Schema type checks (see GltfTypeCheck.hpp). The tables list the glTF 2.0 properties that the importer uses,
// with the JSON type the schema gives them (glTF 2.0 specification, section 5 "Properties Reference").
#include <cstdint>
#include <initializer_list>

#include <nlohmann/json.hpp>

#include "GltfTypeCheck.hpp"

namespace facet::content::gltf {
namespace {

using json = nlohmann::json;

enum class Type { Index, Number, String, Bool, Object, Array, NumberArray, IndexArray, ObjectArray, IndexMap };

struct Shape;
struct Field {
    std::string_view name;
    Type type;
    const Shape* shape = nullptr;  // Object / ObjectArray: the layout of the object(s)
};
struct Shape {
    std::initializer_list<Field> fields;
};

const Shape kTextureTransform{{{"offset", Type::NumberArray}, {"rotation", Type::Number}, {"scale", Type::NumberArray},
                               {"texCoord", Type::Index}}};
const Shape kTextureInfoExtensions{{{"KHR_texture_transform", Type::Object, &kTextureTransform}}};
const Shape kTextureInfo{{{"index", Type::Index}, {"texCoord", Type::Index}, {"scale", Type::Number},
                          {"strength", Type::Number}, {"extensions", Type::Object, &kTextureInfoExtensions}}};
const Shape kPbr{{{"baseColorFactor", Type::NumberArray}, {"metallicFactor", Type::Number}, {"roughnessFactor", Type::Number},
                  {"baseColorTexture", Type::Object, &kTextureInfo}, {"metallicRoughnessTexture", Type::Object, &kTextureInfo}}};
const Shape kEmissiveStrength{{{"emissiveStrength", Type::Number}}};
const Shape kMaterialExtensions{{{"KHR_materials_emissive_strength", Type::Object, &kEmissiveStrength}}};
const Shape kMaterial{{{"name", Type::String}, {"pbrMetallicRoughness", Type::Object, &kPbr},
                       {"normalTexture", Type::Object, &kTextureInfo}, {"occlusionTexture", Type::Object, &kTextureInfo},
                       {"emissiveTexture", Type::Object, &kTextureInfo}, {"emissiveFactor", Type::NumberArray},
                       {"alphaMode", Type::String}, {"alphaCutoff", Type::Number}, {"doubleSided", Type::Bool},
                       {"extensions", Type::Object, &kMaterialExtensions}}};
const Shape kPrimitive{{{"attributes", Type::IndexMap}, {"indices", Type::Index}, {"material", Type::Index},
                        {"mode", Type::Index}, {"targets", Type::Array}}};
const Shape kMesh{{{"name", Type::String}, {"primitives", Type::ObjectArray, &kPrimitive}, {"weights", Type::NumberArray}}};
const Shape kLightRef{{{"light", Type::Index}}};
const Shape kNodeExtensions{{{"KHR_lights_punctual", Type::Object, &kLightRef}}};
const Shape kNode{{{"name", Type::String}, {"children", Type::IndexArray}, {"mesh", Type::Index}, {"camera", Type::Index},
                   {"skin", Type::Index}, {"matrix", Type::NumberArray}, {"translation", Type::NumberArray},
                   {"rotation", Type::NumberArray}, {"scale", Type::NumberArray},
                   {"extensions", Type::Object, &kNodeExtensions}}};
const Shape kScene{{{"name", Type::String}, {"nodes", Type::IndexArray}}};
const Shape kSparseIndices{{{"bufferView", Type::Index}, {"byteOffset", Type::Index}, {"componentType", Type::Index}}};
const Shape kSparseValues{{{"bufferView", Type::Index}, {"byteOffset", Type::Index}}};
const Shape kSparse{{{"count", Type::Index}, {"indices", Type::Object, &kSparseIndices}, {"values", Type::Object, &kSparseValues}}};
const Shape kAccessor{{{"bufferView", Type::Index}, {"byteOffset", Type::Index}, {"componentType", Type::Index},
                       {"normalized", Type::Bool}, {"count", Type::Index}, {"type", Type::String},
                       {"max", Type::NumberArray}, {"min", Type::NumberArray}, {"sparse", Type::Object, &kSparse}}};
const Shape kBufferView{{{"buffer", Type::Index}, {"byteOffset", Type::Index}, {"byteLength", Type::Index},
                         {"byteStride", Type::Index}, {"target", Type::Index}}};
const Shape kBuffer{{{"uri", Type::String}, {"byteLength", Type::Index}}};
const Shape kImage{{{"uri", Type::String}, {"mimeType", Type::String}, {"bufferView", Type::Index}}};
const Shape kTexture{{{"sampler", Type::Index}, {"source", Type::Index}}};
const Shape kPerspective{{{"yfov", Type::Number}, {"znear", Type::Number}, {"zfar", Type::Number}, {"aspectRatio", Type::Number}}};
const Shape kCamera{{{"type", Type::String}, {"perspective", Type::Object, &kPerspective}, {"orthographic", Type::Object}}};
const Shape kSpot{{{"innerConeAngle", Type::Number}, {"outerConeAngle", Type::Number}}};
const Shape kLight{{{"type", Type::String}, {"color", Type::NumberArray}, {"intensity", Type::Number},
                    {"range", Type::Number}, {"spot", Type::Object, &kSpot}}};
const Shape kLights{{{"lights", Type::ObjectArray, &kLight}}};
const Shape kRootExtensions{{{"KHR_lights_punctual", Type::Object, &kLights}}};
const Shape kRoot{{{"scene", Type::Index}, {"scenes", Type::ObjectArray, &kScene}, {"nodes", Type::ObjectArray, &kNode},
                   {"meshes", Type::ObjectArray, &kMesh}, {"materials", Type::ObjectArray, &kMaterial},
                   {"accessors", Type::ObjectArray, &kAccessor}, {"bufferViews", Type::ObjectArray, &kBufferView},
                   {"buffers", Type::ObjectArray, &kBuffer}, {"images", Type::ObjectArray, &kImage},
                   {"textures", Type::ObjectArray, &kTexture}, {"cameras", Type::ObjectArray, &kCamera},
                   {"extensionsUsed", Type::Array}, {"extensionsRequired", Type::Array},
                   {"extensions", Type::Object, &kRootExtensions}}};

const char* expected(Type t) {
    switch (t) {
        case Type::Index: return "a non-negative integer";
        case Type::Number: return "a number";
        case Type::String: return "a string";
        case Type::Bool: return "true or false";
        case Type::Object: return "an object";
        case Type::Array: return "an array";
        case Type::NumberArray: return "an array of numbers";
        case Type::IndexArray: return "an array of non-negative integers";
        case Type::ObjectArray: return "an array of objects";
        case Type::IndexMap: return "an object of non-negative integers";
    }
    return "?";
}

std::string found(const json& j) {
    if (j.is_number_integer() && !j.is_number_unsigned()) return "the negative integer " + j.dump();
    return std::string(j.is_object() ? "an object" : j.is_array() ? "an array" : j.is_string() ? "a string"
                       : j.is_boolean() ? "a boolean" : j.is_null() ? "null" : "a number");
}

bool isIndex(const json& j) { return j.is_number_unsigned(); }

bool matches(const json& j, Type t) {
    auto all = [&](auto pred) {
        for (const json& e : j)
            if (!pred(e)) return false;
        return true;
    };
    switch (t) {
        case Type::Index: return isIndex(j);
        case Type::Number: return j.is_number();
        case Type::String: return j.is_string();
        case Type::Bool: return j.is_boolean();
        case Type::Object: return j.is_object();
        case Type::Array: return j.is_array();
        case Type::NumberArray: return j.is_array() && all([](const json& e) { return e.is_number(); });
        case Type::IndexArray: return j.is_array() && all(isIndex);
        case Type::ObjectArray: return j.is_array() && all([](const json& e) { return e.is_object(); });
        case Type::IndexMap: return j.is_object() && all(isIndex);
    }
    return false;
}

void check(const json& object, const Shape& shape, const std::string& path, Findings& out) {
    for (const Field& f : shape.fields) {
        auto it = object.find(std::string(f.name));
        if (it == object.end()) continue;
        const std::string at = path + "/" + std::string(f.name);
        if (!matches(*it, f.type)) {
            std::string what = found(*it);
            if (f.type == Type::NumberArray || f.type == Type::IndexArray || f.type == Type::ObjectArray) {
                if (it->is_array()) what = "an array with other elements";
            } else if (f.type == Type::IndexMap && it->is_object()) {
                what = "an object with other values";
            }
            out.warn(at, "schema-type", "expected " + std::string(expected(f.type)) + ", found " + what + "; ignored (the default applies)");
            continue;
        }
        if (!f.shape) continue;
        if (f.type == Type::Object) {
            check(*it, *f.shape, at, out);
        } else {
            for (std::size_t i = 0; i < it->size(); ++i) check((*it)[i], *f.shape, at + "/" + std::to_string(i), out);
        }
    }
}

}  // namespace

void checkJsonTypes(const json& doc, Findings& findings) {
    if (doc.is_object()) check(doc, kRoot, "", findings);
}

std::string oversizedDataUri(const json& doc, std::size_t maxBytes) {
    if (!doc.is_object()) return {};
    for (const char* array : {"buffers", "images"}) {
        auto it = doc.find(array);
        if (it == doc.end() || !it->is_array()) continue;
        for (std::size_t i = 0; i < it->size(); ++i) {
            const json& entry = (*it)[i];
            if (!entry.is_object()) continue;
            auto uri = entry.find("uri");
            if (uri != entry.end() && uri->is_string() && uri->get_ref<const std::string&>().starts_with("data:") &&
                uri->get_ref<const std::string&>().size() > maxBytes)
                return "/" + std::string(array) + "/" + std::to_string(i) + "/uri";
        }
    }
    return {};
}

}  // namespace facet::content::gltf
