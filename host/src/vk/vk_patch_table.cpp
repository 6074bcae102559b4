// Uploading a patch table (vk_patch_table.h): control points converted to float, indices padded
// for the texel views, and the texel views where the device has them.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "quintess/vk_patch_table.h"
#include "quintess_shared.h"
#include "vk_internal.h"

namespace quintess {

// The shaders' patch type numbers are PatchType's (GpuPatchTable::type goes to them as is).
static_assert(uint32_t(PatchType::QuinticTriangle) == QUINTESS_PATCH_QUINTIC_TRIANGLE);
static_assert(uint32_t(PatchType::BBSurface) == QUINTESS_PATCH_BB_SURFACE);
static_assert(uint32_t(PatchType::BBCurve) == QUINTESS_PATCH_BB_CURVE);
static_assert(uint32_t(PatchType::GregoryTriangle) == QUINTESS_PATCH_GREGORY_TRIANGLE);
// evaluate_texel.comp reads a Gregory patch's 24 indices as six whole texels.
static_assert(QUINTESS_POINTS_GREGORY_TRIANGLE % 4 == 0);

namespace {

// Formats of the texel views of GpuPatchTable (quintess_shared.h, evaluate_texel.comp).
constexpr VkFormat kPointTexelFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kIndexTexelFormat = VK_FORMAT_R32G32B32A32_UINT;

bool hasUniformTexelFormat(const VulkanContext& ctx, VkFormat format) {
    VkFormatProperties p{};
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice, format, &p);
    return (p.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT) != 0;
}

Result<VkBufferView> createTexelView(VulkanContext& ctx, VkBuffer buffer, VkFormat format) {
    VkBufferViewCreateInfo info = vkStruct<VkBufferViewCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO);
    info.buffer = buffer;
    info.format = format;
    info.offset = 0;
    info.range = VK_WHOLE_SIZE;
    VkBufferView view = VK_NULL_HANDLE;
    QUINTESS_VK_CHECK(vkCreateBufferView(ctx.device, &info, nullptr, &view));
    return view;
}

// The attributes' values, one buffer for all of them (float), and where each one starts.
Status uploadAttributes(VulkanContext& ctx, const PatchTable& table, GpuPatchTable& g) {
    if (table.attributes.empty()) return {};
    std::vector<float> values;
    for (const PatchAttribute& a : table.attributes) {
        if (values.size() + a.values.size() > UINT32_MAX)
            return Error{"patch table attributes: more than 2^32 values"};
        g.attributes.push_back({a.components, uint32_t(values.size())});
        for (double x : a.values) values.push_back(float(x));
    }
    const VkDeviceSize bytes = std::max<size_t>(1, values.size()) * sizeof(float);
    const std::string what = "patch table attributes (" + std::to_string(table.attributes.size()) + " attributes, " +
                             std::to_string(values.size()) + " values)";
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, bytes, what));
    Result<GpuBuffer> buffer = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, what);
    if (!buffer) return buffer.error();
    g.attributeValues = std::move(*buffer);
    Status s = uploadBuffer(ctx, g.attributeValues, values.data(), values.size() * sizeof(float));
    if (!s) return vk::uploadError(what, s.error());
    return {};
}

} // namespace

Result<GpuPatchTable> uploadPatchTable(VulkanContext& ctx, const PatchTable& table) {
    QUINTESS_TRY(validatePatchTable(table));
    GpuPatchTable g;
    g.context = &ctx;
    g.type = table.type;
    g.patchCount = table.patchCount();
    // Zero-sized buffers are invalid: keep at least one element.
    const VkDeviceSize pointBytes = std::max<size_t>(1, table.controlPoints.size()) * sizeof(glm::vec4);
    // Indices padded for the texel view (quintess_shared.h), whole texels of four, then the edge
    // table and its trailer (magic, first index), also whole texels.
    const std::vector<uint32_t> edgeTable = vk::patchEdgeTable(table);
    const size_t edgeBase = (table.controlIndices.size() + QUINTESS_INDEX_TEXEL_PADDING + 3) / 4 * 4;
    const size_t indexCount = edgeBase + edgeTable.size() + 4;
    const VkDeviceSize indexBytes = indexCount * sizeof(uint32_t);
    // The compute evaluator reads through texel views where the device allows them.
    const uint64_t maxTexels = ctx.info.limits.maxTexelBufferElements;
    const bool texel = pointBytes / sizeof(glm::vec4) <= maxTexels && indexCount / 4 <= maxTexels &&
                       hasUniformTexelFormat(ctx, kPointTexelFormat) && hasUniformTexelFormat(ctx, kIndexTexelFormat);
    const VkBufferUsageFlags usage =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | (texel ? VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT : 0);
    const std::string pointsWhat = "patch table control points (" + std::to_string(table.controlPoints.size()) +
                                   " points of " + std::to_string(g.patchCount) + " patches)";
    const std::string indicesWhat = "patch table control indices (" + std::to_string(table.controlIndices.size()) +
                                    " indices of " + std::to_string(g.patchCount) + " patches)";
    // Up front, before any conversion or allocation: each is bound whole as one storage buffer.
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, pointBytes, pointsWhat));
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, indexBytes, indicesWhat));
    Result<GpuBuffer> cp = createBuffer(ctx, pointBytes, usage, MemoryUsage::DeviceLocal, pointsWhat);
    if (!cp) return cp.error();
    g.controlPoints = std::move(*cp);
    Result<GpuBuffer> idx = createBuffer(ctx, indexBytes, usage, MemoryUsage::DeviceLocal, indicesWhat);
    if (!idx) {
        destroyGpuPatchTable(ctx, g);
        return idx.error();
    }
    g.controlIndices = std::move(*idx);
    std::vector<glm::vec4> points(table.controlPoints.size());
    for (size_t i = 0; i < points.size(); ++i) points[i] = glm::vec4(table.controlPoints[i]);
    Status s = uploadBuffer(ctx, g.controlPoints, points.data(), points.size() * sizeof(glm::vec4));
    if (!s) s = vk::uploadError(pointsWhat, s.error());
    if (s) {
        std::vector<uint32_t> indices(indexCount, 0u);
        std::copy(table.controlIndices.begin(), table.controlIndices.end(), indices.begin());
        std::copy(edgeTable.begin(), edgeTable.end(), indices.begin() + ptrdiff_t(edgeBase));
        indices[indexCount - 2] = QUINTESS_EDGE_TABLE_MAGIC;
        indices[indexCount - 1] = uint32_t(edgeBase);
        s = uploadBuffer(ctx, g.controlIndices, indices.data(), indexBytes);
        if (!s) s = vk::uploadError(indicesWhat, s.error());
    }
    if (s && texel) {
        Result<VkBufferView> pv = createTexelView(ctx, g.controlPoints.buffer, kPointTexelFormat);
        if (pv) g.controlPointTexels = *pv;
        Result<VkBufferView> iv = pv ? createTexelView(ctx, g.controlIndices.buffer, kIndexTexelFormat) : pv;
        if (iv) g.controlIndexTexels = *iv;
        if (!iv) s = iv.error();
    }
    if (s) s = uploadAttributes(ctx, table, g);
    if (!s) {
        destroyGpuPatchTable(ctx, g);
        return s.error();
    }
    return g;
}

void destroyGpuPatchTable(VulkanContext& ctx, GpuPatchTable& t) {
    if (t.controlPointTexels) vkDestroyBufferView(ctx.device, t.controlPointTexels, nullptr);
    if (t.controlIndexTexels) vkDestroyBufferView(ctx.device, t.controlIndexTexels, nullptr);
    destroyBuffer(ctx, t.controlPoints);
    destroyBuffer(ctx, t.controlIndices);
    destroyBuffer(ctx, t.attributeValues);
    t.context = nullptr; // the emptied state below then releases nothing
    t = GpuPatchTable{};
}

void GpuPatchTable::swap(GpuPatchTable& o) noexcept {
    std::swap(type, o.type);
    std::swap(patchCount, o.patchCount);
    controlPoints.swap(o.controlPoints);
    controlIndices.swap(o.controlIndices);
    std::swap(controlPointTexels, o.controlPointTexels);
    std::swap(controlIndexTexels, o.controlIndexTexels);
    attributeValues.swap(o.attributeValues);
    attributes.swap(o.attributes);
    std::swap(context, o.context);
}

GpuPatchTable& GpuPatchTable::operator=(GpuPatchTable&& o) noexcept {
    GpuPatchTable old(std::move(o));
    swap(old); // old releases what this held
    return *this;
}

GpuPatchTable::~GpuPatchTable() {
    if (context) destroyGpuPatchTable(*context, *this);
}

} // namespace quintess
