// Topology repairs: welding, repeated-vertex and duplicate triangles, non-manifold edges and
// vertices, orientation (the stages of repairMesh, mesh_repair_stages.h).
//
// Non-manifold edges and bowtie vertices are one repair: every edge keeps at most one pair of
// faces (preferably opposite in direction), and the corners at each vertex are grouped into fans
// by those pairs (a union-find over corners); a vertex with several fans becomes one vertex per
// fan. Cutting an edge's extra faces off thus also splits the edge's ends where the sheets
// meet only there. Orientation is then a 2-colouring of each component's triangles across its
// paired edges (Botsch et al., "Polygon Mesh Processing", section 2.5, does the same walk).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <unordered_map>

#include "mesh_describe.h"
#include "mesh_repair_stages.h"

namespace quintess::mesh {
namespace {

constexpr uint32_t kUnpaired = UINT32_MAX;

uint32_t origin(const RepairWork& w, uint32_t h) { return w.triangles[h / 3][h % 3]; }
uint32_t target(const RepairWork& w, uint32_t h) { return w.triangles[h / 3][(h % 3 + 1) % 3]; }
uint32_t nextHalfedge(uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; }

// Per half-edge: the half-edge it is paired with across its edge, or kUnpaired (a boundary, or
// an extra face of a non-manifold edge). Counts the non-manifold edges when asked.
std::vector<uint32_t> pairHalfedges(const RepairWork& w, uint32_t* nonManifoldEdges) {
    struct Entry {
        uint32_t lo, hi, h;
        bool operator<(const Entry& o) const { return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : h < o.h; }
    };
    const uint32_t halfedges = uint32_t(3 * w.triangles.size());
    std::vector<Entry> entries(halfedges);
    for (uint32_t h = 0; h < halfedges; ++h) {
        const uint32_t a = origin(w, h), b = target(w, h);
        entries[h] = {std::min(a, b), std::max(a, b), h};
    }
    std::sort(entries.begin(), entries.end());
    std::vector<uint32_t> pair(halfedges, kUnpaired);
    for (size_t i = 0; i < entries.size();) {
        size_t j = i + 1;
        while (j < entries.size() && entries[j].lo == entries[i].lo && entries[j].hi == entries[i].hi) ++j;
        if (j - i >= 2) {
            // the first face, and the first later one running the other way (else the second)
            const uint32_t first = entries[i].h;
            uint32_t second = entries[i + 1].h;
            for (size_t k = i + 1; k < j; ++k)
                if (origin(w, entries[k].h) != origin(w, first)) {
                    second = entries[k].h;
                    break;
                }
            pair[first] = second;
            pair[second] = first;
            if (j - i > 2 && nonManifoldEdges) ++*nonManifoldEdges;
        }
        i = j;
    }
    return pair;
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

} // namespace

bool isZeroArea(const std::vector<glm::dvec3>& positions, const std::array<uint32_t, 3>& tri) {
    const glm::dvec3 a = positions[tri[0]], b = positions[tri[1]], c = positions[tri[2]];
    const double longest2 = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    return !(glm::length(glm::cross(b - a, c - a)) > kZeroAreaRelative * longest2);
}

void keepTriangles(RepairWork& w, const std::vector<uint8_t>& keep) {
    size_t kept = 0;
    for (size_t t = 0; t < w.triangles.size(); ++t) {
        if (!keep[t]) continue;
        w.triangles[kept] = w.triangles[t];
        w.corners[kept] = w.corners[t];
        ++kept;
    }
    w.triangles.resize(kept);
    w.corners.resize(kept);
}

void weldVertices(RepairWork& w, double weld) {
    if (weld < 0) return;
    const std::vector<glm::dvec3>& p = w.mesh.positions;
    std::vector<uint8_t> referenced(p.size(), 0);
    for (const auto& tri : w.triangles)
        for (uint32_t v : tri) referenced[v] = 1;
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (uint32_t v = 0; v < p.size(); ++v)
        if (referenced[v]) lo = glm::min(lo, p[v]), hi = glm::max(hi, p[v]);
    const double cell = weld * glm::length(hi - lo);
    // Representatives by grid cell (exact positions when the cell size is 0); each vertex in
    // index order joins the first representative within `cell`, or becomes one.
    struct KeyHash {
        size_t operator()(const std::array<int64_t, 3>& k) const {
            // Unsigned: the exact keys are bit patterns, whose products would overflow int64_t.
            return size_t(uint64_t(k[0]) * 73856093u) ^ size_t(uint64_t(k[1]) * 19349663u) ^
                   size_t(uint64_t(k[2]) * 83492791u);
        }
    };
    std::unordered_map<std::array<int64_t, 3>, std::vector<uint32_t>, KeyHash> grid;
    std::vector<uint32_t> rep(p.size());
    std::iota(rep.begin(), rep.end(), 0u);
    const auto keyOf = [&](const glm::dvec3& x) {
        if (!(cell > 0)) {
            std::array<int64_t, 3> k{};
            for (int i = 0; i < 3; ++i) std::memcpy(&k[i], &x[i], 8);
            for (int64_t& i : k) i = i == int64_t(0x8000000000000000ull) ? 0 : i;  // -0 is 0
            return k;
        }
        // Clamped so that a tiny weld cannot overflow the cell index or its neighbours' (key + 1).
        const auto index = [&](double c) { return int64_t(std::clamp(std::floor(c / cell), -0x1p62, 0x1p62)); };
        return std::array<int64_t, 3>{index(x.x), index(x.y), index(x.z)};
    };
    for (uint32_t v = 0; v < p.size(); ++v) {
        if (!referenced[v]) continue;
        const std::array<int64_t, 3> key = keyOf(p[v]);
        const int reach = cell > 0 ? 1 : 0;
        for (int dx = -reach; dx <= reach && rep[v] == v; ++dx)
            for (int dy = -reach; dy <= reach && rep[v] == v; ++dy)
                for (int dz = -reach; dz <= reach && rep[v] == v; ++dz) {
                    const auto found = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
                    if (found == grid.end()) continue;
                    for (uint32_t r : found->second)
                        if (cell > 0 ? glm::length(p[r] - p[v]) <= cell : p[r] == p[v]) {
                            rep[v] = r;
                            break;
                        }
                }
        if (rep[v] == v) grid[key].push_back(v);
        else ++w.report.weldedVertices;
    }
    for (auto& tri : w.triangles)
        for (uint32_t& v : tri) v = rep[v];
}

void removeRepeatedVertexTriangles(RepairWork& w) {
    std::vector<uint8_t> keep(w.triangles.size(), 1);
    for (size_t t = 0; t < w.triangles.size(); ++t) {
        const auto& tri = w.triangles[t];
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
            keep[t] = 0;
            ++w.report.collapsedDegenerate;
        }
    }
    keepTriangles(w, keep);
}

void dropDuplicateFaces(RepairWork& w) {
    std::vector<uint32_t> order(w.triangles.size());
    std::iota(order.begin(), order.end(), 0u);
    const auto sorted = [&](uint32_t t) {
        std::array<uint32_t, 3> s = w.triangles[t];
        std::sort(s.begin(), s.end());
        return s;
    };
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const auto sa = sorted(a), sb = sorted(b);
        return sa != sb ? sa < sb : a < b;
    });
    std::vector<uint8_t> keep(w.triangles.size(), 1);
    for (size_t i = 1; i < order.size(); ++i)
        if (sorted(order[i]) == sorted(order[i - 1])) {
            keep[order[i]] = 0;  // a later one of the same three vertices
            ++w.report.duplicateFaces;
        }
    keepTriangles(w, keep);
}

void splitNonManifold(RepairWork& w) {
    const std::vector<uint32_t> pair = pairHalfedges(w, &w.report.nonManifoldEdges);
    const uint32_t corners = uint32_t(3 * w.triangles.size());
    std::vector<uint32_t> parent(corners);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto unite = [&](uint32_t a, uint32_t b) { parent[findRoot(parent, a)] = findRoot(parent, b); };
    for (uint32_t h = 0; h < corners; ++h) {
        const uint32_t g = pair[h];
        if (g == kUnpaired || g < h) continue;
        // corner h is h's origin, next(h) its target; g's corner at the same vertex
        const bool same = origin(w, g) == origin(w, h);
        unite(h, same ? g : nextHalfedge(g));
        unite(nextHalfedge(h), same ? nextHalfedge(g) : g);
    }
    // Each fan keeps the vertex its corners had in the input when it can: the vertex itself, or
    // one that welding merged into it (the weld is then undone, and not counted). Every other
    // fan gets a copy of the vertex, at the same position.
    std::vector<uint32_t> fanVertex(corners, kUnpaired);
    std::vector<uint8_t> split(w.mesh.positions.size(), 0), referenced(w.mesh.positions.size(), 0),
        claimed(w.mesh.positions.size(), 0);
    for (const auto& tri : w.triangles)
        for (uint32_t v : tri) referenced[v] = 1;
    // the input vertex of every corner of a fan, or kUnpaired when they differ (a weld joined them)
    std::vector<uint32_t> fanOwn(corners, kUnpaired);
    std::vector<uint8_t> seen(corners, 0);
    for (uint32_t c = 0; c < corners; ++c) {
        const uint32_t root = findRoot(parent, c), input = w.corners[c / 3][c % 3];
        const uint32_t own = w.report.inputTriangles[input / 3][input % 3];
        if (!seen[root]) fanOwn[root] = own, seen[root] = 1;
        else if (fanOwn[root] != own) fanOwn[root] = kUnpaired;
    }
    for (uint32_t c = 0; c < corners; ++c) {
        const uint32_t v = w.triangles[c / 3][c % 3], root = findRoot(parent, c);
        if (fanVertex[root] == kUnpaired) {
            const uint32_t own = fanOwn[root];
            if (own != kUnpaired && own != v && !referenced[own] && !claimed[own]) {
                fanVertex[root] = own;
                --w.report.weldedVertices;
            } else if (!claimed[v]) {
                fanVertex[root] = v;
            } else {
                fanVertex[root] = uint32_t(w.mesh.positions.size());
                w.mesh.positions.push_back(w.mesh.positions[v]);
                w.report.vertexSource.push_back(w.report.vertexSource[v]);
                split[v] = 1;
            }
            if (fanVertex[root] < claimed.size()) claimed[fanVertex[root]] = 1;
        }
        w.triangles[c / 3][c % 3] = fanVertex[root];
    }
    for (uint8_t s : split) w.report.splitVertices += s;
}

Status orientComponents(RepairWork& w) {
    const std::vector<uint32_t> pair = pairHalfedges(w, nullptr);
    const uint32_t triangles = uint32_t(w.triangles.size());
    constexpr uint8_t kUnset = 2;
    std::vector<uint8_t> flip(triangles, kUnset);
    const auto& normals = w.mesh.cornerNormals;
    // A triangle's own vote: flipped when its file normals face away from it.
    const auto wantsFlip = [&](uint32_t t) {
        if (normals.empty()) return false;
        const auto& tri = w.triangles[t];
        const glm::dvec3 face = glm::cross(w.mesh.positions[tri[1]] - w.mesh.positions[tri[0]],
                                           w.mesh.positions[tri[2]] - w.mesh.positions[tri[0]]);
        glm::dvec3 sum(0.0);
        for (uint32_t c : w.corners[t])
            if (std::isfinite(glm::length(normals[c]))) sum += normals[c];
        return glm::dot(face, sum) < 0.0;
    };
    std::vector<uint32_t> component, queue;
    for (uint32_t seed = 0; seed < triangles; ++seed) {
        if (flip[seed] != kUnset) continue;
        component.assign(1, seed);
        flip[seed] = 0;
        for (size_t i = 0; i < component.size(); ++i) {
            const uint32_t t = component[i];
            for (uint32_t h = 3 * t; h < 3 * t + 3; ++h) {
                const uint32_t g = pair[h];
                if (g == kUnpaired) continue;
                const uint8_t want = uint8_t(flip[t] ^ (origin(w, g) == origin(w, h)));
                if (flip[g / 3] == kUnset) {
                    flip[g / 3] = want;
                    component.push_back(g / 3);
                } else if (flip[g / 3] != want) {
                    return Error{meshPrefix(w.mesh) + "non-orientable surface (a Moebius strip or Klein bottle): " +
                                 describeTriangle(w.mesh, w.corners[g / 3][0] / 3) + " and " +
                                 describeTriangle(w.mesh, w.corners[t][0] / 3) +
                                 " cannot both be oriented consistently with their neighbours"};
                }
            }
        }
        uint32_t disagree = 0;
        for (uint32_t t : component) disagree += flip[t] != uint8_t(wantsFlip(t));
        const bool invert = 2 * disagree > component.size();
        for (uint32_t t : component) {
            if (!(flip[t] ^ uint8_t(invert))) continue;
            std::swap(w.triangles[t][1], w.triangles[t][2]);
            std::swap(w.corners[t][1], w.corners[t][2]);
            ++w.report.flippedTriangles;
        }
    }
    return {};
}

} // namespace quintess::mesh
