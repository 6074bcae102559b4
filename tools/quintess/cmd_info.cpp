// quintess info [--device SEL] [--all] [--validation]
//
// Prints the Vulkan device quintess would use (the same choice as the library: --device, else
// env QUINTESS_DEVICE, else automatic), its driver and API version, and the features and
// limits the tessellation and compute evaluators depend on, and the driver workarounds (which this
// device needs, which are applied). Errors go to stderr, exit 2.
#include <cstdio>
#include <string>

#include "commands.h"
#include "quintess/vk_context.h"
#include "../../shaders/quintess_shared.h"

namespace quintess::cli {
namespace {

struct InfoArgs {
    std::string device;
    bool all = false;
    bool validation = false;
};

const char* yesNo(VkBool32 b) { return b ? "yes" : "no"; }

void printDevice(const VulkanDeviceInfo& d, bool chosen) {
    std::printf("%s %u: %s (%s)\n", chosen ? "device" : "  device", d.index, d.name.c_str(),
                deviceTypeName(d.type));
    if (!chosen) return;
    std::printf("  driver:        %s (%s), version 0x%x\n", d.driverName.c_str(), d.driverInfo.c_str(),
                d.driverVersion);
    std::printf("  Vulkan API:    %s\n", apiVersionString(d.apiVersion).c_str());
    std::printf("  vendor/device: 0x%04x / 0x%04x\n", d.vendorId, d.deviceId);
    std::printf("features (supported / enabled):\n");
    for (const char* f : {"tessellationShader", "vertexPipelineStoresAndAtomics", "fillModeNonSolid",
                          "shaderFloat64", "geometryShader", "wideLines", "fragmentStoresAndAtomics",
                          "pipelineStatisticsQuery"})
        std::printf("  %-32s %-3s / %s\n", f, yesNo(*findFeature(d.supported, f)),
                    yesNo(*findFeature(d.enabled, f)));
    const VkPhysicalDeviceLimits& l = d.limits;
    std::printf("limits:\n");
    std::printf("  maxTessellationGenerationLevel   %u\n", l.maxTessellationGenerationLevel);
    std::printf("  maxTessellationPatchSize         %u (quintess fetches control points from storage "
                "buffers; a quintic patch has %d)\n", l.maxTessellationPatchSize, QUINTESS_POINTS_QUINTIC_TRIANGLE);
    std::printf("  maxTessellationEvaluationOutputComponents %u\n", l.maxTessellationEvaluationOutputComponents);
    std::printf("  maxComputeWorkGroupInvocations   %u (evaluator uses %d)\n", l.maxComputeWorkGroupInvocations,
                QUINTESS_EVAL_WORKGROUP_SIZE);
    std::printf("  maxComputeWorkGroupCount[0]      %u\n", l.maxComputeWorkGroupCount[0]);
    std::printf("  maxStorageBufferRange            %u\n", l.maxStorageBufferRange);
    std::printf("  maxPushConstantsSize             %u\n", l.maxPushConstantsSize);
    std::printf("  maxImageDimension2D              %u\n", l.maxImageDimension2D);
    std::printf("  subgroupSize                     %u\n", d.subgroupSize);
    std::printf("  host-visible memory all coherent %s\n", d.memoryHostCoherentOnly ? "yes" : "no");
    std::printf("workarounds (needed here / applied):\n");
    for (const DriverWorkaround& w : driverWorkarounds(d))
        std::printf("  %-44s %-3s / %-3s  %s\n", w.name.c_str(), w.needed ? "yes" : "no", w.active ? "yes" : "no",
                    w.effect.c_str());
}

int runInfo(const InfoArgs& a) {
    VulkanContextOptions o;
    o.device = a.device;
    o.validation = a.validation;
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext(o);
    if (!ctx) return fail("info", ctx.error().message);
    printDevice((*ctx)->info, true);
    if (a.validation) std::printf("validation:      on (%zu messages)\n", validationIssueCount(**ctx));
    if (a.all) {
        Result<std::vector<VulkanDeviceInfo>> devices = listVulkanDevices();
        if (!devices) return fail("info", devices.error().message);
        std::printf("all devices:\n");
        for (const VulkanDeviceInfo& d : *devices) printDevice(d, false);
    }
    return std::fflush(stdout) == 0 ? 0 : fail("info", "cannot write to standard output");
}

} // namespace

void addInfoCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* cmd = app.add_subcommand(
        "info", "Print the Vulkan device quintess uses: driver, API version, and the features and "
                "limits that matter (tessellation levels, patch size, subgroup size, ...)");
    cmd->add_option("--device", args->device,
                    "Device index or name substring (default: env QUINTESS_DEVICE, else automatic: "
                    "discrete > integrated > virtual > CPU)");
    cmd->add_flag("--all", args->all, "Also list every device the Vulkan loader sees");
    cmd->add_flag("--validation", args->validation,
                  "Enable VK_LAYER_KHRONOS_validation (also env QUINTESS_VALIDATION=1)");
    cmd->callback([args, &exitCode] { exitCode = runInfo(*args); });
}

} // namespace quintess::cli
