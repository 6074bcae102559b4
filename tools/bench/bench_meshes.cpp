#include "bench_meshes.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "quintess/mesh_generators.h"

namespace quintess::bench {

namespace {

uint64_t edgeKey(uint32_t a, uint32_t b) { return a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a); }

double minAngleDeg(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    auto angle = [](const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
        const glm::dvec3 u = q - p, v = r - p;
        return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
    };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / M_PI;
}

// The corner of triangle t at vertex v (0, 1 or 2).
int cornerOf(const std::array<uint32_t, 3>& t, uint32_t v) { return t[0] == v ? 0 : t[1] == v ? 1 : 2; }

} // namespace

TriangleMesh makeFlippedIcosphere(uint32_t subdivisions, uint64_t seed) {
    TriangleMesh m = makeIcosphere(subdivisions);
    m.sourceName = "flipped icosphere(" + std::to_string(subdivisions) + ")";
    auto& tris = m.triangles;
    const auto& pos = m.positions;
    // edge -> its two triangles; valence per vertex
    std::unordered_map<uint64_t, std::array<uint32_t, 2>> faces;
    faces.reserve(tris.size() * 3 / 2);
    std::vector<uint32_t> valence(pos.size(), 0);
    std::vector<uint64_t> edges;
    for (uint32_t t = 0; t < tris.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            const uint32_t a = tris[t][c], b = tris[t][(c + 1) % 3];
            auto [it, added] = faces.try_emplace(edgeKey(a, b), std::array<uint32_t, 2>{t, t});
            if (added) {
                edges.push_back(it->first);
                ++valence[a], ++valence[b];
            } else {
                it->second[1] = t;
            }
        }
    std::mt19937_64 rng(seed);
    std::shuffle(edges.begin(), edges.end(), rng);
    for (const uint64_t key : edges) {
        auto it = faces.find(key);
        if (it == faces.end()) continue; // flipped away already
        const uint32_t t1 = it->second[0], t2 = it->second[1];
        // t1 = (a, b, c) with the edge a -> b, t2 = (b, a, d)
        uint32_t a = uint32_t(key >> 32), b = uint32_t(key);
        const int ca = cornerOf(tris[t1], a);
        if (tris[t1][(ca + 1) % 3] != b) std::swap(a, b);
        const uint32_t c = tris[t1][(cornerOf(tris[t1], a) + 2) % 3];
        const uint32_t d = tris[t2][(cornerOf(tris[t2], a) + 1) % 3];
        if (valence[a] <= 3 || valence[b] <= 3 || faces.count(edgeKey(c, d))) continue;
        if (minAngleDeg(pos[a], pos[d], pos[c]) < kMinFlipAngleDeg ||
            minAngleDeg(pos[d], pos[b], pos[c]) < kMinFlipAngleDeg)
            continue;
        const glm::dvec3 before = glm::cross(pos[b] - pos[a], pos[c] - pos[a]) + glm::cross(pos[a] - pos[b], pos[d] - pos[b]);
        if (glm::dot(glm::cross(pos[d] - pos[a], pos[c] - pos[a]), before) <= 0.0 ||
            glm::dot(glm::cross(pos[b] - pos[d], pos[c] - pos[d]), before) <= 0.0)
            continue;
        // (a, b, c) + (b, a, d) -> (a, d, c) + (d, b, c): the outer edges keep their sides
        tris[t1] = {a, d, c};
        tris[t2] = {d, b, c};
        faces.erase(it);
        faces[edgeKey(c, d)] = {t1, t2};
        for (auto& f : faces[edgeKey(b, c)]) f = f == t1 ? t2 : f;
        for (auto& f : faces[edgeKey(a, d)]) f = f == t2 ? t1 : f;
        --valence[a], --valence[b], ++valence[c], ++valence[d];
    }
    return m;
}

uint32_t irregularVertexCount(const TriangleMesh& mesh) {
    std::vector<uint32_t> valence(mesh.positions.size(), 0);
    for (const auto& t : mesh.triangles)
        for (uint32_t v : t) ++valence[v];
    return uint32_t(std::count_if(valence.begin(), valence.end(), [](uint32_t n) { return n != 6; }));
}

} // namespace quintess::bench
