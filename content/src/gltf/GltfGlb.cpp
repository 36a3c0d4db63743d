#include "GltfGlb.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace facet::content::gltf {
namespace {

constexpr std::uint32_t kMagic = 0x46546C67u;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534Au;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942u;   // "BIN\0"

std::uint32_t u32(std::string_view bytes, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;  // little-endian, as the format and every machine Facet runs on
}

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
    // resize + memcpy rather than insert(end, p, p + 4): GCC 12 at -O3 reports a false -Wstringop-overflow for
    // the insert into a vector reserved beforehand.
    const std::size_t at = out.size();
    out.resize(at + 4);
    std::memcpy(out.data() + at, &v, 4);
}

std::string hex(std::uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", v);
    return text;
}

}  // namespace

GlbLayout readGlb(std::string_view bytes, Findings& findings) {
    GlbLayout out;
    if (bytes.size() < 12) {
        findings.refuse("", "glb-header", "a binary glTF needs a 12-byte header; the file has " + std::to_string(bytes.size()) + " bytes");
        return out;
    }
    if (u32(bytes, 0) != kMagic) {
        findings.refuse("", "glb-header", "not a binary glTF: the magic is not \"glTF\"");
        return out;
    }
    if (const std::uint32_t version = u32(bytes, 4); version != 2) {
        findings.refuse("", "glb-header", "container version " + std::to_string(version) + "; only version 2 exists");
        return out;
    }
    const std::uint32_t length = u32(bytes, 8);
    bool canonical = true;
    if (length > bytes.size()) {
        findings.refuse("", "glb-header", "the header gives a length of " + std::to_string(length) + " bytes but the file has " +
                                              std::to_string(bytes.size()) + ": truncated");
        return out;
    }
    if (length < bytes.size()) {
        findings.warn("", "glb-header", std::to_string(bytes.size() - length) + " bytes after the length the header gives; ignored");
        bytes = bytes.substr(0, length);
        canonical = false;
    }
    std::size_t at = 12;
    int index = 0, bins = 0;
    bool haveJson = false;
    while (at < bytes.size()) {
        const std::string chunk = "chunk " + std::to_string(index);
        if (bytes.size() - at < 8) {
            findings.refuse("", "glb-chunk", chunk + " is cut off inside its 8-byte header");
            return out;
        }
        const std::uint32_t chunkLength = u32(bytes, at), type = u32(bytes, at + 4);
        if (chunkLength > bytes.size() - at - 8) {
            findings.refuse("", "glb-chunk", chunk + " says " + std::to_string(chunkLength) + " bytes but only " +
                                                 std::to_string(bytes.size() - at - 8) + " follow");
            return out;
        }
        if (chunkLength % 4 != 0) {
            findings.warn("", "glb-chunk-alignment", chunk + "'s length " + std::to_string(chunkLength) +
                                                         " is not a multiple of 4; read as it is");
            canonical = false;
        }
        const std::string_view data = bytes.substr(at + 8, chunkLength);
        if (index == 0 && type != kJsonChunk) {
            findings.refuse("", "glb-json-chunk", "the first chunk must be JSON; it is of type " + hex(type));
            return out;
        }
        if (type == kJsonChunk) {
            if (haveJson) {
                findings.refuse("", "glb-json-chunk", chunk + " is a second JSON chunk");
                return out;
            }
            if (chunkLength == 0) {
                findings.refuse("", "glb-json-chunk", "the JSON chunk is empty");
                return out;
            }
            haveJson = true;
            out.json = data;
        } else if (type == kBinChunk) {
            if (++bins > 1) {
                findings.refuse("", "glb-bin-chunk", chunk + " is a second BIN chunk: which one holds buffer 0 is ambiguous");
                return out;
            }
            if (index != 1) {
                findings.warn("", "glb-bin-chunk", "the BIN chunk must be the second chunk; it is chunk " + std::to_string(index) + " (used)");
                canonical = false;
            }
            out.bin = data;
        } else {
            findings.info("", "glb-unknown-chunk", chunk + " of unknown type " + hex(type) + " ignored");
            canonical = false;
        }
        at += 8 + chunkLength;
        ++index;
    }
    if (!haveJson) {
        findings.refuse("", "glb-json-chunk", "the file has no JSON chunk");
        return out;
    }
    out.valid = true;
    out.canonical = canonical;
    return out;
}

std::vector<unsigned char> writeGlb(std::string_view json, std::string_view bin) {
    const std::size_t jsonPadded = (json.size() + 3) / 4 * 4, binPadded = (bin.size() + 3) / 4 * 4;
    const std::size_t total = 12 + 8 + jsonPadded + (bin.empty() ? 0 : 8 + binPadded);
    std::vector<unsigned char> out;
    out.reserve(total);
    put32(out, kMagic);
    put32(out, 2);
    put32(out, std::uint32_t(total));
    put32(out, std::uint32_t(jsonPadded));
    put32(out, kJsonChunk);
    out.insert(out.end(), json.begin(), json.end());
    out.resize(out.size() + (jsonPadded - json.size()), ' ');
    if (!bin.empty()) {
        put32(out, std::uint32_t(binPadded));
        put32(out, kBinChunk);
        out.insert(out.end(), bin.begin(), bin.end());
        out.resize(out.size() + (binPadded - bin.size()), 0);
    }
    return out;
}

}  // namespace facet::content::gltf
