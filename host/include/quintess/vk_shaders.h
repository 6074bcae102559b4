// quintess — the SPIR-V the library embeds (the stages of shaders/, compiled at build time) and
// shader modules made from it or from a caller's SPIR-V.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "quintess/vk_context.h"

namespace quintess {

/// The embedded SPIR-V of a shader of shaders/ by file name ("evaluate.comp"); empty if none.
std::span<const uint32_t> findEmbeddedSpirv(std::string_view name);
/// Names of all embedded shaders.
std::vector<std::string_view> embeddedSpirvNames();

Result<VkShaderModule> createShaderModule(VulkanContext& ctx, std::span<const uint32_t> spirv);
/// createShaderModule(findEmbeddedSpirv(name)); error if there is no such shader.
Result<VkShaderModule> createEmbeddedShaderModule(VulkanContext& ctx, std::string_view name);

} // namespace quintess
