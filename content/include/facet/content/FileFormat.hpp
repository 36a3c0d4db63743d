#pragma once
// What a file is, decided by its extension in any case ("Shot.EXR" is an EXR): the one place the engine and the
// CLI map extensions to formats, so that a name that passes validation is written as it says.
#include <filesystem>

namespace facet::content {

enum class FileFormat { Unknown, Png, Jpeg, Tga, Exr, Hdr, Gltf, Glb, SceneJson };

FileFormat fileFormatOf(const std::filesystem::path& path);
inline bool isHdrImage(FileFormat f) { return f == FileFormat::Exr || f == FileFormat::Hdr; }
inline bool isImage(FileFormat f) { return isHdrImage(f) || f == FileFormat::Png || f == FileFormat::Jpeg || f == FileFormat::Tga; }
inline bool isModel(FileFormat f) { return f == FileFormat::Gltf || f == FileFormat::Glb; }

}  // namespace facet::content
