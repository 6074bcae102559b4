// See cpu_tessellate.h; the displacement of each vertex is the library's (displacement.h).
#include "cpu_tessellate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "quintess/displacement.h"
#include "quintess/evaluate.h"

namespace quintess::cli {
namespace {

// The control point a patch corner interpolates (as vk_tessellation_mesh.cpp keys corners).
uint32_t cornerKey(const PatchTable& t, uint32_t patch, int c) {
    static constexpr uint32_t kTriangle[3] = {0, 5, 20};
    static constexpr uint32_t kQuad[4] = {5, 6, 10, 9};
    static constexpr uint32_t kCurve[2] = {1, 2};
    const uint32_t local = isTrianglePatch(t.type) ? kTriangle[c] : t.type == PatchType::BBSurface ? kQuad[c] : kCurve[c];
    return t.controlIndices[size_t(patch) * pointsPerPatch(t.type) + local];
}

class CpuTessellation {
public:
    CpuTessellation(const PatchTable& table, uint32_t level, const Displacement* d, uint32_t uv)
        : t_(table), n_(level), d_(d), uv_(uv) {
        mesh_.lines = table.type == PatchType::BBCurve;
    }

    TessellatedMesh run() {
        for (uint32_t p = 0; p < t_.patchCount(); ++p) {
            if (mesh_.lines) curve(p);
            else if (isTrianglePatch(t_.type)) triangle(p);
            else quad(p);
        }
        return std::move(mesh_);
    }

private:
    // Vertex (i, j) / n of a triangle patch: corners, edges (e0: j = 0; e1: i + j = n; e2: i = 0)
    // and inside.
    uint32_t triangleVertex(uint32_t p, uint32_t i, uint32_t j) {
        const uint32_t n = n_;
        if (i == 0 && j == 0) return corner(p, 0, 0, 0);
        if (i == n) return corner(p, 1, 1, 0);
        if (j == n) return corner(p, 2, 0, 1);
        if (j == 0) return edge(p, 0, 1, i, i, j);
        if (i + j == n) return edge(p, 1, 2, j, i, j);
        if (i == 0) return edge(p, 2, 0, n - j, i, j);
        return inner(p, i, j);
    }

    // Vertex (i, j) / n of a quad patch; corners (0,0) (1,0) (1,1) (0,1), edge e from corner e.
    uint32_t quadVertex(uint32_t p, uint32_t i, uint32_t j) {
        const uint32_t n = n_;
        if (j == 0) return i == 0 ? corner(p, 0, 0, 0) : i == n ? corner(p, 1, 1, 0) : edge(p, 0, 1, i, i, j);
        if (j == n) return i == 0 ? corner(p, 3, 0, 1) : i == n ? corner(p, 2, 1, 1) : edge(p, 2, 3, n - i, i, j);
        if (i == n) return edge(p, 1, 2, j, i, j);
        if (i == 0) return edge(p, 3, 0, n - j, i, j);
        return inner(p, i, j);
    }

    void triangle(uint32_t p) {
        for (uint32_t j = 0; j < n_; ++j)
            for (uint32_t i = 0; i + j < n_; ++i) {
                face(p, {i, j}, {i + 1, j}, {i, j + 1}, true);
                if (i + j + 1 < n_) face(p, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}, true);
            }
    }

    void quad(uint32_t p) {
        for (uint32_t j = 0; j < n_; ++j)
            for (uint32_t i = 0; i < n_; ++i) {
                face(p, {i, j}, {i + 1, j}, {i + 1, j + 1}, false);
                face(p, {i, j}, {i + 1, j + 1}, {i, j + 1}, false);
            }
    }

    void curve(uint32_t p) {
        for (uint32_t i = 0; i < n_; ++i)
            for (uint32_t k : {i, i + 1}) {
                const uint32_t v = k == 0 ? corner(p, 0, 0, 0) : k == n_ ? corner(p, 1, 1, 0) : inner(p, k, 0);
                mesh_.indices.push_back(v);
                mesh_.cornerCoords.push_back({p, double(k) / n_, 0.0});
            }
    }

    void face(uint32_t p, std::array<uint32_t, 2> a, std::array<uint32_t, 2> b, std::array<uint32_t, 2> c, bool tri) {
        for (const auto& [i, j] : {a, b, c}) {
            mesh_.indices.push_back(tri ? triangleVertex(p, i, j) : quadVertex(p, i, j));
            mesh_.cornerCoords.push_back({p, double(i) / n_, double(j) / n_});
        }
    }

    uint32_t corner(uint32_t p, int c, uint32_t i, uint32_t j) {
        return lookup({0, cornerKey(t_, p, c), 0}, p, i * n_, j * n_);
    }
    // Point k (from corner a's side) of the edge from corner a to corner b.
    uint32_t edge(uint32_t p, int a, int b, uint32_t k, uint32_t i, uint32_t j) {
        const uint32_t ka = cornerKey(t_, p, a), kb = cornerKey(t_, p, b);
        return lookup({1, (uint64_t(std::min(ka, kb)) << 32) | std::max(ka, kb), ka < kb ? k : n_ - k}, p, i, j);
    }
    uint32_t inner(uint32_t p, uint32_t i, uint32_t j) { return lookup({2, p, (uint64_t(i) << 32) | j}, p, i, j); }

    // The vertex of `key`, evaluated at (i, j) / n of patch p when it is new.
    uint32_t lookup(const std::array<uint64_t, 3>& key, uint32_t p, uint32_t i, uint32_t j) {
        auto [it, inserted] = vertices_.try_emplace(key, uint32_t(mesh_.positions.size()));
        if (inserted) add({p, double(i) / n_, double(j) / n_});
        return it->second;
    }

    void add(const PatchCoord& c) {
        const PatchSample s = evaluatePatch(t_, c, 1);
        glm::dvec3 position = s.position, normal = mesh_.lines ? glm::dvec3(0.0) : s.normal;
        if (d_) {
            const DisplacedPoint moved = displacePoint(t_, uv_, c, s, *d_);
            position = moved.position;
            normal = moved.normal;
        }
        mesh_.positions.push_back(position);
        mesh_.normals.push_back(normal);
    }

    const PatchTable& t_;
    uint32_t n_;
    const Displacement* d_;
    uint32_t uv_;
    TessellatedMesh mesh_;
    std::map<std::array<uint64_t, 3>, uint32_t> vertices_;
};

} // namespace

Result<TessellatedMesh> tessellateOnCpu(const PatchTable& table, uint32_t level, const Displacement* displace) {
    uint32_t uv = UINT32_MAX;
    if (displace) {
        Result<uint32_t> found = displacementAttribute(table, *displace);
        if (!found) return found.error();
        uv = *found;
    }
    return CpuTessellation(table, level, displace, uv).run();
}

} // namespace quintess::cli
