// The primitives of tessellateToMesh joined into an indexed mesh by topology (vk_tessellation.h):
// one vertex per patch corner, one per (patch edge, position along it), one per patch-interior
// tessellation coordinate. The two patches of an edge evaluate it from their own sides, so their
// float positions may differ by a few ulps; welding by distance then leaves cracks where two
// vertices fall just outside the tolerance. Sharing by topology cannot: both sides tessellate an
// edge with the same level (it depends only on the edge's boundary control points), so they
// produce the same number of vertices along it, and the k-th of one side is the k-th of the other.
#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <unordered_map>

#include "quintess/vk_tessellation.h"
#include "vk_internal.h"

namespace quintess::vk {
namespace {

// Boundary coordinates are exact: the tessellator puts edge vertices at exactly 0 or 1 in the
// coordinate across the edge. No tolerance: at fractional levels just above 1 an edge's two
// short segments put vertices arbitrarily close to the corners.

// Corner c of a patch: the control point the corner interpolates (triangles: b_500, b_050,
// b_005), or for BB surfaces the grid point at that corner of the 4x4 window (the corners of
// P[1..2][1..2]), for BB curves the segment's end point (P1, P2). Neighbours store shared points
// once, so the index names the corner globally.
uint32_t cornerKey(const PatchTable& t, uint32_t patch, int c) {
    static constexpr uint32_t kTriangle[3] = {0, 5, 20};
    static constexpr uint32_t kQuad[4] = {5, 6, 10, 9}; // (0,0) (1,0) (1,1) (0,1)
    static constexpr uint32_t kCurve[2] = {1, 2};
    const uint32_t local = isTrianglePatch(t.type) ? kTriangle[c] : t.type == PatchType::BBSurface ? kQuad[c] : kCurve[c];
    return t.controlIndices[size_t(patch) * pointsPerPatch(t.type) + local];
}

// Where a corner of a captured primitive lies in its patch.
struct DomainPoint {
    enum Kind { Corner, Edge, Interior } kind = Interior;
    int index = 0;    // corner or edge of the patch
    float along = 0;  // Edge: parameter from the edge's first corner to its second
};

bool zero(float x) { return x <= 0.0f; }
bool one(float x) { return x >= 1.0f; }

// Triangles: (u, v, w) = gl_TessCoord; edge e joins corner e to corner (e + 1) % 3 (PatchEdge):
// edge 0 is v = 0 (parameter u), edge 1 w = 0 (v), edge 2 u = 0 (w).
DomainPoint classifyTriangle(const glm::vec3& c) {
    const bool u0 = zero(c.x), v0 = zero(c.y), w0 = zero(c.z) || c.x + c.y >= 1.0f;
    if (u0 && v0) return {DomainPoint::Corner, 0, 0};
    if (v0 && w0) return {DomainPoint::Corner, 1, 0};
    if (w0 && u0) return {DomainPoint::Corner, 2, 0};
    if (v0) return {DomainPoint::Edge, 0, c.x};
    if (w0) return {DomainPoint::Edge, 1, c.y};
    if (u0) return {DomainPoint::Edge, 2, c.z};
    return {};
}

// Quads: corners (0,0) (1,0) (1,1) (0,1); edge e joins corner e to corner (e + 1) % 4.
DomainPoint classifyQuad(const glm::vec3& c) {
    const bool u0 = zero(c.x), u1 = one(c.x), v0 = zero(c.y), v1 = one(c.y);
    if (v0) return u0 ? DomainPoint{DomainPoint::Corner, 0, 0} : u1 ? DomainPoint{DomainPoint::Corner, 1, 0}
                                                                    : DomainPoint{DomainPoint::Edge, 0, c.x};
    if (v1) return u0 ? DomainPoint{DomainPoint::Corner, 3, 0} : u1 ? DomainPoint{DomainPoint::Corner, 2, 0}
                                                                    : DomainPoint{DomainPoint::Edge, 2, 1.0f - c.x};
    if (u1) return {DomainPoint::Edge, 1, c.y};
    if (u0) return {DomainPoint::Edge, 3, 1.0f - c.y};
    return {};
}

// Curves: t = gl_TessCoord.x; the ends are corners, nothing else is shared.
DomainPoint classifyCurve(const glm::vec3& c) {
    if (zero(c.x)) return {DomainPoint::Corner, 0, 0};
    if (one(c.x)) return {DomainPoint::Corner, 1, 0};
    return {};
}

uint64_t pairKey(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

uint64_t bits(float a, float b) {
    uint32_t x, y;
    std::memcpy(&x, &a, 4);
    std::memcpy(&y, &b, 4);
    return (uint64_t(x) << 32) | y;
}

// One side of a mesh edge: the parameters (from the edge's lower corner key) of the vertices one
// patch produced on it, and the captured vertex of each.
struct EdgeSide {
    std::map<float, std::pair<glm::vec3, glm::vec3>> points; // parameter -> position, normal
};

class TopologicalMesh {
public:
    TopologicalMesh(const PatchTable& table, TessellatedMesh& mesh) : table_(table), mesh_(mesh) {}

    // Pass 1: note every edge vertex per (edge, patch), to rank them along the edge.
    void noteEdgePoint(uint32_t patch, const DomainPoint& d, const glm::vec3& p, const glm::vec3& n) {
        const EdgeRef e = edgeRef(patch, d);
        edges_[e.key][patch].points.emplace(e.along, std::make_pair(p, n));
    }

    // Pass 2: the vertex index of a captured corner.
    uint32_t vertex(uint32_t patch, const DomainPoint& d, const glm::vec3& coord, const glm::vec3& p,
                    const glm::vec3& n) {
        if (d.kind == DomainPoint::Corner) return lookup(corners_, cornerKey(table_, patch, d.index), p, n);
        if (d.kind == DomainPoint::Interior)
            return lookup(interior_[patch], bits(coord.x, coord.y), p, n);
        const EdgeRef e = edgeRef(patch, d);
        return edgeVertex(e, patch);
    }

private:
    struct EdgeRef {
        uint64_t key;
        float along; // from the lower corner key
    };

    EdgeRef edgeRef(uint32_t patch, const DomainPoint& d) const {
        const int corners = isTrianglePatch(table_.type) ? 3 : 4;
        const uint32_t a = cornerKey(table_, patch, d.index), b = cornerKey(table_, patch, (d.index + 1) % corners);
        return {pairKey(a, b), a < b ? d.along : 1.0f - d.along};
    }

    uint32_t add(const glm::vec3& p, const glm::vec3& n) {
        mesh_.positions.push_back(glm::dvec3(p));
        mesh_.normals.push_back(glm::dvec3(n));
        return uint32_t(mesh_.positions.size() - 1);
    }

    template <class Map>
    uint32_t lookup(Map& map, uint64_t key, const glm::vec3& p, const glm::vec3& n) {
        auto [it, inserted] = map.try_emplace(key, 0u);
        if (inserted) it->second = add(p, n);
        return it->second;
    }

    // The k-th vertex along an edge from any side is the k-th of the edge's canonical side (the
    // patch of lowest index), whose position and normal it takes. Sides that disagree on the
    // count (not expected: both compute the same level) keep their own vertices.
    uint32_t edgeVertex(const EdgeRef& e, uint32_t patch) {
        std::map<uint32_t, EdgeSide>& sides = edges_[e.key];
        const EdgeSide& own = sides[patch];
        const auto at = own.points.find(e.along);
        const size_t rank = size_t(std::distance(own.points.begin(), at));
        const uint32_t canonical = sides.begin()->first;
        const EdgeSide& first = sides.begin()->second;
        const bool shared = first.points.size() == own.points.size();
        const uint32_t owner = shared ? canonical : patch;
        const EdgeSide& source = shared ? first : own;
        auto& slots = edgeVertices_[{e.key, owner}];
        if (slots.empty()) slots.assign(source.points.size(), UINT32_MAX);
        if (slots[rank] == UINT32_MAX) {
            auto it = source.points.begin();
            std::advance(it, rank);
            slots[rank] = add(it->second.first, it->second.second);
        }
        return slots[rank];
    }

    const PatchTable& table_;
    TessellatedMesh& mesh_;
    std::unordered_map<uint64_t, uint32_t> corners_;
    std::unordered_map<uint32_t, std::unordered_map<uint64_t, uint32_t>> interior_;
    std::unordered_map<uint64_t, std::map<uint32_t, EdgeSide>> edges_;
    std::map<std::pair<uint64_t, uint32_t>, std::vector<uint32_t>> edgeVertices_;
};

DomainPoint classify(PatchType type, const glm::vec3& c) {
    return isTrianglePatch(type) ? classifyTriangle(c) : type == PatchType::BBSurface ? classifyQuad(c) : classifyCurve(c);
}

} // namespace

TessellatedMesh shareTessellatedVertices(const std::vector<gpu::GpuTessPrimitive>& prims, const PatchTable& table) {
    TessellatedMesh mesh;
    mesh.lines = table.type == PatchType::BBCurve;
    mesh.capturedPrimitives = prims.size();
    const int corners = mesh.lines ? 2 : 3;
    TopologicalMesh topo(table, mesh);
    auto corner = [&](const gpu::GpuTessPrimitive& p, int i) {
        return std::array<glm::vec3, 3>{glm::vec3(p.tessCoord[i]), glm::vec3(p.position[i]), glm::vec3(p.normal[i])};
    };
    for (const gpu::GpuTessPrimitive& p : prims)
        for (int i = 0; i < corners && p.patchIndex < table.patchCount(); ++i) {
            const auto [c, pos, n] = corner(p, i);
            const DomainPoint d = classify(table.type, c);
            if (d.kind == DomainPoint::Edge) topo.noteEdgePoint(p.patchIndex, d, pos, n);
        }
    // The pipeline may hand a primitive to the geometry stage more than once (lavapipe does at
    // high adaptive levels: docs/LAVAPIPE.md), so keep each vertex set once.
    std::unordered_map<uint64_t, std::vector<std::array<uint32_t, 3>>> seen;
    for (const gpu::GpuTessPrimitive& p : prims) {
        if (p.patchIndex >= table.patchCount()) continue;
        uint32_t v[3] = {0, 0, 0};
        for (int i = 0; i < corners; ++i) {
            const auto [c, pos, n] = corner(p, i);
            v[i] = topo.vertex(p.patchIndex, classify(table.type, c), c, pos, n);
        }
        const bool degenerate = v[0] == v[1] || (corners == 3 && (v[1] == v[2] || v[0] == v[2]));
        if (degenerate) continue;
        std::array<uint32_t, 3> sorted = {v[0], v[1], v[2]};
        std::sort(sorted.begin(), sorted.begin() + corners);
        const uint64_t h = (uint64_t(sorted[0]) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(sorted[1]) << 21) ^ sorted[2];
        std::vector<std::array<uint32_t, 3>>& bucket = seen[h];
        if (std::find(bucket.begin(), bucket.end(), sorted) != bucket.end()) {
            ++mesh.duplicatePrimitives;
            continue;
        }
        bucket.push_back(sorted);
        mesh.indices.insert(mesh.indices.end(), v, v + corners);
        for (int i = 0; i < corners; ++i)
            mesh.cornerCoords.push_back({p.patchIndex, double(p.tessCoord[i].x), mesh.lines ? 0.0 : double(p.tessCoord[i].y)});
    }
    return mesh;
}

} // namespace quintess::vk
