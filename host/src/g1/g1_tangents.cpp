// Tangent rule: the tangent points of every boundary curve, and X vertex classification.
//
// Jiang (section 3) takes the edge-end tangents as given data in the vertex tangent planes. Our
// rule, per edge end at vertex a with chord d = b - a and unit normal n:
//   direction  t = the chord projected onto the tangent plane, normalised; on a crease edge the
//              tangent must lie in both sectors' planes, so t = n1 x n2 (sign towards b);
//   length     |c1 - c0| = (2/5) |d| / (1 + cos phi), phi = angle between t and d.
// The length is the cubic Hermite length that reproduces a circular arc exactly at its ends
// ((4/3) R tan(theta/4) = (2/3)|d| / (1 + cos(theta/2))), times 3/5 for the degree-elevated
// quintic; on sphere data the boundary curves are then within ~1e-10 R of the sphere.
// (Deviation from the paper, which leaves tangents free; shared/MATH.md: the chord/5 rule flings
// points away on curved meshes.)
//
// X vertices: an interior valence-4 vertex without creases whose opposite tangent directions are
// collinear within options.xVertexTolerance is snapped to exactly collinear directions
// (t0 = -t2 = normalise(t0 - t2), same for t1, t3). Nearly-X vertices would need twist changes
// of order 1/angle; exact ones are handled by quadratic scalar functions (g1_scalars.cpp).
#include <algorithm>
#include <cmath>

#include "g1_internal.h"

namespace quintess::g1 {

namespace {

glm::dvec3 tangentDirection(const glm::dvec3& chord, const glm::dvec3& n1, const glm::dvec3& n2) {
    const glm::dvec3 cr = glm::cross(n1, n2);
    const double crLen = glm::length(cr);
    if (crLen > 1e-10) {  // crease: the only direction in both tangent planes
        glm::dvec3 t = cr / crLen;
        return glm::dot(t, chord) < 0.0 ? -t : t;
    }
    glm::dvec3 t = chord - glm::dot(chord, n1) * n1;
    const double len = glm::length(t);
    if (len <= 1e-300) {  // chord along the normal: any tangent direction, pick a stable one
        glm::dvec3 axis = std::abs(n1.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        t = glm::normalize(glm::cross(n1, axis));
        return t;
    }
    return t / len;
}

double tangentLength(const glm::dvec3& chord, const glm::dvec3& dir) {
    const double len = glm::length(chord);
    const double cosPhi = std::clamp(glm::dot(dir, chord) / len, 0.0, 1.0);
    return 0.4 * len / (1.0 + cosPhi);
}

} // namespace

Tangents computeTangents(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                         const std::vector<glm::dvec3>& cornerNormals,
                         const std::vector<uint8_t>& creases, const G1Options& options) {
    Tangents tg;
    std::vector<glm::dvec3> dir(2 * layout.edgeCount);
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        const uint32_t h = layout.canonical[e], tw = topo.twin[h];
        const glm::dvec3 a = mesh.positions[halfedgeOrigin(mesh, h)];
        const glm::dvec3 b = mesh.positions[halfedgeTarget(mesh, h)];
        // normals at a and b on P's side and on Q's side (same vector unless e is a crease)
        const glm::dvec3 nA1 = cornerNormals[h], nB1 = cornerNormals[MeshTopology::next(h)];
        const glm::dvec3 nA2 = tw == kNoHalfedge ? nA1 : cornerNormals[MeshTopology::next(tw)];
        const glm::dvec3 nB2 = tw == kNoHalfedge ? nB1 : cornerNormals[tw];
        dir[2 * e] = tangentDirection(b - a, nA1, nA2);
        dir[2 * e + 1] = tangentDirection(a - b, nB1, nB2);
    }

    tg.isX.assign(layout.vertexCount, 0);
    for (uint32_t v = 0; v < layout.vertexCount; ++v) {
        const uint32_t h0 = topo.vertexHalfedge[v];
        if (h0 == kNoHalfedge || topo.isBoundaryVertex[v]) continue;
        uint32_t out[5];
        int valence = 0;
        bool creased = false;
        for (uint32_t h = h0; valence < 5;) {
            out[valence++] = h;
            creased = creased || creases[h];
            h = topo.nextAroundOrigin(h);
            if (h == h0 || h == kNoHalfedge) break;
        }
        if (valence != 4 || creased) continue;
        auto slot = [&](uint32_t h) {
            const uint32_t e = layout.edgeOf[h];
            return 2 * e + (layout.canonical[e] == h ? 0 : 1);
        };
        const double cosTol = std::cos(options.xVertexTolerance);
        const uint32_t s0 = slot(out[0]), s1 = slot(out[1]), s2 = slot(out[2]), s3 = slot(out[3]);
        if (-glm::dot(dir[s0], dir[s2]) < cosTol || -glm::dot(dir[s1], dir[s3]) < cosTol) continue;
        const glm::dvec3 t02 = glm::normalize(dir[s0] - dir[s2]);
        const glm::dvec3 t13 = glm::normalize(dir[s1] - dir[s3]);
        dir[s0] = t02;
        dir[s2] = -t02;
        dir[s1] = t13;
        dir[s3] = -t13;
        tg.isX[v] = 1;
        ++tg.xCount;
    }

    tg.atEnd.resize(2 * layout.edgeCount);
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        const uint32_t h = layout.canonical[e];
        const glm::dvec3 a = mesh.positions[halfedgeOrigin(mesh, h)];
        const glm::dvec3 b = mesh.positions[halfedgeTarget(mesh, h)];
        tg.atEnd[2 * e] = tangentLength(b - a, dir[2 * e]) * dir[2 * e];
        tg.atEnd[2 * e + 1] = tangentLength(a - b, dir[2 * e + 1]) * dir[2 * e + 1];
    }
    return tg;
}

} // namespace quintess::g1
