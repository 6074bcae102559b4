// PN triangles (Vlachos et al. 2001, "Curved PN Triangles", section 3.1: the geometry
// component), degree-elevated from cubic to quintic. The paper's quadratic normal field is not
// used: quintess shades with the true geometric normal of the surface, which is what makes the
// C0 kinks of PN visible next to the G1 surface. Also the flat mesh as linear quintics.
#include "quintess/pn_triangles.h"
#include "quintess/patch_attributes.h"

#include <algorithm>
#include <array>
#include <map>

namespace quintess {
namespace {

// The cubic edge control point near p on the edge towards q: project the third point of the
// edge onto p's tangent plane. Computed from (p, q, n) only, so the two triangles sharing an edge
// produce bit-identical edge curves when they share the corner normals.
glm::dvec3 edgePoint(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& n) {
    const double w = glm::dot(q - p, n);
    return (2.0 * p + q - w * n) / 3.0;
}

// Degree elevation n -> n+1 of a triangular net indexed by eval::triangleIndex-style rows.
// The boundary terms are sums of two products whose order does not matter (IEEE addition is
// commutative), so shared edges stay bit-identical.
template <int N>
std::array<glm::dvec3, (N + 2) * (N + 3) / 2> elevate(const std::array<glm::dvec3, (N + 1) * (N + 2) / 2>& b) {
    auto idx = [](int n, int j, int k) { return k * (2 * n + 3 - k) / 2 + j; };
    std::array<glm::dvec3, (N + 2) * (N + 3) / 2> out{};
    for (int k = 0; k <= N + 1; ++k)
        for (int j = 0; j + k <= N + 1; ++j) {
            const int i = N + 1 - j - k;
            glm::dvec3 s(0.0);
            if (i > 0) s += double(i) * b[idx(N, j, k)];
            if (j > 0) s += double(j) * b[idx(N, j - 1, k)];
            if (k > 0) s += double(k) * b[idx(N, j, k - 1)];
            out[idx(N + 1, j, k)] = s / double(N + 1);
        }
    return out;
}

} // namespace

PatchTable buildPNTriangles(const TriangleMesh& mesh, const MeshTopology& topology,
                            const std::vector<glm::dvec3>& cornerNormals) {
    PatchTable table;
    table.type = PatchType::QuinticTriangle;
    const size_t triangles = mesh.triangles.size();
    table.controlPoints.reserve(triangles * 21);
    table.controlIndices.reserve(triangles * 21);
    table.edges.resize(triangles * 3);
    for (size_t t = 0; t < triangles; ++t) {
        const auto& tri = mesh.triangles[t];
        const glm::dvec3 p0 = mesh.positions[tri[0]], p1 = mesh.positions[tri[1]], p2 = mesh.positions[tri[2]];
        const glm::dvec3 n0 = cornerNormals[3 * t], n1 = cornerNormals[3 * t + 1], n2 = cornerNormals[3 * t + 2];
        // Cubic net, index k*(9-k)/2 + j: weight w^i u^j v^k, corners p0 (w), p1 (u), p2 (v).
        std::array<glm::dvec3, 10> c{};
        c[0] = p0;                      // b300
        c[3] = p1;                      // b030
        c[9] = p2;                      // b003
        c[1] = edgePoint(p0, p1, n0);   // b210
        c[2] = edgePoint(p1, p0, n1);   // b120
        c[6] = edgePoint(p1, p2, n1);   // b021
        c[8] = edgePoint(p2, p1, n2);   // b012
        c[7] = edgePoint(p2, p0, n2);   // b102
        c[4] = edgePoint(p0, p2, n0);   // b201
        const glm::dvec3 e = (c[1] + c[2] + c[6] + c[8] + c[7] + c[4]) / 6.0;
        const glm::dvec3 v = (p0 + p1 + p2) / 3.0;
        c[5] = e + (e - v) / 2.0;       // b111
        const auto quintic = elevate<4>(elevate<3>(c));
        for (const glm::dvec3& q : quintic) {
            table.controlIndices.push_back(uint32_t(table.controlPoints.size()));
            table.controlPoints.push_back(glm::dvec4(q, 1.0));
        }
        for (uint32_t e2 = 0; e2 < 3; ++e2) {
            const uint32_t h = uint32_t(3 * t + e2);
            const uint32_t twin = topology.twin[h];
            PatchEdge& edge = table.edges[h];
            if (twin == kNoHalfedge) continue; // default: boundary
            edge.neighbourPatch = twin / 3;
            edge.neighbourEdge = twin % 3;
            edge.flags = 0;
        }
    }
    table.source.points = mesh.positions;
    table.attributes = patchAttributes(mesh);
    table.source.cornerNormals = cornerNormals;
    table.source.cornerVertices.reserve(triangles * 3);
    for (const auto& tri : mesh.triangles) table.source.cornerVertices.insert(table.source.cornerVertices.end(), tri.begin(), tri.end());
    return table;
}

Result<PatchTable> buildFlatPatches(const TriangleMesh& mesh) {
    Result<MeshTopology> topo = buildTopology(mesh);
    if (!topo) return topo.error();
    PatchTable t;
    t.type = PatchType::QuinticTriangle;
    // Points are keyed by (vertex, weight) pairs sorted by vertex, and summed in that order, so
    // the two patches of an edge share the point bit for bit (crack-free adaptive levels).
    std::map<std::array<uint32_t, 6>, uint32_t> pointIndex;
    for (uint32_t tri = 0; tri < mesh.triangles.size(); ++tri) {
        const auto& v = mesh.triangles[tri];
        for (uint32_t k = 0; k <= 5; ++k)
            for (uint32_t j = 0; j + k <= 5; ++j) {
                std::array<std::pair<uint32_t, uint32_t>, 3> terms = {
                    std::pair{v[0], 5 - j - k}, std::pair{v[1], j}, std::pair{v[2], k}};
                std::sort(terms.begin(), terms.end());
                std::array<uint32_t, 6> key{};
                glm::dvec3 p(0.0);
                uint32_t n = 0;
                for (const auto& [vertex, weight] : terms)
                    if (weight) {
                        key[2 * n] = vertex;
                        key[2 * n + 1] = weight;
                        ++n;
                        p += double(weight) * mesh.positions[vertex];
                    }
                auto [it, inserted] = pointIndex.emplace(key, uint32_t(t.controlPoints.size()));
                if (inserted) t.controlPoints.push_back(glm::dvec4(p / 5.0, 1.0));
                t.controlIndices.push_back(it->second);
            }
    }
    t.edges.resize(mesh.triangles.size() * 3);
    for (uint32_t h = 0; h < t.edges.size(); ++h) {
        const uint32_t twin = topo->twin[h];
        if (twin == kNoHalfedge) continue;
        t.edges[h] = {twin / 3, twin % 3, 0u};
    }
    t.source.points = mesh.positions;
    t.attributes = patchAttributes(mesh);
    for (const auto& tri : mesh.triangles)
        for (uint32_t c = 0; c < 3; ++c) t.source.cornerVertices.push_back(tri[c]);
    return t;
}

} // namespace quintess
