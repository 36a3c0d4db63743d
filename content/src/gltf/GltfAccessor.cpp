#include <cmath>
#include <cstring>

#include "GltfAccessor.hpp"

namespace facet::content::gltf {
namespace {

int componentBytes(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

int typeComponents(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

double readComponent(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            std::int8_t v;
            std::memcpy(&v, p, 1);
            return normalized ? std::max(double(v) / 127.0, -1.0) : double(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? double(*p) / 255.0 : double(*p);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(double(v) / 32767.0, -1.0) : double(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? double(v) / 65535.0 : double(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return double(v);
        }
        case TINYGLTF_COMPONENT_TYPE_INT: {
            std::int32_t v;
            std::memcpy(&v, p, 4);
            return double(v);
        }
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float v;
            std::memcpy(&v, p, 4);
            return double(v);
        }
        default: return 0.0;
    }
}

// The bytes of `count` elements of `elementBytes` each, `stride` apart, from a buffer view: checked.
core::Expected<const unsigned char*> viewData(const tinygltf::Model& m, int viewIndex, std::size_t byteOffset, std::size_t count,
                                              std::size_t elementBytes, std::size_t& stride, const std::string& file,
                                              const std::string& field) {
    if (viewIndex < 0 || std::size_t(viewIndex) >= m.bufferViews.size())
        return core::fail(file, field, "bufferView " + std::to_string(viewIndex) + " does not exist [reference-range]");
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(viewIndex)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= m.buffers.size())
        return core::fail(file, field, "buffer " + std::to_string(view.buffer) + " does not exist [reference-range]");
    const tinygltf::Buffer& buffer = m.buffers[std::size_t(view.buffer)];
    if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
        return core::fail(file, field, "bufferView " + std::to_string(viewIndex) + " runs past the end of its buffer (" +
                                           std::to_string(buffer.data.size()) + " bytes) [buffer-view-bounds]");
    stride = view.byteStride ? view.byteStride : elementBytes;
    if (stride < elementBytes) return core::fail(file, field, "byteStride is smaller than an element [accessor-bounds]");
    if (count == 0) return buffer.data.data() + view.byteOffset;
    const std::size_t needed = byteOffset + stride * (count - 1) + elementBytes;
    if (byteOffset > view.byteLength || needed > view.byteLength)
        return core::fail(file, field, "accessor needs " + std::to_string(needed) + " bytes but bufferView " +
                                           std::to_string(viewIndex) + " has " + std::to_string(view.byteLength) + " [accessor-bounds]");
    return buffer.data.data() + view.byteOffset + byteOffset;
}

}  // namespace

core::Expected<std::vector<float>> readFloats(const tinygltf::Model& m, int index, int components, const std::string& file,
                                              const std::string& field) {
    const std::string at = field + " (accessor " + std::to_string(index) + ")";
    if (index < 0 || std::size_t(index) >= m.accessors.size())
        return core::fail(file, field, "accessor " + std::to_string(index) + " does not exist [reference-range]");
    const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
    const int cbytes = componentBytes(a.componentType);
    if (cbytes == 0) return core::fail(file, at, "unknown componentType " + std::to_string(a.componentType) + " [schema-enum]");
    if (typeComponents(a.type) != components)
        return core::fail(file, at, "expected " + std::to_string(components) + " components per element, the accessor has " +
                                        std::to_string(typeComponents(a.type)) + " [mesh-attribute-type]");
    if (a.count > kMaxAccessorCount) return core::fail(file, at, "count " + std::to_string(a.count) + " is absurd [accessor-count]");
    const std::size_t elementBytes = std::size_t(cbytes) * std::size_t(components);
    std::vector<float> out(a.count * std::size_t(components), 0.0f);
    if (a.bufferView >= 0) {
        std::size_t stride = 0;
        auto data = viewData(m, a.bufferView, a.byteOffset, a.count, elementBytes, stride, file, at);
        if (!data) return std::unexpected(data.error());
        for (std::size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < components; ++c)
                out[i * std::size_t(components) + std::size_t(c)] =
                    float(readComponent(*data + i * stride + std::size_t(c * cbytes), a.componentType, a.normalized));
    }
    if (a.sparse.isSparse) {
        const auto count = std::size_t(std::max(a.sparse.count, 0));
        if (count > a.count) return core::fail(file, at, "sparse count exceeds the accessor count [accessor-sparse]");
        const int icbytes = componentBytes(a.sparse.indices.componentType);
        if (icbytes == 0 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
            return core::fail(file, at, "sparse indices have an invalid componentType [accessor-sparse]");
        std::size_t istride = 0, vstride = 0;
        auto idx = viewData(m, a.sparse.indices.bufferView, std::size_t(std::max(a.sparse.indices.byteOffset, 0)), count,
                            std::size_t(icbytes), istride, file, at + " sparse indices");
        if (!idx) return std::unexpected(idx.error());
        auto val = viewData(m, a.sparse.values.bufferView, std::size_t(std::max(a.sparse.values.byteOffset, 0)), count,
                            elementBytes, vstride, file, at + " sparse values");
        if (!val) return std::unexpected(val.error());
        istride = std::size_t(icbytes);  // sparse arrays are tightly packed
        vstride = elementBytes;
        for (std::size_t s = 0; s < count; ++s) {
            const auto target = std::size_t(readComponent(*idx + s * istride, a.sparse.indices.componentType, false));
            if (target >= a.count) return core::fail(file, at, "sparse index " + std::to_string(target) + " is out of range [accessor-sparse]");
            for (int c = 0; c < components; ++c)
                out[target * std::size_t(components) + std::size_t(c)] =
                    float(readComponent(*val + s * vstride + std::size_t(c * cbytes), a.componentType, a.normalized));
        }
    }
    return out;
}

core::Expected<std::vector<std::uint32_t>> readIndices(const tinygltf::Model& m, int index, const std::string& file,
                                                       const std::string& field) {
    const std::string at = field + " (accessor " + std::to_string(index) + ")";
    if (index < 0 || std::size_t(index) >= m.accessors.size())
        return core::fail(file, field, "accessor " + std::to_string(index) + " does not exist [reference-range]");
    const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
    if (a.type != TINYGLTF_TYPE_SCALAR) return core::fail(file, at, "indices must be scalars [mesh-indices-type]");
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return core::fail(file, at, "indices must be unsigned byte, short or int [mesh-indices-type]");
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT && a.bufferView >= 0 && !a.sparse.isSparse) {
        // Floats cannot hold every 32-bit index: read them exactly (with the same checks readFloats makes).
        if (a.count > kMaxAccessorCount) return core::fail(file, at, "count " + std::to_string(a.count) + " is absurd [accessor-count]");
        std::size_t stride = 0;
        auto data = viewData(m, a.bufferView, a.byteOffset, a.count, 4, stride, file, at);
        if (!data) return std::unexpected(data.error());
        std::vector<std::uint32_t> out(a.count);
        for (std::size_t i = 0; i < a.count; ++i) std::memcpy(&out[i], *data + i * stride, 4);
        return out;
    }
    // u8/u16 indices are exact as floats; so are sparse u32 indices below 2^24 (larger ones would round).
    auto values = readFloats(m, index, 1, file, field);
    if (!values) return std::unexpected(values.error());
    std::vector<std::uint32_t> out;
    out.reserve(values->size());
    for (float v : *values) out.push_back(std::uint32_t(v));
    return out;
}

}  // namespace facet::content::gltf
