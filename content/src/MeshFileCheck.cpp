#include "MeshFileCheck.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace facet::content {
namespace {

// Reads the text file line by line; `line` counts from 1 for messages.
class Lines {
public:
    explicit Lines(std::string_view text) : text_(text) {}
    bool next(std::string_view& out) {
        if (at_ >= text_.size()) return false;
        const std::size_t end = text_.find('\n', at_);
        out = text_.substr(at_, end == std::string_view::npos ? std::string_view::npos : end - at_);
        if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
        at_ = end == std::string_view::npos ? text_.size() : end + 1;
        ++line_;
        return true;
    }
    std::size_t line() const { return line_; }
    std::size_t offset() const { return at_; }

private:
    std::string_view text_;
    std::size_t at_ = 0, line_ = 0;
};

// What C++ streams skip, and so what OpenMesh's readers split on: space, \t, \v, \f, \r (a form feed between
// "f" and its corners made a face this check did not see; found by fuzzing).
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

std::vector<std::string_view> words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isSpace(s[i])) ++i;
        const std::size_t start = i;
        while (i < s.size() && !isSpace(s[i])) ++i;
        if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
}

// Printable ASCII and whitespace only (headers: OpenMesh's PLY header parser hung on a NUL in an element line).
bool printable(std::string_view s) {
    for (char c : s)
        if (!(isSpace(c) || (c >= 0x20 && c < 0x7F))) return false;
    return true;
}

bool integer(std::string_view s, long long& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// A finite decimal number, the whole word (a leading '+' allowed, as C's strtod reads it).
bool number(std::string_view s) {
    if (s.starts_with('+')) s.remove_prefix(1);
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

// Words [from, from + n) are all numbers.
bool numbers(const std::vector<std::string_view>& w, std::size_t from, std::size_t n) {
    if (w.size() < from + n) return false;
    for (std::size_t i = from; i < from + n; ++i)
        if (!number(w[i])) return false;
    return true;
}

std::string lineField(std::size_t line) { return "line " + std::to_string(line); }

// OBJ: counts of v, vt, vn so far; every face corner's indices resolved against them.
core::Expected<void> checkObj(std::string_view bytes, const std::string& file) {
    Lines lines(bytes);
    long long counts[3] = {0, 0, 0};  // v, vt, vn
    for (std::string_view l; lines.next(l);) {
        const auto w = words(l.substr(0, l.find('#')));  // a comment runs to the end of its line
        if (w.empty()) continue;
        // An element OpenMesh would skip as unreadable must not be counted: a face naming it would then point
        // past the elements OpenMesh made. So each one must read as numbers, all of them.
        const std::size_t needed = w[0] == "v" || w[0] == "vn" ? 3 : w[0] == "vt" ? 2 : 0;
        if (needed) {
            if (!numbers(w, 1, w.size() - 1) || w.size() - 1 < needed) {
                // Appended to a named string: "'" + std::string(...) trips GCC 12's false -Wrestrict at -O3
                // (GCC bug 105329).
                std::string message = "'";
                message += w[0];
                message += "' needs " + std::to_string(needed) + " or more numbers";
                return core::fail(file, lineField(lines.line()), message);
            }
            ++counts[w[0] == "v" ? 0 : w[0] == "vt" ? 1 : 2];
        }
        if (w[0] != "f") continue;
        // OpenMesh reads a face line to its end, a '#' included: "f 1 2 3 #/4" made a corner of vertex -1 (found
        // by fuzzing). A comment after a vertex's numbers is harmless; after a face's corners it is refused.
        if (l.find('#') != std::string_view::npos)
            return core::fail(file, lineField(lines.line()), "a comment ('#') on a face line is not supported");
        if (w.size() < 4) return core::fail(file, lineField(lines.line()), "a face needs at least 3 corners");
        for (std::size_t c = 1; c < w.size(); ++c) {
            std::string_view corner = w[c];
            for (int k = 0; k < 3 && !corner.empty(); ++k) {  // v[/vt[/vn]], each part optional but v
                const std::size_t slash = corner.find('/');
                const std::string_view part = corner.substr(0, slash);
                corner = slash == std::string_view::npos ? std::string_view() : corner.substr(slash + 1);
                if (part.empty() && k > 0) continue;
                long long index = 0;
                if (!integer(part, index) || index == 0)
                    return core::fail(file, lineField(lines.line()), "face corner '" + std::string(w[c]) + "' is not 1-based or negative indices");
                const long long resolved = index < 0 ? counts[k] + index + 1 : index;
                if (resolved < 1 || resolved > counts[k]) {
                    static const char* kKinds[] = {"vertex", "texture coordinate", "normal"};
                    return core::fail(file, lineField(lines.line()), std::string("face corner '") + std::string(w[c]) + "' names " + kKinds[k] + " " +
                                                                         std::to_string(index) + " of " + std::to_string(counts[k]) + " defined so far");
                }
            }
        }
    }
    return {};
}

// OFF: "[ST][C][N][4][n]OFF", then "nv nf ne" (possibly on the same line), nv vertex lines, nf face lines.
core::Expected<void> checkOff(std::string_view bytes, const std::string& file) {
    Lines lines(bytes);
    std::string_view l;
    // OpenMesh reads OFF as a stream of numbers and knows no comments: one read as a count loops for as long as
    // the garbage it leaves says (found by this check's own test), so a comment is refused.
    bool comment = false;
    auto nextContent = [&](std::vector<std::string_view>& w) {
        while (lines.next(l)) {
            comment |= l.find('#') != std::string_view::npos;
            w = words(l);
            if (!w.empty()) return true;
        }
        return false;
    };
    // Strict, as OpenMesh reads it: the keyword alone on the first line, then exactly "nv nf ne".
    std::vector<std::string_view> w;
    const auto refuseComments = [&]() -> core::Expected<void> {
        if (comment) return core::fail(file, lineField(lines.line()), "comments ('#') are not supported in OFF files");
        return {};
    };
    if (!nextContent(w) || !w[0].ends_with("OFF")) return core::fail(file, "header", "an OFF file starts with OFF");
    if (w.size() > 1 && w[1] == "BINARY") return core::fail(file, "header", "binary OFF is not supported (ASCII OFF is)");
    if (w.size() > 1) return core::fail(file, "header", "the counts go on the line after the OFF keyword");
    if (w[0].find('4') != std::string_view::npos || w[0].find('n') != std::string_view::npos)
        return core::fail(file, "header", "OFF in 4 or n dimensions is not supported");
    // The keyword is exactly [ST][C][N]OFF: OpenMesh reads its prefix letters loosely, and "7777...252OFF"
    // made it reserve 16 GiB (found by fuzzing).
    {
        std::string_view k = w[0];
        for (std::string_view prefix : {"ST", "C", "N"})
            if (k.starts_with(prefix)) k.remove_prefix(prefix.size());
        if (k != "OFF") return core::fail(file, "header", "the OFF keyword is [ST][C][N]OFF, not '" + std::string(w[0].substr(0, 32)) + "'");
    }
    // Numbers per vertex: position, then normal (N), colour (C: RGB or RGBA) and texture coordinate (ST) as the
    // keyword's prefixes say; exactly those, since OpenMesh reads by position.
    const std::string_view keyword = w[0];
    const std::size_t perVertex = 3 + (keyword.find('N') != std::string_view::npos ? 3 : 0) + (keyword.find("ST") != std::string_view::npos ? 2 : 0);
    const bool vertexColour = keyword.find('C') != std::string_view::npos;
    std::vector<std::string_view> countsLine;
    if (!nextContent(countsLine)) return core::fail(file, "header", "the vertex, face and edge counts are missing");
    if (auto ok = refuseComments(); !ok) return ok;
    long long nv = 0, nf = 0, ne = 0;
    if (countsLine.size() != 3 || !integer(countsLine[0], nv) || !integer(countsLine[1], nf) || !integer(countsLine[2], ne) || nv < 0 ||
        nf < 0 || ne < 0)
        return core::fail(file, lineField(lines.line()), "expected the vertex, face and edge counts");
    // Each vertex line holds at least "0 0 0\n" (6 bytes), each face "3 0 1 2\n" (8): counts the file cannot hold
    // are refused before anything is reserved for them.
    const long long rest = static_cast<long long>(bytes.size() - lines.offset());
    if (nv > rest / 6 || nf > rest / 8)
        return core::fail(file, lineField(lines.line()), std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                                             " faces cannot fit in the " + std::to_string(rest) + " bytes that follow");
    for (long long v = 0; v < nv; ++v) {
        if (!nextContent(w)) return core::fail(file, "vertices", "the file ends after " + std::to_string(v) + " of " + std::to_string(nv) + " vertices");
        if (auto ok = refuseComments(); !ok) return ok;
        const bool countOk = w.size() == perVertex || (vertexColour && (w.size() == perVertex + 3 || w.size() == perVertex + 4));
        if (!numbers(w, 0, w.size()) || !countOk)
            return core::fail(file, lineField(lines.line()), "a vertex of " + std::string(keyword) + " is " + std::to_string(perVertex) + " numbers" +
                                                                 (vertexColour ? " and a colour of 3 or 4" : ""));
    }
    for (long long f = 0; f < nf; ++f) {
        if (!nextContent(w)) return core::fail(file, "faces", "the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
        if (auto ok = refuseComments(); !ok) return ok;
        long long n = 0;
        if (!integer(w[0], n) || n < 3 || n > nv || std::size_t(n) + 1 > w.size())
            return core::fail(file, lineField(lines.line()), "a face is its corner count (3 to the vertex count) and that many vertex indices");
        for (long long c = 1; c <= n; ++c) {
            long long index = 0;
            if (!integer(w[std::size_t(c)], index) || index < 0 || index >= nv)
                return core::fail(file, lineField(lines.line()), "vertex index '" + std::string(w[std::size_t(c)]) + "' is not in [0, " +
                                                                     std::to_string(nv) + ")");
        }
        // An optional colour: 3 or 4 numbers in [0, 255] (OpenMesh read a 100-digit one as an integer and looped).
        const std::size_t colour = w.size() - std::size_t(n) - 1;
        bool colourOk = colour == 0 || colour == 3 || colour == 4;
        for (std::size_t c = std::size_t(n) + 1; colourOk && c < w.size(); ++c) {
            double v = 0.0;
            colourOk = number(w[c]) && std::from_chars(w[c].data(), w[c].data() + w[c].size(), v).ec == std::errc() && v >= 0.0 && v <= 255.0;
        }
        if (!colourOk) return core::fail(file, lineField(lines.line()), "a face's colour is 3 or 4 numbers in [0, 255]");
    }
    return {};
}

// PLY: the header's elements and properties, then the body walked element by element.
struct PlyProperty {
    std::string name;
    bool list = false;
    int countBytes = 0, itemBytes = 0;  // list: the count's and each item's size; scalar: itemBytes
    bool countSigned = false, itemSigned = false, itemFloat = false;
};
struct PlyElement {
    std::string name;
    long long count = 0;
    std::vector<PlyProperty> properties;
};

// Bytes of a PLY scalar type (both the old and the sized names), 0 for an unknown name.
int plyTypeBytes(std::string_view t, bool& isSigned, bool& isFloat) {
    isSigned = t == "char" || t == "short" || t == "int" || t == "int8" || t == "int16" || t == "int32";
    isFloat = t == "float" || t == "double" || t == "float32" || t == "float64";
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}

// An ASCII PLY value of a scalar type: an integer in the type's range, or a finite number for float types.
bool plyValue(std::string_view word, int bytes, bool isSigned, bool isFloat) {
    if (isFloat) return number(word);
    long long v = 0;
    if (!integer(word, v)) return false;
    const int bits = bytes * 8;
    if (isSigned) return bits >= 64 || (v >= -(1LL << (bits - 1)) && v < (1LL << (bits - 1)));
    return v >= 0 && (bits >= 63 || v < (1LL << bits));
}

class BinaryReader {
public:
    BinaryReader(std::string_view bytes, std::size_t at, bool bigEndian) : bytes_(bytes), at_(at), bigEndian_(bigEndian) {}
    bool read(int size, bool isSigned, bool isFloat, double& out) {
        if (at_ + std::size_t(size) > bytes_.size()) return false;
        unsigned char b[8];
        std::memcpy(b, bytes_.data() + at_, std::size_t(size));
        if (bigEndian_)
            for (int i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
        at_ += std::size_t(size);
        if (isFloat) {
            if (size == 4) {
                float f;
                std::memcpy(&f, b, 4);
                out = f;
            } else {
                std::memcpy(&out, b, 8);
            }
            return true;
        }
        std::uint64_t u = 0;
        std::memcpy(&u, b, std::size_t(size));
        if (isSigned && size < 8 && (u >> (size * 8 - 1)) & 1u) u |= ~std::uint64_t(0) << (size * 8);
        out = isSigned ? double(std::int64_t(u)) : double(u);
        return true;
    }

private:
    std::string_view bytes_;
    std::size_t at_;
    bool bigEndian_;
};

core::Expected<void> checkPly(std::string_view bytes, const std::string& file) {
    Lines lines(bytes);
    std::string_view l;
    if (!lines.next(l) || words(l) != std::vector<std::string_view>{"ply"}) return core::fail(file, "header", "a PLY file starts with ply");
    std::string format;
    std::vector<PlyElement> elements;
    bool ended = false;
    while (!ended && lines.next(l)) {
        const auto w = words(l);
        if (w.empty()) continue;
        const std::string field = lineField(lines.line());
        if (!printable(l)) return core::fail(file, field, "the header holds characters other than printable ASCII");
        if (w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header") {
            ended = true;
        } else if (w[0] == "format") {
            if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian") || w[2] != "1.0")
                return core::fail(file, field, "expected format ascii|binary_little_endian|binary_big_endian 1.0");
            format = std::string(w[1]);
        } else if (w[0] == "element") {
            long long count = 0;
            if (w.size() != 3 || !integer(w[2], count) || count < 0) return core::fail(file, field, "expected element NAME COUNT");
            elements.push_back({std::string(w[1]), count, {}});
        } else if (w[0] == "property") {
            if (elements.empty()) return core::fail(file, field, "a property before any element");
            PlyProperty p;
            bool isFloat = false;
            if (w.size() == 5 && w[1] == "list") {
                p.list = true;
                bool countFloat = false;
                p.countBytes = plyTypeBytes(w[2], p.countSigned, countFloat);
                p.itemBytes = plyTypeBytes(w[3], p.itemSigned, p.itemFloat);
                if (p.countBytes == 0 || countFloat || p.itemBytes == 0) return core::fail(file, field, "unknown or non-integer list type");
                p.name = std::string(w[4]);
            } else if (w.size() == 3) {
                p.itemBytes = plyTypeBytes(w[1], p.itemSigned, isFloat);
                p.itemFloat = isFloat;
                if (p.itemBytes == 0) return core::fail(file, field, "unknown property type '" + std::string(w[1]) + "'");
                p.name = std::string(w[2]);
            } else {
                return core::fail(file, field, "expected property TYPE NAME or property list COUNT_TYPE ITEM_TYPE NAME");
            }
            elements.back().properties.push_back(p);
        } else {
            return core::fail(file, field, "unknown header keyword '" + std::string(w[0]) + "'");
        }
    }
    if (!ended) return core::fail(file, "header", "the header has no end_header");
    if (format.empty()) return core::fail(file, "header", "the header names no format");
    // Every element item takes at least one byte per property (binary) or two (ASCII: a digit and a separator):
    // counts the rest of the file cannot hold are refused before anything is reserved.
    const long long rest = static_cast<long long>(bytes.size() - lines.offset());
    for (const PlyElement& e : elements) {
        const long long perItem = std::max<long long>(1, static_cast<long long>(e.properties.size())) * (format == "ascii" ? 2 : 1);
        if (e.count > rest / perItem)
            return core::fail(file, "element " + e.name, std::to_string(e.count) + " items cannot fit in the " + std::to_string(rest) + " bytes that follow");
    }
    long long vertices = 0;
    for (const PlyElement& e : elements)
        if (e.name == "vertex") vertices = e.count;
    auto isFaceIndices = [](const PlyElement& e, const PlyProperty& p) {
        return e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
    };
    auto checkIndex = [&](double v, const std::string& where) -> core::Expected<void> {
        if (!(v >= 0.0 && v < double(vertices)))
            return core::fail(file, where, "vertex index " + std::to_string(v) + " is not in [0, " + std::to_string(vertices) + ")");
        return {};
    };
    if (format == "ascii") {
        // One item per line holding exactly its values, each a number of its property's type: then reading the
        // body line by line (here) and as a stream of words (OpenMesh) see the same items. A line-based check of
        // a body whose items spilled across lines passed a count OpenMesh then read as -3 and looped on (fuzzing).
        for (const PlyElement& e : elements)
            for (long long item = 0; item < e.count; ++item) {
                if (!lines.next(l)) return core::fail(file, "element " + e.name, "the file ends after " + std::to_string(item) + " of " + std::to_string(e.count));
                const auto w = words(l);
                std::size_t at = 0;
                const std::string field = lineField(lines.line());
                for (const PlyProperty& p : e.properties) {
                    if (!p.list) {
                        if (at >= w.size()) return core::fail(file, field, "missing value of " + p.name);
                        if (!plyValue(w[at++], p.itemBytes, p.itemSigned, p.itemFloat))
                            return core::fail(file, field, "value '" + std::string(w[at - 1]) + "' of " + p.name + " is not a number of its type");
                        continue;
                    }
                    long long n = 0;
                    if (at >= w.size() || !plyValue(w[at], p.countBytes, p.countSigned, false) || !integer(w[at++], n) || n < 0 ||
                        std::size_t(n) > w.size() - at)
                        return core::fail(file, field, "list " + p.name + " has a bad count");
                    for (long long k = 0; k < n; ++k, ++at) {
                        if (!plyValue(w[at], p.itemBytes, p.itemSigned, p.itemFloat))
                            return core::fail(file, field, "item '" + std::string(w[at]) + "' of list " + p.name + " is not a number of its type");
                        if (!isFaceIndices(e, p)) continue;
                        long long index = 0;
                        if (!integer(w[at], index)) return core::fail(file, field, "vertex index '" + std::string(w[at]) + "' is not an integer");
                        if (auto ok = checkIndex(double(index), field); !ok) return ok;
                    }
                }
                if (at != w.size())
                    return core::fail(file, field, "element " + e.name + " item " + std::to_string(item) + " holds " + std::to_string(w.size()) +
                                                       " values where its properties take " + std::to_string(at));
            }
        return {};
    }
    BinaryReader body(bytes, lines.offset(), format == "binary_big_endian");
    for (const PlyElement& e : elements)
        for (long long item = 0; item < e.count; ++item) {
            const std::string field = "element " + e.name + " item " + std::to_string(item);
            for (const PlyProperty& p : e.properties) {
                double v = 0.0;
                if (!p.list) {
                    if (!body.read(p.itemBytes, p.itemSigned, p.itemFloat, v)) return core::fail(file, field, "the file ends inside it");
                    continue;
                }
                double n = 0.0;
                if (!body.read(p.countBytes, p.countSigned, false, n) || n < 0.0) return core::fail(file, field, "list " + p.name + " has a bad count");
                for (long long k = 0; k < static_cast<long long>(n); ++k) {
                    if (!body.read(p.itemBytes, p.itemSigned, p.itemFloat, v)) return core::fail(file, field, "the file ends inside list " + p.name);
                    if (isFaceIndices(e, p))
                        if (auto ok = checkIndex(v, field); !ok) return ok;
                }
            }
        }
    return {};
}

// STL: binary when the 84-byte header's count matches the length exactly; otherwise it must be ASCII ("solid").
core::Expected<void> checkStl(std::string_view bytes, const std::string& file) {
    if (bytes.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4);
        if (84 + 50 * std::uint64_t(count) == bytes.size()) return {};
    }
    const std::size_t start = bytes.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos || bytes.substr(start, 5) != "solid")
        return core::fail(file, "header", "neither binary STL (84 + 50 x count bytes) nor ASCII STL (solid ...)");
    return {};
}

}  // namespace

core::Expected<void> checkMeshFile(std::string_view bytes, const std::string& extension, const std::string& file) {
    if (extension == ".obj") return checkObj(bytes, file);
    if (extension == ".off") return checkOff(bytes, file);
    if (extension == ".ply") return checkPly(bytes, file);
    if (extension == ".stl") return checkStl(bytes, file);
    return core::fail(file, "", "unsupported mesh format '" + extension + "' (supported: .obj .off .ply .stl)");
}

}  // namespace facet::content
