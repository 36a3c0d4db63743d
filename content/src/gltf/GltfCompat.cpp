#include "GltfCompat.hpp"

#include <array>
#include <cstdint>
#include <set>
#include <string>

namespace facet::content::gltf {
namespace {

using json = nlohmann::json;

// The data URI headers tinygltf 2.7.0 decodes (IsDataURI in tiny_gltf.h); anything else it refuses.
constexpr std::array<const char*, 7> kTinygltfHeaders = {
    "data:application/octet-stream;base64,", "data:image/jpeg;base64,", "data:image/png;base64,", "data:image/bmp;base64,",
    "data:image/gif;base64,",                "data:text/plain;base64,", "data:application/gltf-buffer;base64,"};

bool tinygltfDecodes(const std::string& uri) {
    for (const char* h : kTinygltfHeaders)
        if (uri.starts_with(h)) return true;
    return false;
}

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;  // '-' and '_': the URL-safe alphabet (RFC 4648 section 5)
    if (c == '/' || c == '_') return 63;
    return -1;
}

// RFC 2397: data:[<mediatype>][;base64],<data>, the data percent-encoded (RFC 3986) unless base64. False when
// malformed (the caller leaves the URI to tinygltf, which then reports it).
bool decodeDataUri(const std::string& uri, std::string& bytes, std::string& mediaType) {
    const std::size_t comma = uri.find(',');
    if (!uri.starts_with("data:") || comma == std::string::npos) return false;
    std::string header = uri.substr(5, comma - 5);
    const bool base64 = header.ends_with(";base64");
    if (base64) header.resize(header.size() - 7);
    mediaType = header.substr(0, header.find(';'));
    std::string data;
    for (std::size_t i = comma + 1; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && hexValue(uri[i + 1]) >= 0 && hexValue(uri[i + 2]) >= 0) {
            data.push_back(char(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2])));
            i += 2;
        } else {
            data.push_back(uri[i]);
        }
    }
    if (!base64) {
        bytes = std::move(data);
        return true;
    }
    bytes.clear();
    std::uint32_t bits = 0;
    int have = 0;
    for (char c : data) {
        if (c == '=' || c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
        const int v = base64Value(c);
        if (v < 0) return false;
        bits = (bits << 6) | std::uint32_t(v);
        if ((have += 6) >= 8) {
            have -= 8;
            bytes.push_back(char((bits >> have) & 0xFFu));
        }
    }
    return true;
}

std::string encodeBase64(const std::string& bytes) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 2]));
        out.push_back(kAlphabet[(v >> 18) & 63]);
        out.push_back(kAlphabet[(v >> 12) & 63]);
        out.push_back(i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=');
        out.push_back(i + 2 < bytes.size() ? kAlphabet[v & 63] : '=');
    }
    return out;
}

// Re-encodes `uri` (at `pointer`) for tinygltf when it is a data URI it would refuse.
bool rewriteDataUri(json& uri, const std::string& pointer, const char* header, Findings& findings) {
    if (!uri.is_string()) return false;
    const std::string text = uri.get<std::string>();
    if (!text.starts_with("data:") || tinygltfDecodes(text)) return false;
    std::string bytes, mediaType;
    if (!decodeDataUri(text, bytes, mediaType)) return false;
    uri = std::string(header) + encodeBase64(bytes);
    findings.info(pointer, "data-uri", "a data URI (media type \"" + mediaType + "\"" +
                                           (text.find(";base64,") == std::string::npos ? ", percent-encoded" : "") + ") decoded by Facet");
    return true;
}

}  // namespace

Rewrite makeReadableByTinygltf(json& doc, bool binary, Findings& findings) {
    Rewrite out;
    bool& changed = out.changed;
    auto buffers = doc.find("buffers");
    if (buffers != doc.end() && buffers->is_array()) {
        std::set<std::uint64_t> read;
        if (auto views = doc.find("bufferViews"); views != doc.end() && views->is_array())
            for (const json& v : *views)
                if (v.is_object() && v.contains("buffer") && v["buffer"].is_number_unsigned()) read.insert(v["buffer"].get<std::uint64_t>());
        for (std::size_t i = 0; i < buffers->size(); ++i) {
            json& b = (*buffers)[i];
            if (!b.is_object()) continue;
            const std::string pointer = "/buffers/" + std::to_string(i);
            if (b.contains("uri")) {
                changed |= rewriteDataUri(b["uri"], pointer + "/uri", "data:application/octet-stream;base64,", findings);
            } else if (!(binary && i == 0) && !read.count(i)) {
                // Unread and without data (the validator refuses one that is read): one zero byte stands in.
                b["uri"] = "data:application/octet-stream;base64,AA==";
                b["byteLength"] = 1;
                changed = true;
            }
        }
    }
    std::size_t views = 0;
    if (auto v = doc.find("bufferViews"); v != doc.end() && v->is_array()) views = v->size();
    if (auto images = doc.find("images"); images != doc.end() && images->is_array())
        for (std::size_t i = 0; i < images->size(); ++i) {
            json& image = (*images)[i];
            if (!image.is_object()) continue;
            const bool uri = image.contains("uri") && image["uri"].is_string();
            const bool view = image.contains("bufferView") && image["bufferView"].is_number_unsigned() &&
                              image["bufferView"].get<std::uint64_t>() < views;
            if (uri && image.contains("bufferView")) {
                image.erase("bufferView");
                changed = true;
            } else if (!uri && !view) {
                image.erase("bufferView");
                image["uri"] = "data:image/png;base64,AA==";  // one byte that no decoder takes for an image
                out.placeholderImages.insert(int(i));
                changed = true;
            }
            if (image.contains("uri"))
                // The media type tinygltf is given does not matter: the decoder recognises the content.
                changed |= rewriteDataUri(image["uri"], "/images/" + std::to_string(i) + "/uri", "data:image/png;base64,", findings);
        }
    return out;
}

}  // namespace facet::content::gltf
