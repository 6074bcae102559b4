// quintess animate --device vulkan: the Vulkan compute construction (pending: gpu_pose.h).
#include "commands.h"

namespace quintess::cli {

int animateOnVulkan(const std::string&, const std::vector<std::string>&, const std::string&, const G1Options&) {
    return fail("animate", "--device vulkan is not available in this build yet");
}

} // namespace quintess::cli
