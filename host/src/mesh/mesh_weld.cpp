// Welding triangle soups (STL, glTF) by exact position.
//
// Sorting the corners by position groups equal ones: O(n log n) and deterministic, unlike a hash
// of the coordinates' bits, and 0 and -0 compare equal as the same point should.
#include <algorithm>
#include <numeric>

#include "mesh_readers.h"

namespace quintess::mesh {

void weldCorners(const std::vector<glm::dvec3>& cornerPositions, TriangleMesh& mesh) {
    const uint32_t cornerCount = uint32_t(cornerPositions.size());
    std::vector<uint32_t> order(cornerCount);
    std::iota(order.begin(), order.end(), 0u);
    const auto less = [&](uint32_t a, uint32_t b) {
        const glm::dvec3 &p = cornerPositions[a], &q = cornerPositions[b];
        if (p.x != q.x) return p.x < q.x;
        if (p.y != q.y) return p.y < q.y;
        if (p.z != q.z) return p.z < q.z;
        return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    // Each group's first corner (in file order) represents it; vertices are numbered by it.
    std::vector<uint32_t> representative(cornerCount);
    for (uint32_t i = 0; i < cornerCount;) {
        uint32_t j = i + 1;
        while (j < cornerCount && cornerPositions[order[j]] == cornerPositions[order[i]]) ++j;
        for (uint32_t k = i; k < j; ++k) representative[order[k]] = order[i];
        i = j;
    }
    constexpr uint32_t kUnnumbered = UINT32_MAX;
    std::vector<uint32_t> vertexOf(cornerCount, kUnnumbered);
    mesh.positions.clear();
    mesh.triangles.assign(cornerCount / 3, {0, 0, 0});
    for (uint32_t c = 0; c < cornerCount; ++c) {
        uint32_t& v = vertexOf[representative[c]];
        if (v == kUnnumbered) {
            v = uint32_t(mesh.positions.size());
            mesh.positions.push_back(cornerPositions[c]);
        }
        mesh.triangles[c / 3][c % 3] = v;
    }
}

} // namespace quintess::mesh
