// The host-memory check of tessellateAndCapture and tessellateToMesh (vk_tessellation.h): what
// their results take at a uniform level, or at most at adaptive levels, against what the machine
// has, before any GPU work.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

#include "quintess/vk_tessellation.h"
#include "vk_internal.h"

namespace quintess {
namespace {

// Bytes per primitive of tessellateToMesh at its peak: the captured record (160 bytes), the
// mesh's share of positions, normals, indices and corner coordinates, and the vertex and
// duplicate maps (docs/PERFORMANCE.md, "Host memory", has the measurements).
constexpr double kMeshBytesPerPrimitive = 400.0;

// MemAvailable of /proc/meminfo in bytes; 0 where there is none.
uint64_t memAvailable() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    uint64_t kib = 0;
    while (in >> key) {
        if (key == "MemAvailable:" && in >> kib) return kib * 1024;
        in.ignore(1 << 12, '\n');
    }
    return 0;
}

// Bytes of one patch's results when its edges reach `level` in a draw split `k` ways
// (tessellationSplit): k^2 sub-patches (k for curves), each at the odd level at or above
// level / k, which fractional odd spacing gives every edge (the sub-patches' shared points
// counted once per sub-patch: an upper bound).
double patchBytes(PatchType type, float level, uint32_t k, bool mesh) {
    const double sub = std::max(1.0, double(level) / double(k));
    const double m = 2.0 * std::ceil((sub - 1.0) / 2.0) + 1.0;
    const bool triangle = isTrianglePatch(type), curve = type == PatchType::BBCurve;
    const double subPatches = double(tessellationSubPatches(k, type));
    if (mesh) {
        // A triangle at odd level m is (m + 1) / 2 concentric rings: 1.5 (m^2 - 1) + 1 triangles.
        const double primitives = curve ? m : triangle ? 1.5 * (m * m - 1.0) + 1.0 : 2.0 * m * m;
        return kMeshBytesPerPrimitive * primitives * subPatches;
    }
    // Triangles: 3 j vertices on the ring of j segments per side, j = m, m - 2, ..., 1.
    const double rings = (m + 1.0) / 2.0;
    const double vertices = curve ? m + 1.0 : triangle ? 3.0 * rings * rings : (m + 1.0) * (m + 1.0);
    return double(sizeof(gpu::GpuTessVertex)) * vertices * subPatches;
}

uint64_t adaptiveBytes(PatchType type, const std::vector<float>& patchLevels, uint32_t k, bool mesh) {
    double bytes = 0.0;
    for (float level : patchLevels) bytes += patchBytes(type, level, k, mesh);
    return uint64_t(bytes);
}

} // namespace

uint64_t tessellationHostBytes(PatchType type, uint32_t patchCount, const TessellationParams& params, bool mesh) {
    if (params.adaptivePixels > 0.0f) return 0;
    return uint64_t(patchBytes(type, params.uniformLevel, tessellationSplit(params), mesh) * patchCount);
}

uint64_t tessellationHostBytes(const PatchTable& table, const TessellationParams& params, bool mesh) {
    if (params.adaptivePixels <= 0.0f) return tessellationHostBytes(table.type, table.patchCount(), params, mesh);
    return adaptiveBytes(table.type, vk::adaptivePatchLevelBounds(table, params), tessellationSplit(params), mesh);
}

Result<uint64_t> availableHostMemory() {
    if (const char* env = std::getenv("QUINTESS_HOST_MEMORY_LIMIT"); env && *env) {
        Result<VkDeviceSize> limit = parseByteCount(env);
        if (!limit) return Error{"QUINTESS_HOST_MEMORY_LIMIT: " + limit.error().message};
        return uint64_t(*limit);
    }
    if (const uint64_t m = memAvailable()) return m;
#if defined(_SC_AVPHYS_PAGES) && defined(_SC_PAGESIZE)
    const long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    if (pages > 0 && size > 0) return uint64_t(pages) * uint64_t(size);
#endif
    return uint64_t(0);
}

Status checkHostMemory(const std::string& who, const std::string& what, uint64_t needBytes) {
    Result<uint64_t> have = availableHostMemory();
    if (!have) return Error{who + ": " + have.error().message};
    if (*have == 0 || needBytes <= *have) return {};
    const char* env = std::getenv("QUINTESS_HOST_MEMORY_LIMIT");
    const std::string source = env && *env ? "QUINTESS_HOST_MEMORY_LIMIT=" + std::string(env) : "the machine's available memory";
    return Error{who + ": " + what + " needs about " + vk::byteCount(needBytes) + " of host memory, " +
                 vk::byteCount(*have) + " are available (" + source + ")"};
}

namespace vk {

Status checkTessellationHostMemory(const char* who, PatchType type, uint32_t patchCount, const TessellationParams& params,
                                   bool mesh) {
    char what[128];
    std::snprintf(what, sizeof what, "level %g on %u patches (%s)", double(params.uniformLevel), patchCount,
                  mesh ? "the captured primitives and the mesh built from them" : "the captured vertices");
    return checkHostMemory(who, what, tessellationHostBytes(type, patchCount, params, mesh));
}

Status checkTessellationHostMemory(const char* who, const PatchTable& table, const TessellationParams& params, bool mesh) {
    if (params.adaptivePixels <= 0.0f) return checkTessellationHostMemory(who, table.type, table.patchCount(), params, mesh);
    const std::vector<float> levels = adaptivePatchLevelBounds(table, params);
    const float highest = levels.empty() ? 1.0f : *std::max_element(levels.begin(), levels.end());
    char what[160];
    std::snprintf(what, sizeof what, "adaptive levels of %g px (up to level %.0f) on %u patches (%s)",
                  double(params.adaptivePixels), std::ceil(double(highest)), table.patchCount(),
                  mesh ? "the captured primitives and the mesh built from them" : "the captured vertices");
    return checkHostMemory(who, what, adaptiveBytes(table.type, levels, tessellationSplit(params), mesh));
}

} // namespace vk
} // namespace quintess
