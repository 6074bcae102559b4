// Kinked creases: crease vertices whose sectors cannot hold a fan get one normal.
//
// Along a crease edge the tangent at a vertex must lie in the tangent planes of both sectors it
// separates, so it is their intersection n1 x n2 (g1_tangents.cpp). A crease that passes
// through a vertex (two crease edges, two sectors) therefore has collinear tangents there, one
// per side: fine where the crease runs straight on, but at a kink each sector's corners must
// fill a half turn between them (a singular patch corner with a flipped normal; docs/CONCEPTS.md,
// "Kinked creases"). More crease edges have the same problem wherever the angle between a
// sector's two crease tangents is out of reach of its corners, and so do crease tangents that
// make the sectors wind round twice.
//
// There is no normal pair that keeps both sectors interpolated and the corner regular, so such a
// vertex gets one normal for all its corners (the angle-weighted normal of the whole fan): its
// crease edges stay C0 (no G1 condition), their tangents are projections like any other edge,
// and the surface is smooth at that one point. Only estimated normals are merged; file normals
// are kept.
#include <cmath>

#include "g1_internal.h"

namespace quintess::g1 {

namespace {
// A sector of m corners needs its two crease tangents between m x 1 deg and m x 179 deg apart
// (the corner range a spread fan gets, g1_tangents.cpp).
const double kMinCorner = 1.0 * M_PI / 180.0, kMaxCorner = 179.0 * M_PI / 180.0;
} // namespace

uint32_t mergeKinkedCreaseSectors(const TriangleMesh& mesh, const MeshTopology& topo,
                                  std::vector<glm::dvec3>& normals) {
    uint32_t merged = 0;
    VertexFan fan;
    std::vector<uint8_t> fixed;
    for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
        walkFan(mesh, topo, v, fan);
        if (fan.size() == 0 || fanSectorEnds(fan, normals, fixed) == 0) continue;
        const std::vector<uint32_t>& halfedges = fan.halfedges;
        const std::vector<glm::dvec3>& chord = fan.chords;
        const bool closed = fan.closed;
        const size_t k = fan.size(), corners = fan.corners();
        // each fixed direction: the crease tangent, or a boundary edge projected on its sector
        auto tangentAt = [&](size_t i, const glm::dvec3& sectorNormal) {
            glm::dvec3 t;
            if (closed || (i > 0 && i + 1 < k)) {
                t = glm::cross(normals[halfedges[(i + k - 1) % k]], normals[halfedges[i]]);
                if (glm::dot(t, chord[i]) < 0.0) t = -t;
            } else {
                t = (chord[i] - glm::dot(chord[i], sectorNormal) * sectorNormal) / glm::length(chord[i]);
            }
            return t;
        };
        size_t first = 0;
        while (!fixed[first]) ++first;
        bool kinked = false;
        for (size_t s = first;;) {
            size_t m = 0;
            do ++m;
            while (!fixed[(s + m) % k] && m < corners);
            // (a sector that ends at a boundary edge can always hold its fan: the tangent
            // rule may turn that edge's direction, g1_tangents.cpp)
            const bool boundaryEnd = !closed && (s == 0 || s + m == k - 1);
            const glm::dvec3 n = normals[halfedges[s]];
            const glm::dvec3 a = tangentAt(s, n), b = tangentAt((s + m) % k, n);
            double angle = std::atan2(glm::dot(glm::cross(a, b), n), glm::dot(a, b));
            if (angle <= 0.0) angle += 2.0 * M_PI;
            // (a sector never spans a full turn: two sectors whose crease tangents coincide, both
            // chords on one side of the crease line, each did: cactus.off)
            if (!boundaryEnd && (!(glm::length(a) > 1e-12 && glm::length(b) > 1e-12) || angle < double(m) * kMinCorner ||
                                 angle > std::min(double(m) * kMaxCorner, 2.0 * M_PI - kMinCorner)))
                kinked = true;
            s = (s + m) % k;
            if (kinked || s == first || (!closed && s == k - 1)) break;
        }

        if (!kinked) continue;
        glm::dvec3 sum(0.0);
        for (size_t i = 0; i < corners; ++i) {
            const glm::dvec3 a = chord[i], b = chord[(i + 1) % k];
            const glm::dvec3 f = glm::cross(a, b);
            const double len = glm::length(f);
            if (len > 0.0) sum += std::atan2(len, glm::dot(a, b)) * f / len;
        }
        if (!(glm::length(sum) > 1e-12)) continue;  // (a sum of unit normals times angles)
        const glm::dvec3 n = glm::normalize(sum);
        for (size_t i = 0; i < corners; ++i) normals[halfedges[i]] = n;
        ++merged;
    }
    return merged;
}

} // namespace quintess::g1
