// PNG input/output through Debian's libstb (stb_image, stb_image_write).
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "io/file_io.h"
#include "quintess/image.h"

namespace quintess {

Result<Image> readPng(const std::string& path) {
    Result<std::string> bytes = io::readWholeFile(path, size_t(1) << 30);
    if (!bytes) return bytes.error();
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes->data()),
                                          int(bytes->size()), &w, &h, &channels, 4);
    if (!data) return Error{"cannot read '" + path + "': not a readable image (" + stbi_failure_reason() + ")"};
    Image image;
    image.width = uint32_t(w);
    image.height = uint32_t(h);
    image.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    return image;
}

Status writePng(const Image& image, const std::string& path) {
    if (image.width == 0 || image.height == 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
        return Error{"cannot write '" + path + "': image is empty or has the wrong size"};
    std::string encoded;
    auto sink = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
    };
    if (!stbi_write_png_to_func(sink, &encoded, int(image.width), int(image.height), 4,
                                image.rgba.data(), int(image.width) * 4))
        return Error{"cannot write '" + path + "': PNG encoding failed"};
    return io::writeFileAtomically(path, encoded);
}

} // namespace quintess
