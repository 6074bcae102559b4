// The host-memory check of tessellateAndCapture and tessellateToMesh (vk_tessellation.h): what
// their results take at a uniform level, against what the machine has, before any GPU work.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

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

} // namespace

uint64_t tessellationHostBytes(PatchType type, uint32_t patchCount, const TessellationParams& params, bool mesh) {
    if (params.adaptivePixels > 0.0f) return 0;
    // Fractional odd spacing: every edge gets the odd segment count at or above the level.
    const double n = 2.0 * std::ceil((std::max(1.0, double(params.uniformLevel)) - 1.0) / 2.0) + 1.0;
    const bool triangle = isTrianglePatch(type), curve = type == PatchType::BBCurve;
    if (mesh) {
        // A triangle at odd level n is (n + 1) / 2 concentric rings: 1.5 (n^2 - 1) + 1 triangles.
        const double primitives = curve ? n : triangle ? 1.5 * (n * n - 1.0) + 1.0 : 2.0 * n * n;
        return uint64_t(kMeshBytesPerPrimitive * primitives * patchCount);
    }
    // Triangles: 3 m vertices on the ring of m segments per side, m = n, n - 2, ..., 1.
    const double rings = (n + 1.0) / 2.0;
    const double vertices = curve ? n + 1.0 : triangle ? 3.0 * rings * rings : (n + 1.0) * (n + 1.0);
    return uint64_t(double(sizeof(gpu::GpuTessVertex)) * vertices * patchCount);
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

} // namespace vk
} // namespace quintess
