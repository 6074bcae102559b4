// repairMesh: the stages in order (mesh_repair_stages.h), the report's summary line, and the
// same repair applied to another pose.
#include "quintess/mesh_repair.h"

#include <cmath>
#include <numeric>
#include <string>

#include "mesh_describe.h"
#include "mesh_repair_stages.h"
#include "quintess/mesh_topology.h"

namespace quintess {

using mesh::describeTriangle;
using mesh::meshPrefix;

namespace {

// What repairMesh cannot work on: indices out of range, non-finite positions, per-corner or
// per-triangle arrays of the wrong size.
Status checkInput(const TriangleMesh& mesh) {
    const size_t triangles = mesh.triangles.size();
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::dvec3& p = mesh.positions[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return Error{meshPrefix(mesh) + "vertex " + std::to_string(v) + " has a non-finite coordinate"};
    }
    for (uint32_t t = 0; t < triangles; ++t)
        for (uint32_t v : mesh.triangles[t])
            if (v >= mesh.positions.size())
                return Error{meshPrefix(mesh) + describeTriangle(mesh, t) + ": vertex index " + std::to_string(v) +
                             " out of range (the mesh has " + std::to_string(mesh.positions.size()) + " vertices)"};
    const auto sized = [&](size_t n, size_t per) { return n == 0 || n == per * triangles; };
    bool ok = sized(mesh.cornerNormals.size(), 3) && sized(mesh.smoothingGroups.size(), 1) &&
              sized(mesh.sourceFace.size(), 1) && sized(mesh.sourceLine.size(), 1);
    for (const MeshAttribute& a : mesh.attributes) ok &= a.values.size() == 3 * size_t(a.components) * triangles;
    if (!ok) return Error{meshPrefix(mesh) + "per-corner or per-triangle data of the wrong size"};
    if (triangles >= UINT32_MAX / 3) return Error{meshPrefix(mesh) + "too many triangles"};
    return {};
}

// The mesh's per-corner and per-triangle data in the work's triangle order.
void applyWork(const mesh::RepairWork& w, TriangleMesh& mesh, RepairReport& report) {
    const size_t triangles = w.triangles.size();
    report.cornerSource.resize(3 * triangles);
    for (size_t t = 0; t < triangles; ++t)
        for (int c = 0; c < 3; ++c) report.cornerSource[3 * t + c] = w.corners[t][c];
    const auto perCorner = [&](auto& values, size_t components) {
        std::remove_reference_t<decltype(values)> out(3 * triangles * components);
        for (size_t c = 0; c < 3 * triangles; ++c)
            for (size_t k = 0; k < components; ++k) out[c * components + k] = values[report.cornerSource[c] * components + k];
        values = std::move(out);
    };
    const auto perTriangle = [&](std::vector<uint32_t>& values) {
        if (values.empty()) return;
        std::vector<uint32_t> out(triangles);
        for (size_t t = 0; t < triangles; ++t) out[t] = values[w.corners[t][0] / 3];
        values = std::move(out);
    };
    if (!mesh.cornerNormals.empty()) perCorner(mesh.cornerNormals, 1);
    for (MeshAttribute& a : mesh.attributes) perCorner(a.values, a.components);
    perTriangle(mesh.smoothingGroups);
    perTriangle(mesh.sourceFace);
    perTriangle(mesh.sourceLine);
    mesh.triangles = w.triangles;
}

std::string count(uint32_t n, const char* singular, const char* plural) {
    return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

} // namespace

bool RepairReport::changed() const {
    return weldedVertices || duplicateFaces || collapsedDegenerate || removedDegenerate || nonManifoldEdges ||
           splitVertices || flippedTriangles || replacedNormals || tiltedNormals || creasedFans;
}

Result<RepairReport> repairMesh(TriangleMesh& mesh, const RepairOptions& options) {
    if (Status s = checkInput(mesh); !s) return s.error();
    RepairReport report;
    report.inputVertices = uint32_t(mesh.positions.size());
    report.inputTriangles = mesh.triangles;
    report.vertexSource.resize(mesh.positions.size());
    std::iota(report.vertexSource.begin(), report.vertexSource.end(), 0u);
    {
        std::vector<uint8_t> referenced(mesh.positions.size(), 0);
        for (const auto& tri : mesh.triangles)
            for (uint32_t v : tri) referenced[v] = 1;
        for (uint8_t r : referenced) report.unreferencedVertices += !r;
    }
    mesh::RepairWork work{mesh, report, mesh.triangles, {}};
    work.corners.resize(mesh.triangles.size());
    for (uint32_t t = 0; t < work.corners.size(); ++t) work.corners[t] = {3 * t, 3 * t + 1, 3 * t + 2};

    mesh::weldVertices(work, options.weld);
    mesh::removeRepeatedVertexTriangles(work);
    mesh::dropDuplicateFaces(work);
    mesh::collapseDegenerateTriangles(work);
    mesh::splitNonManifold(work);
    if (Status s = mesh::orientComponents(work); !s) return s.error();
    applyWork(work, mesh, report);
    if (mesh.triangles.empty()) return Error{meshPrefix(mesh) + "no triangles are left after the repair (all were degenerate)"};

    Result<MeshTopology> topo = buildTopology(mesh);
    if (!topo) return Error{"after the repair: " + topo.error().message};
    if (options.fileNormals)
        if (Status s = mesh::repairFileNormals(mesh, *topo, report); !s) return s.error();
    return report;
}

std::string repairSummary(const RepairReport& r) {
    if (!r.changed()) return "";
    std::vector<std::string> parts;
    if (r.weldedVertices) parts.push_back(count(r.weldedVertices, "vertex welded", "vertices welded"));
    if (r.duplicateFaces) parts.push_back(count(r.duplicateFaces, "duplicate face dropped", "duplicate faces dropped"));
    if (const uint32_t degenerate = r.collapsedDegenerate + r.removedDegenerate) {
        std::string how;
        if (r.collapsedDegenerate) {
            how = count(r.collapsedDegenerate, "edge collapse", "edge collapses");
            if (r.collapsedNeighbours) how += " (with " + count(r.collapsedNeighbours, "neighbour", "neighbours") + ")";
        }
        if (r.removedDegenerate)
            how += (how.empty() ? "" : ", ") + count(r.removedDegenerate, "hole left as a boundary", "holes left as boundaries");
        parts.push_back(count(degenerate, "degenerate triangle removed", "degenerate triangles removed") + " (" + how + ")");
    }
    if (r.nonManifoldEdges) parts.push_back(count(r.nonManifoldEdges, "non-manifold edge split", "non-manifold edges split"));
    if (r.splitVertices) parts.push_back(count(r.splitVertices, "bowtie vertex split", "bowtie vertices split"));
    if (r.flippedTriangles) parts.push_back(count(r.flippedTriangles, "triangle flipped", "triangles flipped") + " to a consistent orientation");
    if (r.replacedNormals)
        parts.push_back(count(r.replacedNormals, "zero-length or non-finite normal replaced", "zero-length or non-finite normals replaced"));
    if (r.tiltedNormals) parts.push_back(count(r.tiltedNormals, "folding normal tilted", "folding normals tilted"));
    if (r.creasedFans) parts.push_back(count(r.creasedFans, "folded fan split by creases", "folded fans split by creases"));
    if (r.unreferencedVertices) parts.push_back(count(r.unreferencedVertices, "unreferenced vertex ignored", "unreferenced vertices ignored"));
    std::string line = "repaired: ";
    for (size_t i = 0; i < parts.size(); ++i) line += (i ? ", " : "") + parts[i];
    return line;
}

Result<TriangleMesh> applyRepair(const RepairReport& report, const TriangleMesh& repaired, const TriangleMesh& pose) {
    const std::string name = pose.sourceName.empty() ? std::string("pose") : pose.sourceName;
    if (pose.positions.size() != report.inputVertices)
        return Error{name + ": " + std::to_string(pose.positions.size()) + " vertices, the rest mesh has " +
                     std::to_string(report.inputVertices)};
    if (pose.triangles.size() != report.inputTriangles.size())
        return Error{name + ": " + std::to_string(pose.triangles.size()) + " triangles, the rest mesh has " +
                     std::to_string(report.inputTriangles.size())};
    for (size_t t = 0; t < pose.triangles.size(); ++t)
        if (pose.triangles[t] != report.inputTriangles[t])
            return Error{name + ": triangle " + std::to_string(t) + " differs from the rest mesh's"};
    TriangleMesh out = repaired;
    out.sourceName = pose.sourceName;
    for (size_t v = 0; v < out.positions.size(); ++v) out.positions[v] = pose.positions[report.vertexSource[v]];
    out.cornerNormals.clear();
    if (pose.cornerNormals.size() == 3 * pose.triangles.size()) {
        out.cornerNormals.resize(report.cornerSource.size());
        for (size_t c = 0; c < report.cornerSource.size(); ++c) out.cornerNormals[c] = pose.cornerNormals[report.cornerSource[c]];
    }
    return out;
}

} // namespace quintess
