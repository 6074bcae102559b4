// TEMPORARY (removed when host/src/mesh implements them): angle-weighted corner normals with
// crease sectors and dihedral creases, so the g1 tests link before the mesh area lands.
#include <algorithm>
#include <cmath>
#include "quintess/mesh_topology.h"

namespace quintess {

std::vector<uint8_t> markCreaseEdges(const TriangleMesh& mesh, const MeshTopology& topo,
                                     double deg) {
    std::vector<uint8_t> c(topo.twin.size(), 0);
    if (deg < 0) return c;
    auto fn = [&](uint32_t t) {
        const auto& tr = mesh.triangles[t];
        return glm::normalize(glm::cross(mesh.positions[tr[1]] - mesh.positions[tr[0]],
                                         mesh.positions[tr[2]] - mesh.positions[tr[0]]));
    };
    for (uint32_t h = 0; h < c.size(); ++h) {
        uint32_t tw = topo.twin[h];
        if (tw == kNoHalfedge) continue;
        double a = std::acos(std::clamp(glm::dot(fn(h / 3), fn(tw / 3)), -1.0, 1.0));
        c[h] = a > deg * M_PI / 180.0;
    }
    return c;
}

Result<std::vector<glm::dvec3>> computeCornerNormals(const TriangleMesh& mesh,
                                                     const MeshTopology& topo, NormalMode mode,
                                                     const std::vector<uint8_t>& creases) {
    if ((mode == NormalMode::File || mode == NormalMode::Auto) && !mesh.cornerNormals.empty()) {
        std::vector<glm::dvec3> n = mesh.cornerNormals;
        for (auto& x : n) x = glm::normalize(x);
        return n;
    }
    const size_t H = topo.twin.size();
    std::vector<glm::dvec3> w(H);
    for (uint32_t h = 0; h < H; ++h) {
        const auto& tr = mesh.triangles[h / 3];
        int c = h % 3;
        glm::dvec3 p = mesh.positions[tr[c]], a = mesh.positions[tr[(c + 1) % 3]] - p,
                   b = mesh.positions[tr[(c + 2) % 3]] - p;
        glm::dvec3 n = glm::normalize(glm::cross(a, b));
        double ang = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
        w[h] = mode == NormalMode::Area ? glm::cross(a, b) : ang * n;
    }
    std::vector<glm::dvec3> out(H);
    // corner h (origin of h): sum over the sector: walk both directions until crease/boundary
    for (uint32_t h = 0; h < H; ++h) {
        glm::dvec3 s = w[h];
        uint32_t g = h;
        bool full = false;
        for (;;) {  // forward: twin(prev(g)) crosses edge prev(g)
            uint32_t pe = MeshTopology::prev(g);
            if (topo.twin[pe] == kNoHalfedge || creases[pe]) break;
            g = topo.twin[pe];
            if (g == h) { full = true; break; }
            s += w[g];
        }
        if (!full) {
            g = h;
            for (;;) {  // backward: crosses edge g
                if (topo.twin[g] == kNoHalfedge || creases[g]) break;
                g = MeshTopology::next(topo.twin[g]);
                if (g == h) break;
                s += w[g];
            }
        }
        out[h] = glm::normalize(s);
    }
    return out;
}

} // namespace quintess
