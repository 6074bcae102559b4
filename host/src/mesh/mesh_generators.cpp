// Procedural test meshes (see quintess/mesh_generators.h for the vertex numbering).
#include "quintess/mesh_generators.h"

#include <cassert>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

namespace quintess {
namespace {

void finish(TriangleMesh& mesh, std::string name) {
    mesh.sourceFace.resize(mesh.triangles.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t) mesh.sourceFace[t] = uint32_t(t);
    mesh.sourceLine.assign(mesh.triangles.size(), 0);
    mesh.sourceName = std::move(name);
}

// Appends triangle (a, b, c), reversed if its normal points against `outward`.
void addOriented(TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c, glm::dvec3 outward) {
    const glm::dvec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    if (glm::dot(n, outward) < 0) std::swap(b, c);
    mesh.triangles.push_back({a, b, c});
}

// Splits quad a-b-c-d (counter-clockwise) along a-c (or b-d when `otherDiagonal`).
void addQuad(TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c, uint32_t d, bool otherDiagonal) {
    if (!otherDiagonal) {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
    } else {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
    }
}

} // namespace

TriangleMesh makeIcosahedron() {
    TriangleMesh mesh;
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    const double p[12][3] = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                             {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                             {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
    for (const auto& q : p) mesh.positions.push_back(glm::normalize(glm::dvec3(q[0], q[1], q[2])));
    const uint32_t f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                               {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (const auto& t : f) addOriented(mesh, t[0], t[1], t[2], mesh.positions[t[0]]);
    finish(mesh, "icosahedron");
    return mesh;
}

TriangleMesh makeIcosphere(uint32_t subdivisions) {
    TriangleMesh mesh = makeIcosahedron();
    for (uint32_t s = 0; s < subdivisions; ++s) {
        std::unordered_map<uint64_t, uint32_t> midpoint;
        auto mid = [&](uint32_t a, uint32_t b) {
            const uint64_t key = a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a;
            auto [it, inserted] = midpoint.try_emplace(key, uint32_t(mesh.positions.size()));
            if (inserted) mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            return it->second;
        };
        std::vector<std::array<uint32_t, 3>> refined;
        refined.reserve(mesh.triangles.size() * 4);
        for (const auto& t : mesh.triangles) {
            const uint32_t ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            refined.push_back({t[0], ab, ca});
            refined.push_back({t[1], bc, ab});
            refined.push_back({t[2], ca, bc});
            refined.push_back({ab, bc, ca});
        }
        mesh.triangles = std::move(refined);
    }
    finish(mesh, "icosphere(" + std::to_string(subdivisions) + ")");
    return mesh;
}

TriangleMesh makeOctahedron() {
    TriangleMesh mesh;
    mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (uint32_t sz = 0; sz < 2; ++sz)
        for (uint32_t sy = 0; sy < 2; ++sy)
            for (uint32_t sx = 0; sx < 2; ++sx) {
                const uint32_t a = sx, b = 2 + sy, c = 4 + sz;
                addOriented(mesh, a, b, c, mesh.positions[a] + mesh.positions[b] + mesh.positions[c]);
            }
    finish(mesh, "octahedron");
    return mesh;
}

TriangleMesh makeTetrahedron() {
    TriangleMesh mesh;
    const double s = 1.0 / std::sqrt(3.0);
    mesh.positions = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
    const uint32_t f[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    for (const auto& t : f)
        addOriented(mesh, t[0], t[1], t[2], mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]);
    finish(mesh, "tetrahedron");
    return mesh;
}

TriangleMesh makeCube() {
    TriangleMesh mesh;
    for (uint32_t i = 0; i < 8; ++i)  // vertex i: bit 0 -> x, bit 1 -> y, bit 2 -> z
        mesh.positions.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
    for (uint32_t axis = 0; axis < 3; ++axis)
        for (uint32_t side = 0; side < 2; ++side) {
            const uint32_t bit = 1u << axis, u = 1u << ((axis + 1) % 3), w = 1u << ((axis + 2) % 3);
            const uint32_t base = side ? bit : 0;
            // Quad corners in cyclic order; the lowest index (base) is corner 0, so the split
            // diagonal runs through it.
            const uint32_t q[4] = {base, base | u, base | u | w, base | w};
            glm::dvec3 outward(0.0);
            outward[int(axis)] = side ? 1.0 : -1.0;
            addOriented(mesh, q[0], q[1], q[2], outward);
            addOriented(mesh, q[0], q[2], q[3], outward);
        }
    finish(mesh, "cube");
    return mesh;
}

TriangleMesh makeTorus(uint32_t n, uint32_t m, double R, double r, GridDiagonals diagonals) {
    assert(n >= 3 && m >= 3);
    const bool alternating = diagonals == GridDiagonals::Alternating;
    assert(!alternating || (n % 2 == 0 && m % 2 == 0));
    TriangleMesh mesh;
    const double tau = 2.0 * std::numbers::pi;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j) {
            const double u = tau * i / n, v = tau * j / m;
            mesh.positions.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                      r * std::sin(v)});
        }
    auto id = [&](uint32_t i, uint32_t j) { return (i % n) * m + (j % m); };
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j)
            addQuad(mesh, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), alternating && (i + j) % 2);
    finish(mesh, "torus(" + std::to_string(n) + "x" + std::to_string(m) + ")");
    return mesh;
}

TriangleMesh makeGrid(uint32_t nx, uint32_t ny, GridDiagonals diagonals,
                      const std::function<double(double, double)>& height) {
    assert(nx >= 1 && ny >= 1);
    TriangleMesh mesh;
    for (uint32_t j = 0; j <= ny; ++j)
        for (uint32_t i = 0; i <= nx; ++i) {
            const double x = -1.0 + 2.0 * i / nx, y = -1.0 + 2.0 * j / ny;
            mesh.positions.push_back({x, y, height ? height(x, y) : 0.0});
        }
    auto id = [&](uint32_t i, uint32_t j) { return j * (nx + 1) + i; };
    const bool alternating = diagonals == GridDiagonals::Alternating;
    for (uint32_t j = 0; j < ny; ++j)
        for (uint32_t i = 0; i < nx; ++i)
            addQuad(mesh, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), alternating && (i + j) % 2);
    finish(mesh, "grid(" + std::to_string(nx) + "x" + std::to_string(ny) + ")");
    return mesh;
}

TriangleMesh makeFan(uint32_t valence, uint32_t rings, double height) {
    assert(valence >= 3 && rings >= 1);
    TriangleMesh mesh;
    mesh.positions.push_back({0.0, 0.0, height});
    const double tau = 2.0 * std::numbers::pi;
    for (uint32_t k = 1; k <= rings; ++k)
        for (uint32_t i = 0; i < valence; ++i) {
            const double rho = double(k) / rings, a = tau * i / valence;
            mesh.positions.push_back({rho * std::cos(a), rho * std::sin(a), height * (1.0 - rho * rho)});
        }
    auto id = [&](uint32_t k, uint32_t i) { return k == 0 ? 0u : 1 + (k - 1) * valence + i % valence; };
    for (uint32_t i = 0; i < valence; ++i) mesh.triangles.push_back({0, id(1, i), id(1, i + 1)});
    for (uint32_t k = 1; k < rings; ++k)
        for (uint32_t i = 0; i < valence; ++i)
            addQuad(mesh, id(k, i), id(k + 1, i), id(k + 1, i + 1), id(k, i + 1), false);
    finish(mesh, "fan(" + std::to_string(valence) + ")");
    return mesh;
}

void perturbVertices(TriangleMesh& mesh, double amplitude, uint64_t seed) {
    uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
    auto uniform = [&]() {  // xorshift64*, mapped to [-1, 1]
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        const uint64_t x = state * 0x2545F4914F6CDD1Dull;
        return double(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    };
    for (auto& p : mesh.positions) {
        const double dx = uniform(), dy = uniform(), dz = uniform();
        p += amplitude * glm::dvec3(dx, dy, dz);
    }
}

} // namespace quintess
