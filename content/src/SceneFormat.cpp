// Scene JSON reader and writer, both driven by component reflection (ecs/Reflection.hpp): every serialised
// reflected component can appear in a scene with no code here.
// Reading happens in two phases: parse + validate every entity into records, then create entities. A bad file
// therefore leaves the registry untouched. Floats are written with the fewest digits that read back as the same
// float, so saved files stay readable and the round trip is exact.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>

#include <facet/content/SceneFormat.hpp>
#include <facet/core/File.hpp>
#include <facet/ecs/Hierarchy.hpp>

#include <facet/content/GltfImporter.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Reflection.hpp>

namespace facet::content {
namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;  // written files keep declaration order

struct Range {
    float min, max;
};
Range rangeOf(const ecs::FieldInfo& f) { return {f.hints.min, f.hints.max}; }

std::string typeName(const json& j) { return j.type_name(); }

// ---------------------------------------------------------------------------------------------------- reading

struct FieldReader {
    const json& object;
    std::string path;  // JSON pointer of `object`
    const std::string& file;
    const std::filesystem::path& contentRoot;
    AssetCache& assets;
    std::optional<core::Error> error;
    std::vector<std::string> known;

    const json* find(std::string_view name) {
        known.emplace_back(name);
        if (error) return nullptr;
        auto it = object.find(std::string(name));
        return it == object.end() ? nullptr : &*it;
    }
    // Asset errors name the asset file; re-home them on the scene file and field, keeping the asset's path.
    void assetFailed(core::Error e) {
        if (error) return;
        if (!e.file.empty() && e.file != file) e.message += " ('" + e.file + "')";
        e.file = file;
        error = std::move(e);
    }
    void failAt(std::string_view name, std::string message) {
        if (!error) error = core::Error{file, path + "/" + std::string(name), std::move(message)};
    }
    bool readFloat(std::string_view name, const json& j, float& out, Range range) {
        if (!j.is_number()) {
            failAt(name, "expected a number, found " + typeName(j));
            return false;
        }
        const double d = j.get<double>();
        const auto f = static_cast<float>(d);
        if (!std::isfinite(d) || !std::isfinite(f)) {
            failAt(name, "number is not finite as a 32-bit float");
            return false;
        }
        if (f < range.min || f > range.max) {
            failAt(name, "value " + std::to_string(f) + " is outside [" + std::to_string(range.min) + ", " +
                             std::to_string(range.max) + "]");
            return false;
        }
        out = f;
        return true;
    }
    template <int N>
    bool readArray(std::string_view name, const json& j, float* out, Range range) {
        if (!j.is_array() || j.size() != N) {
            failAt(name, "expected an array of " + std::to_string(N) + " numbers, found " +
                             (j.is_array() ? "an array of " + std::to_string(j.size()) : typeName(j)));
            return false;
        }
        for (int i = 0; i < N; ++i)
            if (!readFloat(std::string(name) + "/" + std::to_string(i), j[std::size_t(i)], out[i], range)) return false;
        return true;
    }

    void operator()(std::string_view name, float& v, Range range) {
        if (const json* j = find(name)) readFloat(name, *j, v, range);
    }
    void operator()(std::string_view name, vec3& v, Range range) {
        if (const json* j = find(name)) readArray<3>(name, *j, &v.x, range);
    }
    void operator()(std::string_view name, vec4& v, Range range) {
        if (const json* j = find(name)) readArray<4>(name, *j, &v.x, range);
    }
    void operator()(std::string_view name, quat& q, Range range) {
        const json* j = find(name);
        float xyzw[4];
        if (!j || !readArray<4>(name, *j, xyzw, range)) return;
        const quat read(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
        const float len = glm::length(read);
        if (!(len > 1e-6f)) return failAt(name, "rotation quaternion has zero length");
        if (std::abs(len - 1.0f) > 1e-3f) return failAt(name, "rotation quaternion is not unit length (" + std::to_string(len) + ")");
        q = read;
    }
    void operator()(std::string_view name, bool& v) {
        const json* j = find(name);
        if (!j) return;
        if (!j->is_boolean()) return failAt(name, "expected true or false, found " + typeName(*j));
        v = j->get<bool>();
    }
    void readEnum(std::string_view name, int& v, const std::vector<std::string>& names) {
        const json* j = find(name);
        if (!j) return;
        std::string expected;
        for (std::size_t i = 0; i < names.size(); ++i) expected += (i ? ", \"" : "\"") + names[i] + "\"";
        if (!j->is_string()) return failAt(name, "expected one of " + expected + ", found " + typeName(*j));
        const std::string s = j->get<std::string>();
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == s) {
                v = int(i);
                return;
            }
        failAt(name, "unknown value \"" + s + "\", expected one of " + expected);
    }
    void operator()(std::string_view name, std::string& v) {
        const json* j = find(name);
        if (!j) return;
        if (!j->is_string()) return failAt(name, "expected a string, found " + typeName(*j));
        v = j->get<std::string>();
    }
    void operator()(std::string_view name, int& v, Range range) {
        const json* j = find(name);
        if (!j) return;
        if (!j->is_number_integer()) return failAt(name, "expected an integer, found " + typeName(*j));
        const auto i = j->get<std::int64_t>();
        if (double(i) < double(range.min) || double(i) > double(range.max))
            return failAt(name, "value " + std::to_string(i) + " is outside [" + std::to_string(std::int64_t(range.min)) + ", " +
                                    std::to_string(std::int64_t(range.max)) + "]");
        v = int(i);
    }
    void readMesh(std::string_view name, MeshHandle& out) {
        const json* j = find(name);
        if (!j) return;
        if (!j->is_string()) return failAt(name, "expected a mesh path or builtin:<name>, found " + typeName(*j));
        auto handle = assets.loadMesh(j->get<std::string>(), contentRoot, path + "/" + std::string(name));
        if (!handle) return assetFailed(handle.error());
        out = *handle;
    }
    void readTexture(std::string_view name, TextureHandle& out, ColorSpace colorSpace) {
        const json* j = find(name);
        if (!j) return;
        if (j->is_object()) return readProcedural(name, *j, out, colorSpace);
        if (!j->is_string()) return failAt(name, "expected an image path or {\"procedural\": {...}}, found " + typeName(*j));
        auto handle = assets.loadTexture(j->get<std::string>(), contentRoot, colorSpace, path + "/" + std::string(name));
        if (!handle) return assetFailed(handle.error());
        out = *handle;
    }

    // {"procedural": {"pattern": "fbm", "scale": 8, "octaves": 5, "low": [..], "high": [..], ...}}
    void readProcedural(std::string_view name, const json& j, TextureHandle& out, ColorSpace colorSpace) {
        const std::string at = path + "/" + std::string(name);
        auto params = j.find("procedural");
        if (params == j.end() || !params->is_object() || j.size() != 1)
            return failAt(name, "expected {\"procedural\": {...}}");
        FieldReader sub{*params, at + "/procedural", file, contentRoot, assets, std::nullopt, {}};
        ProceduralTexture p;
        int pattern = int(p.pattern);
        sub.readEnum("pattern", pattern, {"noise", "fbm", "checker", "stripes", "circles", "shapes"});
        p.pattern = ProceduralTexture::Pattern(pattern);
        sub("resolution", p.resolution, Range{8, 4096});
        sub("scale", p.scale, Range{1, 256});
        sub("octaves", p.octaves, Range{1, 12});
        sub("radius", p.radius, Range{1e-4f, 0.5f});
        sub("edge", p.edge, Range{1e-4f, 0.5f});
        int seed = int(p.seed);
        sub("seed", seed, Range{0, 1e9f});
        p.seed = std::uint32_t(seed);
        sub("low", p.low, Range{0, 1});
        sub("high", p.high, Range{0, 1});
        if (const json* shapes = sub.find("shapes")) sub.readShapes(*shapes, p.shapes);
        sub.rejectUnknownKeys();
        if (sub.error) {
            if (!error) error = sub.error;
            return;
        }
        auto handle = assets.proceduralTexture(p, colorSpace, at);
        if (!handle) return assetFailed(handle.error());
        out = *handle;
    }

    // {"offset": [u, v], "rotation": radians, "scale": [u, v], "texCoord": 0 | 1}, each optional.
    void readTextureTransform(std::string_view name, ecs::TextureTransform& out) {
        const json* j = find(name);
        if (!j) return;
        if (!j->is_object()) return failAt(name, "expected {\"offset\", \"rotation\", \"scale\", \"texCoord\"}, found " + typeName(*j));
        FieldReader sub{*j, path + "/" + std::string(name), file, contentRoot, assets, std::nullopt, {}};
        ecs::TextureTransform t;
        if (const json* v = sub.find("offset")) sub.readArray<2>("offset", *v, &t.offset.x, Range{-1e6f, 1e6f});
        sub("rotation", t.rotation, Range{-1e6f, 1e6f});
        if (const json* v = sub.find("scale")) sub.readArray<2>("scale", *v, &t.scale.x, Range{-1e6f, 1e6f});
        sub("texCoord", t.texCoord, Range{0, 1});
        sub.rejectUnknownKeys();
        if (sub.error) {
            if (!error) error = sub.error;
            return;
        }
        out = t;
    }

    // "shapes": [{"kind": "circle", "center": [u, v], "radius": r, "op": "smoothUnion", "k": 0.05},
    //            {"kind": "box", "center": [u, v], "halfExtents": [x, y], "rounding": r, "op": "subtract"}, ...]
    void readShapes(const json& j, std::vector<SdfShape2D>& out) {
        if (!j.is_array() || j.empty() || j.size() > kMaxSdfShapes2D)
            return failAt("shapes", "expected an array of 1 to 16 shapes");
        for (std::size_t i = 0; i < j.size() && !error; ++i) {
            const std::string at = path + "/shapes/" + std::to_string(i);
            if (!j[i].is_object()) return failAt("shapes/" + std::to_string(i), "expected a shape object");
            FieldReader s{j[i], at, file, contentRoot, assets, std::nullopt, {}};
            SdfShape2D shape;
            int kind = 0, op = 0;
            s.readEnum("kind", kind, {"circle", "box"});
            shape.kind = SdfShape2D::Kind(kind);
            if (const json* v = s.find("center")) s.readArray<2>("center", *v, &shape.center.x, Range{-1, 1});
            if (shape.kind == SdfShape2D::Kind::Circle) {
                s("radius", shape.size.x, Range{1e-4f, 1});
                shape.size.y = shape.size.x;
            } else {
                if (const json* v = s.find("halfExtents")) s.readArray<2>("halfExtents", *v, &shape.size.x, Range{1e-4f, 1});
                s("rounding", shape.rounding, Range{0, 1});
            }
            s.readEnum("op", op, {"union", "subtract", "intersect", "smoothUnion", "smoothSubtract", "smoothIntersect"});
            shape.op = SdfShape2D::Op(op);
            s("k", shape.k, Range{1e-4f, 0.5f});
            s.rejectUnknownKeys();
            if (s.error) error = s.error;
            out.push_back(shape);
        }
    }

    // Reads every reflected field of `info` present in the object into `value`.
    void readComponent(const ecs::ComponentInfo& info, void* value) {
        for (const ecs::FieldInfo& f : info.fields) {
            ecs::visitField(f, value, [&](auto& v) {
                using T = std::remove_cvref_t<decltype(v)>;
                if constexpr (std::is_same_v<T, MeshHandle>) {
                    readMesh(f.name, v);
                } else if constexpr (std::is_same_v<T, TextureHandle>) {
                    readTexture(f.name, v, f.hints.srgb ? ColorSpace::Srgb : ColorSpace::Linear);
                } else if constexpr (std::is_same_v<T, ecs::TextureTransform>) {
                    readTextureTransform(f.name, v);
                } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
                    (*this)(f.name, v);
                } else if constexpr (std::is_same_v<T, int>) {
                    if (f.kind == ecs::FieldKind::Enum)
                        readEnum(f.name, v, f.enumNames);
                    else
                        (*this)(f.name, v, rangeOf(f));
                } else {
                    (*this)(f.name, v, rangeOf(f));
                }
            });
        }
        rejectUnknownKeys();
    }

    // After describe(): every key of the object must be a known field.
    void rejectUnknownKeys() {
        if (error) return;
        for (auto it = object.begin(); it != object.end(); ++it) {
            if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
            std::string list;
            for (std::size_t i = 0; i < known.size(); ++i) list += (i ? ", " : "") + known[i];
            failAt(it.key(), "unknown field (expected one of: " + list + ")");
            return;
        }
    }
};

// A component value built while parsing, before any entity exists.
class ComponentValue {
public:
    explicit ComponentValue(ecs::ComponentId id) : type_(&ecs::componentType(id)) {
        storage_ = ::operator new(std::max<std::size_t>(type_->size, 1), std::align_val_t(std::max<std::size_t>(type_->align, 16)));
        type_->construct(storage_);
    }
    ComponentValue(ComponentValue&& o) noexcept : type_(o.type_), storage_(std::exchange(o.storage_, nullptr)) {}
    ComponentValue(const ComponentValue&) = delete;
    ~ComponentValue() {
        if (!storage_) return;
        type_->destroy(storage_);
        ::operator delete(storage_, std::align_val_t(std::max<std::size_t>(type_->align, 16)));
    }
    ecs::ComponentId id() const { return type_->id; }
    void* get() { return storage_; }
    // Copies the value into e's component (added when absent).
    void copyTo(ecs::Registry& r, ecs::Entity e) const {
        void* dst = r.emplaceRaw(e, type_->id);
        type_->destroy(dst);
        type_->copy(dst, storage_);
        r.markChanged(e, type_->id);
    }

private:
    const ecs::ComponentType* type_;
    void* storage_;
};

struct EntityRecord {
    std::optional<std::string> name;
    std::optional<std::int64_t> id;
    std::optional<json> parent;  // string (name) or integer (id)
    std::string pointer;
    std::vector<ComponentValue> components;
};

std::string knownComponentList() {
    std::string out;
    for (const auto& c : ecs::reflectedComponents())
        if (c.serialized) out += (out.empty() ? "" : ", ") + c.name;
    return out;
}

core::Expected<EntityRecord> readEntity(const json& j, const std::string& pointer, const std::string& file,
                                        const std::filesystem::path& root, AssetCache& assets) {
    if (!j.is_object()) return core::fail(file, pointer, "expected an entity object, found " + typeName(j));
    EntityRecord rec;
    rec.pointer = pointer;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const json& v = it.value();
        const std::string at = pointer + "/" + key;
        if (key == "name") {
            if (!v.is_string()) return core::fail(file, at, "expected a string, found " + typeName(v));
            rec.name = v.get<std::string>();
        } else if (key == "id") {
            if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
                return core::fail(file, at, "expected a non-negative integer id");
            rec.id = v.get<std::int64_t>();
        } else if (key == "parent") {
            if (!v.is_string() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
                return core::fail(file, at, "expected an entity name or a non-negative integer id, found " + typeName(v));
            rec.parent = v;
        } else if (key == "components") {
            if (!v.is_object()) return core::fail(file, at, "expected an object of components, found " + typeName(v));
            for (auto c = v.begin(); c != v.end(); ++c) {
                const std::string cat = at + "/" + c.key();
                const ecs::ComponentInfo* info = ecs::findReflected(c.key());
                if (!info || !info->serialized)
                    return core::fail(file, cat, "unknown component '" + c.key() + "' (known: " + knownComponentList() + ")");
                if (!c.value().is_object()) return core::fail(file, cat, "expected an object, found " + typeName(c.value()));
                ComponentValue value(info->id);
                FieldReader reader{c.value(), cat, file, root, assets, std::nullopt, {}};
                reader.readComponent(*info, value.get());
                if (reader.error) return std::unexpected(*reader.error);
                rec.components.push_back(std::move(value));
            }
        } else {
            return core::fail(file, at, "unknown entity field (expected name, id, parent, components)");
        }
    }
    return rec;
}

// ---------------------------------------------------------------------------------------------------- writing

// The shortest decimal that reads back as exactly `f`.
ojson floatJson(float f) {
    char buf[32];
    for (int precision = 6; precision <= 9; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, static_cast<double>(f));
        if (std::strtof(buf, nullptr) == f) break;
    }
    return ojson(std::strtod(buf, nullptr));
}

struct FieldWriter {
    ojson& object;
    const AssetCache& assets;
    const std::filesystem::path& sceneDir;
    std::optional<core::Error> error;

    void operator()(std::string_view name, float v, Range) { object[std::string(name)] = floatJson(v); }
    void operator()(std::string_view name, const vec3& v, Range) {
        object[std::string(name)] = ojson::array({floatJson(v.x), floatJson(v.y), floatJson(v.z)});
    }
    void operator()(std::string_view name, const vec4& v, Range) {
        object[std::string(name)] = ojson::array({floatJson(v.x), floatJson(v.y), floatJson(v.z), floatJson(v.w)});
    }
    void operator()(std::string_view name, const quat& q, Range) {
        object[std::string(name)] = ojson::array({floatJson(q.x), floatJson(q.y), floatJson(q.z), floatJson(q.w)});
    }
    void operator()(std::string_view name, bool v) { object[std::string(name)] = v; }
    void operator()(std::string_view name, const std::string& v) { object[std::string(name)] = v; }
    void writeProcedural(std::string_view name, const ProceduralTexture& p) {
        static const char* const kPatterns[] = {"noise", "fbm", "checker", "stripes", "circles", "shapes"};
        static const char* const kKinds[] = {"circle", "box"};
        static const char* const kOps[] = {"union", "subtract", "intersect", "smoothUnion", "smoothSubtract", "smoothIntersect"};
        ojson params = ojson::object();
        params["pattern"] = kPatterns[int(p.pattern)];
        params["resolution"] = p.resolution;
        params["scale"] = floatJson(p.scale);
        params["octaves"] = p.octaves;
        params["radius"] = floatJson(p.radius);
        params["edge"] = floatJson(p.edge);
        params["seed"] = p.seed;
        params["low"] = ojson::array({floatJson(p.low.r), floatJson(p.low.g), floatJson(p.low.b), floatJson(p.low.a)});
        params["high"] = ojson::array({floatJson(p.high.r), floatJson(p.high.g), floatJson(p.high.b), floatJson(p.high.a)});
        if (!p.shapes.empty()) {
            ojson shapes = ojson::array();
            for (const SdfShape2D& s : p.shapes) {
                ojson o = ojson::object();
                o["kind"] = kKinds[int(s.kind)];
                o["center"] = ojson::array({floatJson(s.center.x), floatJson(s.center.y)});
                if (s.kind == SdfShape2D::Kind::Circle) {
                    o["radius"] = floatJson(s.size.x);
                } else {
                    o["halfExtents"] = ojson::array({floatJson(s.size.x), floatJson(s.size.y)});
                    o["rounding"] = floatJson(s.rounding);
                }
                o["op"] = kOps[int(s.op)];
                o["k"] = floatJson(s.k);
                shapes.push_back(std::move(o));
            }
            params["shapes"] = std::move(shapes);
        }
        object[std::string(name)] = ojson::object({{"procedural", std::move(params)}});
    }

    void writeTextureTransform(std::string_view name, const ecs::TextureTransform& t) {
        object[std::string(name)] = ojson::object({{"offset", ojson::array({floatJson(t.offset.x), floatJson(t.offset.y)})},
                                                   {"rotation", floatJson(t.rotation)},
                                                   {"scale", ojson::array({floatJson(t.scale.x), floatJson(t.scale.y)})},
                                                   {"texCoord", t.texCoord}});
    }

    template <class Ref>
    void writeRef(std::string_view name, const Ref& handle) {
        if (handle.isNull()) return;
        if constexpr (std::is_same_v<Ref, TextureHandle>) {
            if (const TextureAsset* t = assets.texture(handle); t && t->procedural) return writeProcedural(name, *t->procedural);
        }
        auto uri = assets.uriFor(handle, sceneDir);
        if (!uri) {
            if (!error) error = core::Error{"", std::string(name), uri.error().message};
            return;
        }
        object[std::string(name)] = *uri;
    }
    void writeComponent(const ecs::ComponentInfo& info, const void* value) {
        for (const ecs::FieldInfo& f : info.fields) {
            ecs::visitField(f, value, [&](const auto& v) {
                using T = std::remove_cvref_t<decltype(v)>;
                if constexpr (std::is_same_v<T, MeshHandle> || std::is_same_v<T, TextureHandle>) {
                    writeRef(f.name, v);
                } else if constexpr (std::is_same_v<T, ecs::TextureTransform>) {
                    if (!v.isDefault()) writeTextureTransform(f.name, v);  // the common case stays out of the file
                } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
                    (*this)(f.name, v);
                } else if constexpr (std::is_same_v<T, int>) {
                    if (f.kind == ecs::FieldKind::Enum && v >= 0 && std::size_t(v) < f.enumNames.size())
                        object[f.name] = f.enumNames[std::size_t(v)];
                    else
                        object[f.name] = v;
                } else {
                    (*this)(f.name, v, rangeOf(f));
                }
            });
        }
    }
};

}  // namespace

core::Expected<std::vector<ecs::Entity>> loadSceneFromText(std::string_view text, const std::string& file,
                                                           const std::filesystem::path& contentRoot,
                                                           ecs::Registry& registry, AssetCache& assets) {
    json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded()) {
        // Parse again with exceptions only to learn where it failed; this is the cold error path.
        try {
            const json ignored = json::parse(text);
            (void)ignored;
        } catch (const json::parse_error& e) {
            return core::fail(file, "", std::string("malformed JSON at byte ") + std::to_string(e.byte) + ": " + e.what());
        }
        return core::fail(file, "", "malformed JSON");
    }
    if (!doc.is_object()) return core::fail(file, "", "expected a JSON object at the top level, found " + typeName(doc));
    for (auto it = doc.begin(); it != doc.end(); ++it)
        if (it.key() != "version" && it.key() != "entities" && it.key() != "description")
            return core::fail(file, "/" + it.key(), "unknown top-level field (expected version, description, entities)");
    const auto version = doc.find("version");
    if (version == doc.end()) return core::fail(file, "/version", "missing; this build reads version " + std::to_string(kSceneFormatVersion));
    if (!version->is_number_integer() || version->get<std::int64_t>() != kSceneFormatVersion)
        return core::fail(file, "/version", "unsupported version " + version->dump() + " (this build reads " +
                                                std::to_string(kSceneFormatVersion) + ")");
    if (auto d = doc.find("description"); d != doc.end() && !d->is_string())
        return core::fail(file, "/description", "expected a string, found " + typeName(*d));
    const auto entities = doc.find("entities");
    if (entities == doc.end()) return core::fail(file, "/entities", "missing");
    if (!entities->is_array()) return core::fail(file, "/entities", "expected an array, found " + typeName(*entities));

    // Phase 1: parse and validate everything.
    std::vector<EntityRecord> records;
    std::map<std::int64_t, std::size_t> byId;
    std::map<std::string, std::vector<std::size_t>> byName;
    for (std::size_t i = 0; i < entities->size(); ++i) {
        auto rec = readEntity((*entities)[i], "/entities/" + std::to_string(i), file, contentRoot, assets);
        if (!rec) return std::unexpected(rec.error());
        if (rec->id) {
            if (!byId.emplace(*rec->id, i).second)
                return core::fail(file, rec->pointer + "/id", "duplicate id " + std::to_string(*rec->id));
        }
        if (rec->name) byName[*rec->name].push_back(i);
        records.push_back(std::move(*rec));
    }
    std::vector<std::optional<std::size_t>> parentOf(records.size());
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (!records[i].parent) continue;
        const json& p = *records[i].parent;
        const std::string at = records[i].pointer + "/parent";
        if (p.is_string()) {
            const auto it = byName.find(p.get<std::string>());
            if (it == byName.end()) return core::fail(file, at, "no entity is named \"" + p.get<std::string>() + "\"");
            if (it->second.size() > 1)
                return core::fail(file, at, "name \"" + p.get<std::string>() + "\" is not unique; refer to the parent by id");
            parentOf[i] = it->second.front();
        } else {
            const auto it = byId.find(p.get<std::int64_t>());
            if (it == byId.end()) return core::fail(file, at, "no entity has id " + p.dump());
            parentOf[i] = it->second;
        }
    }
    // Reject cycles before touching the registry, in time linear in the entity count (a 100,000-deep chain
    // took minutes when each entity walked its whole ancestry): each walk stops at an entity already known to
    // lead to a root, and meeting one on the current walk is a cycle.
    enum : std::uint8_t { kUnseen, kOnWalk, kRooted };
    std::vector<std::uint8_t> state(records.size(), kUnseen);
    for (std::size_t i = 0; i < records.size(); ++i) {
        std::size_t a = i;
        while (state[a] == kUnseen) {
            state[a] = kOnWalk;
            if (!parentOf[a]) break;
            a = *parentOf[a];
        }
        if (state[a] == kOnWalk && parentOf[a])
            return core::fail(file, records[a].pointer + "/parent", "parent chain forms a cycle");
        for (std::size_t b = i; state[b] == kOnWalk; b = *parentOf[b]) {
            state[b] = kRooted;
            if (!parentOf[b]) break;
        }
    }

    // Phase 2: create.
    std::vector<ecs::Entity> created;
    created.reserve(records.size());
    for (EntityRecord& rec : records) {
        const ecs::Entity e = registry.create();
        if (rec.name) registry.emplace<ecs::Name>(e, ecs::Name{*rec.name});
        for (const ComponentValue& c : rec.components) c.copyTo(registry, e);
        created.push_back(e);
    }
    for (std::size_t i = 0; i < records.size(); ++i)
        if (parentOf[i]) ecs::setParent(registry, created[i], created[*parentOf[i]]);

    // Phase 3: sub-scenes. A failure undoes everything this call created, so bad input still never half-loads.
    for (std::size_t i = 0; i < records.size(); ++i) {
        const ecs::SceneInstance* instance = registry.tryGet<ecs::SceneInstance>(created[i]);
        if (!instance) continue;
        const std::string field = records[i].pointer + "/components/SceneInstance/source";
        auto fail = [&](core::Error e) -> core::Expected<std::vector<ecs::Entity>> {
            for (ecs::Entity c : created) ecs::destroyRecursive(registry, c);
            if (e.file != file && !e.file.empty()) e.message = "'" + e.file + "': " + e.message;
            e.file = file;
            e.field = field;
            return std::unexpected(std::move(e));
        };
        auto path = AssetCache::resolve(instance->source, contentRoot, field, assets.allowsOutsideContentRoot());
        if (!path) return fail(path.error());
        auto imported = importGltf(*path, registry, assets);
        if (!imported) return fail(imported.error());
        for (ecs::Entity e : imported->entities) registry.emplace<ecs::Instanced>(e, ecs::Instanced{created[i]});
        for (ecs::Entity root : imported->roots) ecs::setParent(registry, root, created[i]);
    }
    return created;
}

core::Expected<std::vector<ecs::Entity>> loadScene(const std::filesystem::path& file, ecs::Registry& registry,
                                                   AssetCache& assets) {
    auto text = core::readFile(file, std::size_t(256) << 20);
    if (!text) return std::unexpected(text.error());
    return loadSceneFromText(*text, file.string(), file.parent_path().empty() ? "." : file.parent_path(), registry, assets);
}

core::Expected<std::string> sceneToText(const ecs::Registry& registry, const AssetCache& assets,
                                        const std::filesystem::path& sceneDir) {
    std::vector<ecs::Entity> order;
    // Entities a SceneInstance imported are not written: the instance's reference recreates them.
    registry.eachEntity([&](ecs::Entity e) {
        if (!registry.has<ecs::Instanced>(e)) order.push_back(e);
    });
    std::map<std::uint64_t, std::size_t> idOf;
    std::map<std::string, int> nameCount;
    for (std::size_t i = 0; i < order.size(); ++i) {
        idOf[order[i].packed()] = i;
        if (const auto* n = registry.tryGet<ecs::Name>(order[i])) ++nameCount[n->value];
    }
    ojson entities = ojson::array();
    for (std::size_t i = 0; i < order.size(); ++i) {
        const ecs::Entity e = order[i];
        ojson j = ojson::object();
        j["id"] = i;
        if (const auto* n = registry.tryGet<ecs::Name>(e)) j["name"] = n->value;
        const ecs::Entity parent = ecs::parentOf(registry, e);
        if (!parent.isNull() && !registry.has<ecs::Instanced>(parent)) {
            const auto* pn = registry.tryGet<ecs::Name>(parent);
            if (pn && !pn->value.empty() && nameCount[pn->value] == 1)
                j["parent"] = pn->value;
            else
                j["parent"] = idOf[parent.packed()];
        }
        ojson components = ojson::object();
        std::optional<core::Error> error;
        for (const ecs::ComponentInfo& info : ecs::reflectedComponents()) {
            const void* c = info.serialized ? registry.getRaw(e, info.id) : nullptr;
            if (!c) continue;
            ojson fieldsJson = ojson::object();
            FieldWriter writer{fieldsJson, assets, sceneDir, std::nullopt};
            writer.writeComponent(info, c);
            if (writer.error) {
                error = *writer.error;
                error->field = "/entities/" + std::to_string(i) + "/components/" + info.name + "/" + error->field;
                break;
            }
            components[info.name] = std::move(fieldsJson);
        }
        if (error) return std::unexpected(*error);
        if (!components.empty()) j["components"] = std::move(components);
        entities.push_back(std::move(j));
    }
    ojson doc = ojson::object();
    doc["version"] = kSceneFormatVersion;
    doc["entities"] = std::move(entities);
    return doc.dump(2) + "\n";
}

core::Expected<void> saveScene(const std::filesystem::path& file, const ecs::Registry& registry, const AssetCache& assets) {
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    auto text = sceneToText(registry, assets, dir);
    if (!text) {
        core::Error e = text.error();
        e.file = file.string();
        return std::unexpected(e);
    }
    return core::writeFileAtomic(file, *text);
}

}  // namespace facet::content
