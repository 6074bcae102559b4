// The displacement buffer of the tessellation stages (uploadDisplacement, vk_tessellation.h):
// the header and the heights in float, which quintess_displace.glsl samples by hand.
#include <cstring>
#include <string>
#include <vector>

#include "quintess/vk_tessellation.h"
#include "vk_internal.h"

namespace quintess {

Result<GpuBuffer> uploadDisplacement(VulkanContext& ctx, const PatchTable& table, const Displacement& d) {
    Result<uint32_t> uv = displacementAttribute(table, d);
    if (!uv) return uv.error();
    size_t uvOffset = 0;
    for (uint32_t k = 0; k < *uv; ++k) uvOffset += table.attributes[k].values.size();
    const Image& image = *d.height;
    const size_t texels = size_t(image.width) * image.height;
    const std::string what = "displacement height texture (" + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + ")";
    const VkDeviceSize bytes = sizeof(gpu::GpuDisplacementHeader) + texels * sizeof(float);
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, bytes, what));
    std::vector<float> data(bytes / sizeof(float));
    gpu::GpuDisplacementHeader header{};
    header.scale = float(d.scale);
    header.mid = float(d.mid);
    header.width = image.width;
    header.height = image.height;
    header.uvOffset = uint32_t(uvOffset);
    header.enabled = 1;
    header.bound = float(displacementBound(d));
    std::memcpy(data.data(), &header, sizeof header);
    float* heights = data.data() + sizeof(header) / sizeof(float);
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) heights[size_t(y) * image.width + x] = float(heightTexel(image, x, y));
    return createStorageBuffer(ctx, data.data(), bytes, what);
}

} // namespace quintess
