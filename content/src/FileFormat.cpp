#include <facet/content/FileFormat.hpp>
#include <facet/core/File.hpp>

namespace facet::content {

FileFormat fileFormatOf(const std::filesystem::path& path) {
    const std::string ext = core::lowerExtension(path);
    if (ext == ".png") return FileFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return FileFormat::Jpeg;
    if (ext == ".tga") return FileFormat::Tga;
    if (ext == ".exr") return FileFormat::Exr;
    if (ext == ".hdr") return FileFormat::Hdr;
    if (ext == ".gltf") return FileFormat::Gltf;
    if (ext == ".glb") return FileFormat::Glb;
    if (ext == ".json") return FileFormat::SceneJson;
    return FileFormat::Unknown;
}

}  // namespace facet::content
