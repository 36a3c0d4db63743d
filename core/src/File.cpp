// File IO with errors by value; atomic saves through a temporary file and rename(2).
#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <facet/core/File.hpp>

namespace facet::core {

Expected<std::string> readFile(const std::filesystem::path& path, std::size_t maxBytes) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return fail(path.string(), "", std::filesystem::exists(path, ec) ? "not a regular file" : "file not found");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return fail(path.string(), "", "cannot read size: " + ec.message());
    if (size > maxBytes)
        return fail(path.string(), "", "file is " + std::to_string(size) + " bytes, over the limit of " +
                                           std::to_string(maxBytes));
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(path.string(), "", std::string("cannot open: ") + std::strerror(errno));
    std::string bytes(size, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    if (!in) return fail(path.string(), "", "read failed");
    return bytes;
}

Expected<void> writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
    const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return fail(path.string(), "", std::string("cannot create temporary file: ") + std::strerror(errno));
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string reason = std::strerror(errno);
            ::close(fd);
            ::unlink(tmp.c_str());
            return fail(path.string(), "", "write failed: " + reason);
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(tmp.c_str());
        return fail(path.string(), "", "flush failed: " + reason);
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(tmp.c_str());
        return fail(path.string(), "", "rename failed: " + reason);
    }
    return {};
}

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace facet::core
