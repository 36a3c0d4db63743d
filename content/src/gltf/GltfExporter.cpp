// glTF export (see GltfExporter.hpp). All vertex and index data goes into one buffer: per primitive, tightly packed
// float3 positions and normals, float4 tangents, float2 UVs (both sets) and uint32 indices, each in its own buffer view.
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>

#include <facet/content/GltfExporter.hpp>
#include <facet/core/File.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>

namespace facet::content {
namespace {

struct Writer {
    const ecs::Registry& r;
    const AssetCache& assets;
    bool referenceTextures = false;
    std::filesystem::path outputDir;
    tinygltf::Model model;
    std::map<std::uint32_t, int> textureOf;  // texture asset index -> glTF texture

    int addView(const void* data, std::size_t bytes, int target) {
        auto& buf = model.buffers[0].data;
        while (buf.size() % 4) buf.push_back(0);  // keep every view 4-byte aligned
        const std::size_t offset = buf.size();
        buf.resize(offset + bytes);
        std::memcpy(buf.data() + offset, data, bytes);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = offset;
        v.byteLength = bytes;
        v.target = target;
        model.bufferViews.push_back(v);
        return int(model.bufferViews.size() - 1);
    }

    template <class V>
    int addAccessor(const std::vector<V>& values, int components, int type, bool withBounds) {
        tinygltf::Accessor a;
        a.bufferView = addView(values.data(), values.size() * sizeof(V), TINYGLTF_TARGET_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.count = values.size();
        a.type = type;
        if (withBounds && !values.empty()) {  // POSITION requires min/max
            a.minValues.assign(std::size_t(components), 1e30);
            a.maxValues.assign(std::size_t(components), -1e30);
            for (const V& v : values)
                for (int c = 0; c < components; ++c) {
                    a.minValues[std::size_t(c)] = std::min(a.minValues[std::size_t(c)], double(v[c]));
                    a.maxValues[std::size_t(c)] = std::max(a.maxValues[std::size_t(c)], double(v[c]));
                }
        }
        model.accessors.push_back(a);
        return int(model.accessors.size() - 1);
    }

    int texture(TextureHandle h) {
        const TextureAsset* t = assets.texture(h);
        if (!t) return -1;
        if (auto it = textureOf.find(h.index); it != textureOf.end()) return it->second;
        tinygltf::Image img;
        auto uri = referenceTextures && !t->procedural ? assets.uriFor(h, outputDir) : core::Expected<std::string>{};
        if (referenceTextures && !t->procedural && uri) {
            img.uri = *uri;  // keepUriImages() below leaves it as is instead of embedding pixels
        } else {
            img.width = t->image.width;
            img.height = t->image.height;
            img.component = 4;
            img.bits = 8;
            img.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
            img.image = t->image.pixels;
            img.mimeType = "image/png";
        }
        model.images.push_back(std::move(img));
        tinygltf::Texture tex;
        tex.source = int(model.images.size() - 1);
        if (!(t->sampler == TextureSampler{})) {
            const TextureSampler& s = t->sampler;
            auto wrap = [](TextureSampler::Wrap w) {
                return w == TextureSampler::Wrap::Repeat        ? TINYGLTF_TEXTURE_WRAP_REPEAT
                       : w == TextureSampler::Wrap::ClampToEdge ? TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE
                                                                : TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT;
            };
            tinygltf::Sampler g;
            g.wrapS = wrap(s.wrapS);
            g.wrapT = wrap(s.wrapT);
            g.magFilter = s.magLinear ? TINYGLTF_TEXTURE_FILTER_LINEAR : TINYGLTF_TEXTURE_FILTER_NEAREST;
            g.minFilter = !s.mipmaps ? (s.minLinear ? TINYGLTF_TEXTURE_FILTER_LINEAR : TINYGLTF_TEXTURE_FILTER_NEAREST)
                          : s.minLinear ? (s.mipLinear ? TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR : TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST)
                                        : (s.mipLinear ? TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR : TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST);
            model.samplers.push_back(g);
            tex.sampler = int(model.samplers.size() - 1);
        }
        model.textures.push_back(tex);
        return textureOf[h.index] = int(model.textures.size() - 1);
    }

    // texCoord and, when not the identity, KHR_texture_transform on a textureInfo that references a texture.
    template <class TextureInfo>
    void transform(TextureInfo& info, const ecs::TextureTransform& t) {
        if (info.index < 0) return;
        info.texCoord = t.texCoord;
        if (t.offset == vec2(0.0f) && t.rotation == 0.0f && t.scale == vec2(1.0f)) return;
        using tinygltf::Value;
        info.extensions["KHR_texture_transform"] = Value(Value::Object{
            {"offset", Value(Value::Array{Value(double(t.offset.x)), Value(double(t.offset.y))})},
            {"rotation", Value(double(t.rotation))},
            {"scale", Value(Value::Array{Value(double(t.scale.x)), Value(double(t.scale.y))})}});
        use("KHR_texture_transform");
    }

    int material(const ecs::Material& m) {
        tinygltf::Material g;
        g.pbrMetallicRoughness.baseColorFactor = {m.baseColorFactor.r, m.baseColorFactor.g, m.baseColorFactor.b, m.baseColorFactor.a};
        g.pbrMetallicRoughness.metallicFactor = m.metallic;
        g.pbrMetallicRoughness.roughnessFactor = m.roughness;
        g.pbrMetallicRoughness.baseColorTexture.index = texture(m.baseColorTexture);
        g.pbrMetallicRoughness.metallicRoughnessTexture.index = texture(m.metallicRoughnessTexture);
        g.normalTexture.index = texture(m.normalTexture);
        g.normalTexture.scale = m.normalScale;
        g.occlusionTexture.index = texture(m.occlusionTexture);
        g.occlusionTexture.strength = m.occlusionStrength;
        g.emissiveTexture.index = texture(m.emissiveTexture);
        g.emissiveFactor = {m.emissive.r, m.emissive.g, m.emissive.b};
        if (m.emissiveStrength != 1.0f) {
            g.extensions["KHR_materials_emissive_strength"] =
                tinygltf::Value(tinygltf::Value::Object{{"emissiveStrength", tinygltf::Value(double(m.emissiveStrength))}});
            use("KHR_materials_emissive_strength");
        }
        transform(g.pbrMetallicRoughness.baseColorTexture, m.baseColorTransform);
        transform(g.pbrMetallicRoughness.metallicRoughnessTexture, m.metallicRoughnessTransform);
        transform(g.normalTexture, m.normalTransform);
        transform(g.occlusionTexture, m.occlusionTransform);
        transform(g.emissiveTexture, m.emissiveTransform);
        g.alphaMode = m.alphaMode == ecs::AlphaMode::Mask ? "MASK" : m.alphaMode == ecs::AlphaMode::Blend ? "BLEND" : "OPAQUE";
        g.alphaCutoff = m.alphaCutoff;
        g.doubleSided = m.doubleSided;
        model.materials.push_back(g);
        return int(model.materials.size() - 1);
    }

    void use(const std::string& ext) {
        if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), ext) == model.extensionsUsed.end())
            model.extensionsUsed.push_back(ext);
    }

    tinygltf::Primitive primitive(ecs::Entity e) {
        tinygltf::Primitive p;
        const MeshAsset* m = assets.mesh(r.get<ecs::MeshRenderer>(e).mesh);
        if (!r.get<ecs::MeshRenderer>(e).castsShadows)
            p.extras = tinygltf::Value(tinygltf::Value::Object{{"facetCastsShadows", tinygltf::Value(false)}});
        const MeshData& d = m->data;
        p.attributes["POSITION"] = addAccessor(d.positions, 3, TINYGLTF_TYPE_VEC3, true);
        p.attributes["NORMAL"] = addAccessor(d.normals, 3, TINYGLTF_TYPE_VEC3, false);
        if (!d.tangents.empty()) p.attributes["TANGENT"] = addAccessor(d.tangents, 4, TINYGLTF_TYPE_VEC4, false);
        if (!d.uvs.empty()) p.attributes["TEXCOORD_0"] = addAccessor(d.uvs, 2, TINYGLTF_TYPE_VEC2, false);
        if (!d.uvs1.empty()) p.attributes["TEXCOORD_1"] = addAccessor(d.uvs1, 2, TINYGLTF_TYPE_VEC2, false);
        tinygltf::Accessor idx;
        idx.bufferView = addView(d.indices.data(), d.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        idx.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        idx.count = d.indices.size();
        idx.type = TINYGLTF_TYPE_SCALAR;
        model.accessors.push_back(idx);
        p.indices = int(model.accessors.size() - 1);
        p.mode = TINYGLTF_MODE_TRIANGLES;
        const ecs::Material* mat = r.tryGet<ecs::Material>(e);
        p.material = material(mat ? *mat : ecs::Material{});
        return p;
    }

    // A mesh-only child: written as a primitive of its parent's glTF mesh.
    bool isPrimitiveEntity(ecs::Entity e) const {
        if (ecs::parentOf(r, e).isNull() || !ecs::childrenOf(r, e).empty()) return false;
        const ecs::Transform* t = r.tryGet<ecs::Transform>(e);
        const ecs::MeshRenderer* mr = r.tryGet<ecs::MeshRenderer>(e);
        if (!t || !mr || !assets.mesh(mr->mesh) || !(*t == ecs::Transform{})) return false;
        for (ecs::ComponentId id : r.componentsOf(e))
            if (id != ecs::componentId<ecs::Transform>() && id != ecs::componentId<ecs::MeshRenderer>() &&
                id != ecs::componentId<ecs::Material>() && id != ecs::componentId<ecs::Hierarchy>() &&
                id != ecs::componentId<ecs::WorldTransform>())
                return false;
        return true;
    }

    int node(ecs::Entity e) {
        tinygltf::Node n;
        if (const ecs::Name* name = r.tryGet<ecs::Name>(e)) n.name = name->value;
        if (const ecs::Transform* t = r.tryGet<ecs::Transform>(e)) {
            n.translation = {t->translation.x, t->translation.y, t->translation.z};
            n.rotation = {t->rotation.x, t->rotation.y, t->rotation.z, t->rotation.w};
            n.scale = {t->scale.x, t->scale.y, t->scale.z};
        }
        if (const ecs::Camera* c = r.tryGet<ecs::Camera>(e)) {
            tinygltf::Camera cam;
            cam.type = "perspective";
            cam.perspective.yfov = c->verticalFov;
            cam.perspective.znear = c->nearPlane;
            cam.perspective.zfar = 0.0;  // infinite
            // glTF has no physical exposure or lens: keep them in extras so Facet reads it back (others ignore it).
            cam.extras = tinygltf::Value(tinygltf::Value::Object{
                {"facetAperture", tinygltf::Value(double(c->aperture))},
                {"facetShutter", tinygltf::Value(double(c->shutter))},
                {"facetIso", tinygltf::Value(double(c->iso))},
                {"facetSensorHeight", tinygltf::Value(double(c->sensorHeight))},
                {"facetFocusDistance", tinygltf::Value(double(c->focusDistance))},
                {"facetDepthOfField", tinygltf::Value(c->depthOfField)},
                {"facetScreenSpaceReflections", tinygltf::Value(c->screenSpaceReflections)},
                {"facetBloom", tinygltf::Value(double(c->bloom))},
                {"facetAutoExposure", tinygltf::Value(c->autoExposure)},
                {"facetExposureCompensation", tinygltf::Value(double(c->exposureCompensation))},
                {"facetAdaptationToBright", tinygltf::Value(double(c->adaptationToBright))},
                {"facetAdaptationToDark", tinygltf::Value(double(c->adaptationToDark))},
                {"facetMeteringLow", tinygltf::Value(double(c->meteringLow))},
                {"facetMeteringHigh", tinygltf::Value(double(c->meteringHigh))},
                {"facetCentreWeighted", tinygltf::Value(c->centreWeighted)},
                {"facetAntiAliasing", tinygltf::Value(std::string(c->antiAliasing == ecs::AntiAliasing::Fxaa  ? "fxaa"
                                                                   : c->antiAliasing == ecs::AntiAliasing::Taa ? "taa"
                                                                                                               : "none"))}});
            model.cameras.push_back(cam);
            n.camera = int(model.cameras.size() - 1);
        }
        if (const ecs::Light* l = r.tryGet<ecs::Light>(e)) {
            tinygltf::Light g;
            g.type = l->type == ecs::LightType::Spot ? "spot" : l->type == ecs::LightType::Directional ? "directional" : "point";
            g.color = {l->color.r, l->color.g, l->color.b};
            g.intensity = l->intensity;
            g.range = l->range;
            g.spot.innerConeAngle = l->innerConeAngle;
            g.spot.outerConeAngle = l->outerConeAngle;
            if (!l->castsShadows) g.extras = tinygltf::Value(tinygltf::Value::Object{{"facetCastsShadows", tinygltf::Value(false)}});
            model.lights.push_back(g);
            n.extensions["KHR_lights_punctual"] = tinygltf::Value(tinygltf::Value::Object{{"light", tinygltf::Value(int(model.lights.size() - 1))}});
            use("KHR_lights_punctual");
        }
        tinygltf::Mesh mesh;
        if (r.has<ecs::MeshRenderer>(e) && !isPrimitiveEntity(e) && assets.mesh(r.get<ecs::MeshRenderer>(e).mesh))
            mesh.primitives.push_back(primitive(e));
        std::vector<int> children;
        // childrenOf lists the most recently attached child first: walk it backwards to keep creation order
        // (the importer attaches primitives and children in file order).
        std::vector<ecs::Entity> kids = ecs::childrenOf(r, e);
        std::reverse(kids.begin(), kids.end());
        for (ecs::Entity c : kids) {
            if (isPrimitiveEntity(c))
                mesh.primitives.push_back(primitive(c));
            else
                children.push_back(node(c));
        }
        if (!mesh.primitives.empty()) {
            model.meshes.push_back(std::move(mesh));
            n.mesh = int(model.meshes.size() - 1);
        }
        // Children are created after their parent's index is known.
        model.nodes.push_back(std::move(n));
        const int index = int(model.nodes.size() - 1);
        model.nodes[std::size_t(index)].children = std::move(children);
        return index;
    }
};

// tinygltf's image writer, except that an image with a URI is referenced, not written (it has no pixels).
bool keepUriImages(const std::string* basepath, const std::string* filename, const tinygltf::Image* image, bool embed,
                   std::string* outUri, void* user) {
    if (!image->uri.empty()) return false;  // tinygltf then keeps image->uri
    return tinygltf::WriteImageData(basepath, filename, image, embed, outUri, user);
}

}  // namespace

core::Expected<void> exportGltf(const std::filesystem::path& file, const ecs::Registry& registry, const AssetCache& assets,
                                const GltfExportOptions& options) {
    const std::string ext = file.extension().string();
    if (ext != ".gltf" && ext != ".glb") return core::fail(file.string(), "", "expected a .gltf or .glb file name");
    if (ext == ".glb" && (options.separateBinary || options.referenceTextures))
        return core::fail(file.string(), "", "a .glb is self-contained: separate binaries and referenced textures need .gltf");
    std::error_code ec;
    Writer w{registry, assets, options.referenceTextures, std::filesystem::absolute(file, ec).parent_path(), {}, {}};
    w.model.asset.version = "2.0";
    w.model.asset.generator = "Facet";
    w.model.buffers.emplace_back();
    tinygltf::Scene scene;
    registry.eachEntity([&](ecs::Entity e) {
        if (ecs::parentOf(registry, e).isNull() && (registry.has<ecs::Transform>(e) || registry.has<ecs::Hierarchy>(e)))
            scene.nodes.push_back(w.node(e));
    });
    // glTF has no environment lighting: Facet keeps its Environment in the scene's extras (others ignore it).
    const ecs::Environment* env = nullptr;
    registry.each<ecs::Environment>([&](ecs::Entity, const ecs::Environment& e) {
        if (!env) env = &e;
    });
    if (env) {
        using tinygltf::Value;
        auto v3 = [](const vec3& v) { return Value(Value::Array{Value(double(v.x)), Value(double(v.y)), Value(double(v.z))}); };
        Value::Object o{{"intensity", Value(double(env->intensity))}, {"rotation", Value(double(env->rotation))},
                        {"zenith", v3(env->zenith)}, {"horizon", v3(env->horizon)}, {"ground", v3(env->ground)},
                        {"sunDirection", v3(env->sunDirection)}, {"sunAngularRadius", Value(double(env->sunAngularRadius))},
                        {"sunRadiance", Value(double(env->sunRadiance))}};
        if (!env->map.isNull())
            if (auto uri = assets.uriFor(env->map, std::filesystem::absolute(file).parent_path())) o["map"] = Value(*uri);
        scene.extras = Value(Value::Object{{"facetEnvironment", Value(std::move(o))}});
    }
    w.model.scenes.push_back(scene);
    w.model.defaultScene = 0;
    if (w.model.buffers[0].data.empty()) w.model.buffers.clear();
    tinygltf::TinyGLTF writer;
    writer.SetImageWriter(&keepUriImages, nullptr);
    std::ostringstream out;
    if (!writer.WriteGltfSceneToStream(&w.model, out, true, ext == ".glb"))
        return core::fail(file.string(), "", "tinygltf could not serialise the scene");
    if (!options.separateBinary || w.model.buffers.empty()) return core::writeFileAtomic(file, out.str());
    // tinygltf's stream writer always embeds buffers: point buffer 0 at the .bin instead, written first so the
    // .gltf never references a file that does not exist yet.
    const std::filesystem::path bin = std::filesystem::path(file).replace_extension(".bin");
    const std::vector<unsigned char>& data = w.model.buffers[0].data;
    if (auto written = core::writeFileAtomic(bin, std::string_view(reinterpret_cast<const char*>(data.data()), data.size())); !written)
        return written;
    nlohmann::json doc = nlohmann::json::parse(out.str());
    doc["buffers"][0] = {{"byteLength", data.size()}, {"uri", bin.filename().string()}};
    return core::writeFileAtomic(file, doc.dump(2));
}

}  // namespace facet::content
