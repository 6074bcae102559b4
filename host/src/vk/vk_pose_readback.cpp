// posePatchesGpu (vk_pose.h): PosePlan::update's interface on the GPU, for the command line and
// the tests. One submission per pose: the inputs come from host-visible buffers, the control
// points and sector normals go back through host-visible copies.
#include <algorithm>
#include <string>
#include <vector>

#include "pose/pose_internal.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_pose.h"
#include "vk_internal.h"

namespace quintess {

namespace {

Result<GpuBuffer> hostBuffer(VulkanContext& ctx, VkDeviceSize bytes, const std::string& what) {
    bytes = std::max<VkDeviceSize>(bytes, 16);
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, bytes, what));
    return createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible, what);
}

// The host-visible buffers of posePatchesGpu, made on its first call.
Status ensureHostBuffers(VulkanContext& ctx, GpuPosePlan& g) {
    if (g.hostPoints.buffer) return {};
    struct Wanted {
        GpuBuffer* buffer;
        VkDeviceSize bytes;
        std::string what;
    };
    const Wanted wanted[4] = {
        {&g.hostPositions, VkDeviceSize(g.vertexCount) * 3 * sizeof(float),
         "posePatchesGpu: positions (" + std::to_string(g.vertexCount) + ")"},
        {&g.hostNormals, g.needsNormals ? VkDeviceSize(g.triangleCount) * 9 * sizeof(float) : 0,
         "posePatchesGpu: corner normals (" + std::to_string(3 * uint64_t(g.triangleCount)) + ")"},
        {&g.hostSectors, VkDeviceSize(g.sectorCount) * sizeof(gpu::GpuPoseSector),
         "posePatchesGpu: sectors read back (" + std::to_string(g.sectorCount) + ")"},
        {&g.hostPoints, VkDeviceSize(g.controlPointCount) * sizeof(glm::vec4),
         "posePatchesGpu: control points read back (" + std::to_string(g.controlPointCount) + ")"}};
    for (const Wanted& w : wanted) {
        Result<GpuBuffer> b = hostBuffer(ctx, w.bytes, w.what);
        if (!b) {
            for (const Wanted& made : wanted) destroyBuffer(ctx, *made.buffer);
            return b.error();
        }
        *w.buffer = std::move(*b);
    }
    return {};
}

Status uploadFloats(VulkanContext& ctx, GpuBuffer& buffer, std::span<const glm::dvec3> values) {
    std::vector<float> floats(3 * values.size());
    for (size_t i = 0; i < values.size(); ++i)
        for (int k = 0; k < 3; ++k) floats[3 * i + k] = float(values[i][k]);
    return uploadBuffer(ctx, buffer, floats.data(), floats.size() * sizeof(float));
}

// Records the pass between timestamps, then the copies of the control points and the sectors
// into the host-visible buffers.
Status submitPose(VulkanContext& ctx, GpuPosePlan& g, const GpuPatchTable& gpuTable) {
    GpuPoseInputs inputs;
    inputs.positions = {g.hostPositions.buffer, 0, 3, 3};
    if (g.needsNormals) inputs.cornerNormals = {g.hostNormals.buffer, 0, 3, 3};
    Status recorded;
    Status submitted = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        if (g.timestamps) {
            vkCmdResetQueryPool(cmd, g.timestamps, 0, 2);
            vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, g.timestamps, 0);
        }
        recorded = recordPosePatches(ctx, g, cmd, inputs, gpuTable);
        if (!recorded) return;
        if (g.timestamps) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, g.timestamps, 1);
        const VkBufferCopy points{0, 0, VkDeviceSize(g.controlPointCount) * sizeof(glm::vec4)};
        vkCmdCopyBuffer(cmd, gpuTable.controlPoints.buffer, g.hostPoints.buffer, 1, &points);
        const VkBufferCopy sectors{0, 0, VkDeviceSize(g.sectorCount) * sizeof(gpu::GpuPoseSector)};
        vkCmdCopyBuffer(cmd, g.sectors.buffer, g.hostSectors.buffer, 1, &sectors);
        recordHostReadBarrier(cmd);
    });
    if (!recorded) return recorded;
    return submitted;
}

double gpuMicroseconds(VulkanContext& ctx, const GpuPosePlan& g) {
    uint64_t ticks[2] = {};
    if (!g.timestamps ||
        vkGetQueryPoolResults(ctx.device, g.timestamps, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) != VK_SUCCESS)
        return -1.0;
    return double(ticks[1] - ticks[0]) * g.timestampPeriod * 1e-3;
}

} // namespace

Status posePatchesGpu(VulkanContext& ctx, GpuPosePlan& g, const GpuPatchTable& gpuTable,
                      std::span<const glm::dvec3> positions, std::span<const glm::dvec3> cornerNormals,
                      PatchTable& table, GpuPoseReport* report) {
    QUINTESS_TRY(pose::checkPoseInputs(g.vertexCount, g.triangles, g.needsNormals, positions, cornerNormals));
    if (table.type != PatchType::GregoryTriangle || table.controlPoints.size() != g.controlPointCount ||
        table.controlIndices.size() != size_t(g.triangleCount) * pointsPerPatch(table.type) ||
        table.source.points.size() != g.vertexCount || table.source.cornerNormals.size() != 3 * size_t(g.triangleCount))
        return Error{"pose: the patch table does not come from this plan (use a copy of restTable())"};
    QUINTESS_TRY(ensureHostBuffers(ctx, g));
    QUINTESS_TRY(uploadFloats(ctx, g.hostPositions, positions));
    if (g.needsNormals) QUINTESS_TRY(uploadFloats(ctx, g.hostNormals, cornerNormals));
    QUINTESS_TRY(submitPose(ctx, g, gpuTable));
    std::vector<glm::vec4> points(g.controlPointCount);
    QUINTESS_TRY(readbackBuffer(ctx, g.hostPoints, points.data(), points.size() * sizeof(glm::vec4)));
    std::vector<gpu::GpuPoseSector> sectors(g.sectorCount);
    QUINTESS_TRY(readbackBuffer(ctx, g.hostSectors, sectors.data(), sectors.size() * sizeof(gpu::GpuPoseSector)));

    for (size_t i = 0; i < points.size(); ++i) table.controlPoints[i] = glm::dvec4(points[i]);
    std::copy(positions.begin(), positions.end(), table.source.points.begin());
    for (size_t c = 0; c < table.source.cornerNormals.size(); ++c)
        table.source.cornerNormals[c] = glm::dvec3(glm::vec3(sectors[g.cornerSector[c]].normal));
    if (!report) return {};
    *report = GpuPoseReport{};
    for (const gpu::GpuPoseSector& s : sectors) {
        if (s.foldedCorners == 0) continue;
        if (report->foldedCorners == 0)
            report->firstFoldedVertex = g.triangles[s.firstFoldedCorner / 3][s.firstFoldedCorner % 3];
        report->foldedCorners += s.foldedCorners;
    }
    report->gpuMicroseconds = gpuMicroseconds(ctx, g);
    return {};
}

} // namespace quintess
