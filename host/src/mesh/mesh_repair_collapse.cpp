// Zero-area triangles: an edge collapse where it keeps the mesh manifold, else removal.
//
// A zero-area triangle is a needle (two corners at one point) or a cap (one corner on the
// opposite edge). Either way its vertex v opposite the longest edge lies on the shortest edge
// (v, u); collapsing v into u (u keeps its position) removes the triangle and the one across
// that edge and stitches their other edges together. The collapse is allowed under the link
// condition (Dey, Edelsbrunner et al., "Topology preserving edge contraction", 1999: the common
// neighbours of u and v are exactly the vertices opposite the edge), not across an interior edge
// between two boundary vertices (that would pinch the boundary), and only when no triangle
// around v degenerates or turns over when v moves to u. Otherwise the triangle alone is removed
// and its hole becomes a boundary.
#include <algorithm>

#include "mesh_repair_stages.h"

namespace quintess::mesh {
namespace {

constexpr int kMaxPasses = 4;

struct Collapser {
    RepairWork& w;
    std::vector<std::vector<uint32_t>> vertexTriangles;  // alive triangles at each vertex
    std::vector<uint8_t> alive;

    explicit Collapser(RepairWork& work) : w(work), vertexTriangles(work.mesh.positions.size()), alive(work.triangles.size(), 1) {
        for (uint32_t t = 0; t < w.triangles.size(); ++t)
            for (uint32_t v : w.triangles[t]) vertexTriangles[v].push_back(t);
    }

    bool has(uint32_t t, uint32_t v) const {
        const auto& tri = w.triangles[t];
        return tri[0] == v || tri[1] == v || tri[2] == v;
    }

    std::vector<uint32_t> neighbours(uint32_t v) const {
        std::vector<uint32_t> n;
        for (uint32_t t : vertexTriangles[v])
            for (uint32_t x : w.triangles[t])
                if (x != v) n.push_back(x);
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
        return n;
    }

    // A vertex is on the boundary when one of its edges has a single triangle.
    bool onBoundary(uint32_t v) const {
        for (uint32_t x : neighbours(v)) {
            uint32_t uses = 0;
            for (uint32_t t : vertexTriangles[v]) uses += has(t, x);
            if (uses == 1) return true;
        }
        return false;
    }

    static glm::dvec3 normalOf(const std::vector<glm::dvec3>& p, const std::array<uint32_t, 3>& tri) {
        return glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]);
    }

    // Whether v may collapse into u, `edge` being the triangles on the edge (u, v).
    bool allowed(uint32_t v, uint32_t u, const std::vector<uint32_t>& edge) const {
        if (edge.size() > 2) return false;
        std::vector<uint32_t> opposite;
        for (uint32_t t : edge)
            for (uint32_t x : w.triangles[t])
                if (x != u && x != v) opposite.push_back(x);
        std::sort(opposite.begin(), opposite.end());
        const std::vector<uint32_t> nu = neighbours(u), nv = neighbours(v);
        std::vector<uint32_t> common;
        std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
        if (common != opposite) return false;
        if (edge.size() == 2 && onBoundary(u) && onBoundary(v)) return false;
        const std::vector<glm::dvec3>& p = w.mesh.positions;
        for (uint32_t t : vertexTriangles[v]) {
            if (has(t, u) || isZeroArea(p, w.triangles[t])) continue;
            std::array<uint32_t, 3> moved = w.triangles[t];
            for (uint32_t& x : moved) x = x == v ? u : x;
            if (isZeroArea(p, moved) || glm::dot(normalOf(p, moved), normalOf(p, w.triangles[t])) <= 0.0) return false;
        }
        return true;
    }

    void kill(uint32_t t) {
        alive[t] = 0;
        for (uint32_t x : w.triangles[t]) {
            auto& list = vertexTriangles[x];
            list.erase(std::remove(list.begin(), list.end(), t), list.end());
        }
    }

    // Collapses triangle t's shortest edge, or removes t; true for a collapse.
    bool collapseOrRemove(uint32_t t) {
        const auto tri = w.triangles[t];
        const std::vector<glm::dvec3>& p = w.mesh.positions;
        double len[3];  // len[c]: the edge opposite corner c
        for (int c = 0; c < 3; ++c) len[c] = glm::length(p[tri[(c + 1) % 3]] - p[tri[(c + 2) % 3]]);
        const int apex = int(std::max_element(len, len + 3) - len);
        // the shorter of the apex's two edges; its other end survives
        const int keep = len[(apex + 1) % 3] <= len[(apex + 2) % 3] ? (apex + 2) % 3 : (apex + 1) % 3;
        const uint32_t v = tri[apex], u = tri[keep];
        std::vector<uint32_t> edge;
        for (uint32_t s : vertexTriangles[v])
            if (has(s, u)) edge.push_back(s);
        if (!allowed(v, u, edge)) {
            kill(t);
            return false;
        }
        for (uint32_t s : edge) {
            if (s != t) ++(isZeroArea(p, w.triangles[s]) ? w.report.collapsedDegenerate : w.report.collapsedNeighbours);
            kill(s);
        }
        for (uint32_t s : vertexTriangles[v]) {
            for (uint32_t& x : w.triangles[s]) x = x == v ? u : x;
            vertexTriangles[u].push_back(s);
        }
        vertexTriangles[v].clear();
        return true;
    }
};

} // namespace

void collapseDegenerateTriangles(RepairWork& w) {
    for (int pass = 0; pass < kMaxPasses; ++pass) {
        Collapser c(w);
        bool any = false;
        for (uint32_t t = 0; t < w.triangles.size(); ++t) {
            if (!c.alive[t] || !isZeroArea(w.mesh.positions, w.triangles[t])) continue;
            any = true;
            ++(c.collapseOrRemove(t) ? w.report.collapsedDegenerate : w.report.removedDegenerate);
        }
        keepTriangles(w, c.alive);
        if (!any) return;
    }
}

} // namespace quintess::mesh
