#include "file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace quintess::io {

Status writeFileAtomically(const std::string& path, std::string_view bytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec))
        return Error{"cannot write '" + path + "': it is a directory"};
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return Error{"cannot write '" + path + "': " + std::strerror(errno)};
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int writeErrno = errno;
    const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    const bool closed = std::fclose(f) == 0;
    if (!written || !flushed || !closed) {
        std::remove(tmp.c_str());
        return Error{"cannot write '" + path + "': " + std::strerror(written ? errno : writeErrno)};
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        return Error{"cannot write '" + path + "': " + std::strerror(e)};
    }
    return {};
}

Result<std::string> readWholeFile(const std::string& path, size_t maxBytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) return Error{"cannot read '" + path + "': it is a directory"};
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return Error{"cannot read '" + path + "': " + std::strerror(errno)};
    std::string data;
    char buffer[1 << 16];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) {
        if (data.size() + n > maxBytes) {
            std::fclose(f);
            return Error{"cannot read '" + path + "': larger than " + std::to_string(maxBytes) +
                         " bytes"};
        }
        data.append(buffer, n);
    }
    const bool failed = std::ferror(f);
    std::fclose(f);
    if (failed) return Error{"cannot read '" + path + "': read error"};
    return data;
}

} // namespace quintess::io
