// The driver workarounds of quintess and where each is needed (vk_context.h, docs/LAVAPIPE.md).
// Keep this list in step with the code it describes: it is what tools/gpu-check.sh shows.
#include <string>
#include <vector>

#include "quintess/vk_context.h"
#include "quintess/vk_tessellation.h"
#include "quintess_shared.h"

namespace quintess {

std::vector<DriverWorkaround> driverWorkarounds(const VulkanDeviceInfo& d) {
    const bool lavapipe = d.driverId == VK_DRIVER_ID_MESA_LLVMPIPE;
    const bool cpu = d.type == VK_PHYSICAL_DEVICE_TYPE_CPU;
    const uint32_t push = d.limits.maxPushConstantsSize;
    const uint32_t callerPush = push > sizeof(gpu::GpuTessParams) ? push - uint32_t(sizeof(gpu::GpuTessParams)) : 0;
    std::vector<DriverWorkaround> w;
    w.push_back({"batched tessellated draws", lavapipe, batchesTessellatedDraws(d),
                 "on CPU devices every tessellated draw is split into vkCmdDraws of at most 64 patches and "
                 "~60,000 vertices (recordPatchDraws, tessellationPatchesPerDraw); lavapipe garbles larger "
                 "ones. GPUs draw every patch in one vkCmdDraw (quintess-bench: cull_batching_time_ratio "
                 "is what batching would cost)"});
    w.push_back({"stripe widths from the interpolated normal", lavapipe, true,
                 "render_surface.frag's zebra and isophote stripes take fwidth of the evaluation stage's "
                 "interpolated normal, since lavapipe's helper invocations read zeros from storage buffers. "
                 "Elsewhere: antialiasing widths from a normal that differs from the per-fragment one only "
                 "within a triangle's interpolation"});
    w.push_back({"repeated captured primitives dropped", lavapipe, true,
                 "tessellateToMesh keeps each captured vertex triple once (lavapipe repeats some at high "
                 "adaptive levels). Elsewhere: one hash lookup per primitive, nothing dropped"});
    w.push_back({"push constants within 128 bytes", push <= 128, true,
                 "GpuTessParams takes " + std::to_string(sizeof(gpu::GpuTessParams)) +
                     " bytes; a caller's own push constants get the rest of maxPushConstantsSize (" +
                     std::to_string(push) + " here: " + std::to_string(callerPush) +
                     " bytes), checked against this device's limit"});
    w.push_back({"control points from storage buffers", d.limits.maxTessellationPatchSize < QUINTESS_MAX_POINTS_PER_PATCH,
                 true,
                 "every pipeline draws one vertex per patch and fetches its control points, so no patch needs "
                 "maxTessellationPatchSize (" + std::to_string(d.limits.maxTessellationPatchSize) + " here, " +
                     std::to_string(QUINTESS_MAX_POINTS_PER_PATCH) + " points at most per patch)"});
    w.push_back({"displacement sampled by hand", d.limits.subTexelPrecisionBits < 17, true,
                 "height texels are a storage buffer filtered bilinearly in the stage, since a sampler's "
                 "weights have subTexelPrecisionBits (" + std::to_string(d.limits.subTexelPrecisionBits) +
                     " here) and 1e-5 agreement with the CPU needs about 17. Elsewhere: the same heights"});
    w.push_back({"compute evaluator unrolled per patch type", cpu, true,
                 "one specialised, fully unrolled compute pipeline per patch type and output set, reading "
                 "control points through texel buffers, since a CPU device runs both sides of every branch. "
                 "Elsewhere: more pipelines, each compiled on first use"});
    return w;
}

} // namespace quintess
