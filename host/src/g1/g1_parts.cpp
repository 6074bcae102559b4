// The G1 solve in parts, for big meshes: linear in the mesh size.
//
// One sparse factorisation of the whole mesh's system fills in (about n^1.3 in time;
// docs/PERFORMANCE.md). The equations are local, though: an edge's
// equations see its own boundary curve, the rows next to it in its two patches and, through the
// twist points, the other edge of each patch at each end. So a domain (at first the whole mesh)
// of more than kPartsFrom * G1Options::partFaces triangles is solved in three steps:
//   1. its triangles are cut into parts of about partFaces, consecutive along a Morton curve of
//      their centroids (compact, deterministic, no graph partitioner); an edge between two
//      parts is a cut edge;
//   2. the border domain: the triangles with a cut edge and kBorderRings ring of triangles
//      around them, with their unknowns and all the equations among them, solved the same way
//      (recursively; it is a network of strips, a fifth to a half of its domain). Its result is
//      kept only for the points the cut edges' equations see, which are then fixed. The ring is
//      there so that the fixed points are close to what one solve would choose, and so that
//      the parts can complete them (the equations next to the cut edges were met with them);
//   3. every part on its own, concurrently: its triangles, the equations of the edges inside
//      it, its unknowns less the fixed points; its energy sees the fixed points' changes.
// Every equation belongs to exactly one cut edge or one part, and no unknown to two parts, so the
// result meets all of them when every solve does. That is checked on the final points, over all
// equations; if it fails, the caller solves the whole mesh at once.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>

#include "g1_internal.h"

namespace quintess::g1 {

namespace {
// Rings of triangles (by shared vertices) around the triangles with a cut edge in a border
// domain: tuned for closeness to the one solve against build time (docs/CONCEPTS.md).
constexpr int kBorderRings = 1;

uint64_t spreadBits(uint64_t x) {  // 21 bits to every third of 63
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

} // namespace

std::vector<uint32_t> partitionFaces(const TriangleMesh& mesh, const std::vector<uint32_t>& faces,
                                     uint32_t partCount) {
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::dvec3 extent = glm::max(hi - lo, glm::dvec3(1e-300));
    std::vector<std::pair<uint64_t, uint32_t>> order(faces.size());
    for (uint32_t k = 0; k < faces.size(); ++k) {
        const auto& tri = mesh.triangles[faces[k]];
        const glm::dvec3 c = (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0;
        const glm::dvec3 unit = glm::clamp((c - lo) / extent, 0.0, 1.0) * double((1 << 21) - 1);
        order[k] = {spreadBits(uint64_t(unit.x)) | spreadBits(uint64_t(unit.y)) << 1 |
                        spreadBits(uint64_t(unit.z)) << 2,
                    k};
    }
    std::sort(order.begin(), order.end());
    std::vector<uint32_t> partOf(faces.size());
    for (size_t rank = 0; rank < order.size(); ++rank)
        partOf[order[rank].second] = uint32_t(uint64_t(rank) * partCount / order.size());
    return partOf;
}

namespace {
struct Solver {
    const SolveInput& in;
    const G1Options& options;       // progress: nullptr
    const std::vector<glm::dvec3>& defaults;
    std::vector<glm::dvec3>& points;
    std::vector<int32_t>& column;   // the calling thread's scratch
    std::vector<int32_t> faceSlot;  // per face: its index in the domain being split, or -1
    uint32_t parts = 0;             // the whole mesh was split into (0: not split)
    uint32_t iterations = 0;

    std::pair<uint32_t, uint32_t> facesOf(uint32_t edge) const {  // (every edge with equations is interior)
        const uint32_t h = in.layout->canonical[edge];
        return {h / 3, in.topo->twin[h] / 3};
    }

    /// Solves the domain (its unknowns move in `points`): at once when it is small, else as a
    /// border domain (recursively) and independent parts (concurrently).
    void solve(SolvePart& domain, bool top);
    /// The border domain: the faces marked inBorder (per index in domain.faces), the equations
    /// among them and the domain's unknowns (unknown[point] != 0) that those see.
    SolvePart borderDomain(const SolvePart& domain, const std::vector<uint8_t>& inBorder,
                           const std::vector<uint8_t>& unknown) const;
    /// Every part on its own, concurrently: its faces, its equations and the unknowns they see
    /// that are still free (unknown[point] == 1).
    void solveParts(std::vector<std::vector<uint32_t>>& partFacesOf,
                    std::vector<std::vector<uint32_t>>& partEquations, const std::vector<uint8_t>& unknown);
};

// The parts' result is accepted at this relative residual over all equations, what one solve
// accepts as final after GMRES (g1_kkt.cpp; the builder needs 1e-9); above it the whole mesh is
// solved at once (tuned for cheese.off, docs/CONCEPTS.md).
constexpr double kAccept = 2.5e-10;

void Solver::solve(SolvePart& domain, bool top) {
    const TriangleMesh& mesh = *in.mesh;
    const std::vector<Equation>& equations = *in.equations;
    const uint32_t partFaces = options.partFaces;
    auto solveAtOnce = [&] {
        const PartOutput out = solvePart(in, domain, defaults, points, column, options);
        iterations = std::max(iterations, out.iterations);
    };
    if (domain.faces.size() <= kPartsFrom * uint64_t(partFaces)) return solveAtOnce();
    const uint32_t partCount = uint32_t((domain.faces.size() + partFaces - 1) / partFaces);
    const std::vector<uint32_t> partOf = partitionFaces(mesh, domain.faces, partCount);
    for (uint32_t k = 0; k < domain.faces.size(); ++k) faceSlot[domain.faces[k]] = int32_t(k);
    auto isCut = [&](uint32_t edge) {
        const auto [a, b] = facesOf(edge);
        return partOf[size_t(faceSlot[a])] != partOf[size_t(faceSlot[b])];
    };
    // the domain's unknowns, as a mask
    std::vector<uint8_t> unknown(points.size(), 0);
    for (uint32_t i : domain.unknowns) unknown[i] = 1;

    // ---- the border domain ----
    std::vector<uint8_t> inBorder(domain.faces.size(), 0);
    for (uint32_t i : domain.equations)
        if (isCut(equations[i].edge)) {
            const auto [a, b] = facesOf(equations[i].edge);
            inBorder[size_t(faceSlot[a])] = inBorder[size_t(faceSlot[b])] = 1;
        }
    std::vector<uint8_t> vertexMark(mesh.positions.size());
    for (int ring = 0; ring < kBorderRings; ++ring) {
        std::fill(vertexMark.begin(), vertexMark.end(), 0);
        for (uint32_t k = 0; k < domain.faces.size(); ++k)
            if (inBorder[k])
                for (uint32_t v : mesh.triangles[domain.faces[k]]) vertexMark[v] = 1;
        for (uint32_t k = 0; k < domain.faces.size(); ++k)
            for (uint32_t v : mesh.triangles[domain.faces[k]]) inBorder[k] |= vertexMark[v];
    }
    vertexMark = {};
    // A domain that is mostly border (over 3/4: the border domains' own borders can be, they
    // are strips a few triangles wide) is solved at once: splitting it would hardly shrink the
    // problem, and strips factorise cheaply (short separators). Below 3/4, every level of the
    // recursion is smaller than the one before.
    const size_t borderFaces = size_t(std::count(inBorder.begin(), inBorder.end(), uint8_t(1)));
    if (4 * borderFaces > 3 * domain.faces.size()) {
        for (uint32_t t : domain.faces) faceSlot[t] = -1;
        return solveAtOnce();
    }
    if (top) parts = partCount;
    SolvePart border = borderDomain(domain, inBorder, unknown);
    // the parts' faces and equations (before the recursion reuses faceSlot)
    std::vector<std::vector<uint32_t>> partFacesOf(partCount), partEquations(partCount);
    for (uint32_t k = 0; k < domain.faces.size(); ++k) partFacesOf[partOf[k]].push_back(domain.faces[k]);
    std::vector<uint32_t> cut;
    for (uint32_t i : domain.equations) {
        if (isCut(equations[i].edge)) cut.push_back(i);
        else partEquations[partOf[size_t(faceSlot[facesOf(equations[i].edge).first])]].push_back(i);
    }
    for (uint32_t t : domain.faces) faceSlot[t] = -1;
    inBorder = {};
    solve(border, false);

    // fixed: the unknowns the cut edges' equations see; the border domain's other points go
    // back to their defaults (the parts solve for them)
    for (uint32_t i : cut)
        for (const auto& term : equations[i].terms)
            if (unknown[term.first]) unknown[term.first] = 2;
    for (uint32_t i : border.unknowns)
        if (unknown[i] != 2) points[i] = defaults[i];
    border = {};
    cut = {};

    solveParts(partFacesOf, partEquations, unknown);
}

SolvePart Solver::borderDomain(const SolvePart& domain, const std::vector<uint8_t>& inBorder,
                               const std::vector<uint8_t>& unknown) const {
    const Layout& layout = *in.layout;
    const std::vector<Equation>& equations = *in.equations;
    SolvePart border;
    std::vector<uint8_t> mark(points.size(), 0);
    for (uint32_t k = 0; k < domain.faces.size(); ++k)
        if (inBorder[k]) {
            const uint32_t t = domain.faces[k];
            border.faces.push_back(t);
            for (uint32_t s = 0; s < 6; ++s) mark[layout.faceBase(t) + s] = unknown[layout.faceBase(t) + s];
        }
    for (uint32_t i : domain.equations) {
        const auto [a, b] = facesOf(equations[i].edge);
        if (!inBorder[size_t(faceSlot[a])] || !inBorder[size_t(faceSlot[b])]) continue;
        border.equations.push_back(i);
        for (const auto& term : equations[i].terms) mark[term.first] |= unknown[term.first];
    }
    for (uint32_t i : domain.unknowns)
        if (mark[i]) border.unknowns.push_back(i);
    return border;
}

void Solver::solveParts(std::vector<std::vector<uint32_t>>& partFacesOf,
                        std::vector<std::vector<uint32_t>>& partEquations, const std::vector<uint8_t>& unknown) {
    const Layout& layout = *in.layout;
    const std::vector<Equation>& equations = *in.equations;
    const uint32_t partCount = uint32_t(partFacesOf.size());
    std::atomic<uint32_t> next{0};
    std::mutex iterationsMutex;
    auto work = [&](std::vector<int32_t>& columnScratch) {
        SolvePart part;
        for (uint32_t k; (k = next++) < partCount;) {
            part.faces = std::move(partFacesOf[k]);
            part.equations = std::move(partEquations[k]);
            part.unknowns.clear();
            auto add = [&](uint32_t i) {
                if (unknown[i] == 1) part.unknowns.push_back(i);
            };
            for (uint32_t t : part.faces)
                for (uint32_t s = 0; s < 6; ++s) add(layout.faceBase(t) + s);
            for (uint32_t i : part.equations)
                for (const auto& term : equations[i].terms) add(term.first);
            std::sort(part.unknowns.begin(), part.unknowns.end());
            part.unknowns.erase(std::unique(part.unknowns.begin(), part.unknowns.end()), part.unknowns.end());
            const PartOutput out = solvePart(in, part, defaults, points, columnScratch, options);
            const std::lock_guard<std::mutex> lock(iterationsMutex);
            iterations = std::max(iterations, out.iterations);
        }
    };
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const unsigned threadCount = std::min<unsigned>(partCount, options.threads > 0 ? unsigned(options.threads) : hardware);
    std::vector<std::thread> threads;
    std::vector<std::vector<int32_t>> scratch(threadCount);
    for (unsigned i = 1; i < threadCount; ++i) {
        scratch[i].assign(points.size(), -1);
        threads.emplace_back(work, std::ref(scratch[i]));
    }
    work(column);
    for (std::thread& t : threads) t.join();
}

} // namespace

std::optional<SolveOutput> solveInParts(const SolveInput& in, std::vector<glm::dvec3> points,
                                        const G1Options& options) {
    const std::vector<Equation>& equations = *in.equations;
    const uint32_t faceCount = in.layout->faceCount;
    SolvePart whole = wholeMesh(in);

    const std::vector<glm::dvec3> defaults = points;
    const ScopedBlasThreads blasThreads(options.solverThreads);
    G1Options partOptions = options;
    partOptions.progress = nullptr;
    if (options.progress) options.progress("solving in parts", 0.0);
    std::vector<int32_t> column(points.size(), -1);
    Solver solver{in, partOptions, defaults, points, column, std::vector<int32_t>(faceCount, -1)};
    solver.solve(whole, true);
    if (options.progress) options.progress("solving in parts", 1.0);

    // ---- every equation on the final points ----
    SolveOutput out;
    out.iterations = solver.iterations;
    for (uint32_t i = 0; i < equations.size(); ++i) {
        double norm2 = 0.0;
        glm::dvec3 sum(0.0);
        for (const auto& [idx, w] : equations[i].terms) norm2 += w * w, sum += w * points[idx];
        const double worstCoordinate = std::max({std::abs(sum.x), std::abs(sum.y), std::abs(sum.z)}) /
                                       std::sqrt(norm2) / in.rowScale[i];
        if (!(worstCoordinate <= out.residual)) out.residual = worstCoordinate, out.worstEquation = i;
    }
    if (!(out.residual <= kAccept)) return std::nullopt;
    out.points = std::move(points);
    out.parts = std::max(1u, solver.parts);
    return out;
}

} // namespace quintess::g1
