// Tangent rule: the tangent points of every boundary curve, and X vertex classification.
//
// Jiang (section 3) takes the edge-end tangents as given data in the vertex tangent planes. Our
// rule, per edge end at vertex a with chord d = b - a and unit normal n:
//   direction  t = the chord projected onto the tangent plane, normalised; on a crease edge the
//              tangent must lie in both sectors' planes, so t = n1 x n2 (sign towards b);
//   length     |c1 - c0| = (2/5) |d| / (1 + cos phi), phi = angle between t and d  (Arc rule),
//              the cubic Hermite length that reproduces a circular arc exactly at its ends,
//              times 3/5 for the degree-elevated quintic;
//              times the Fitted factor (FittedLengths) for normals estimated from the mesh.
// Fans with no usable projection are spread out around the normal (spreadDegenerateFans), and
// nearly opposite cross tangents are snapped to opposite (mu = 0; four at a valence-4 vertex make
// an X vertex). docs/CONCEPTS.md ("Shape on sphere data", "Spread fans", "X vertices") gives
// the reasons and the measurements.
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

// Sine of the elevation of a chord below the tangent plane of `normal` (> 0 on convex data).
double elevation(const glm::dvec3& chord, const glm::dvec3& normal) {
    return -glm::dot(chord, normal) / glm::length(chord);
}

// The Fitted rule's factor on the Arc length, k = 1 + w (clamp((s_ref s + eps^2) / (s^2 + eps^2),
// 1/1.25, 1.25) - 1), s and s_ref the sines of the chord's elevation over the planes of the
// corner normal and of the sphere-exact one: the tangent point's height becomes the one the
// reference normal predicts. Per vertex: eps (a tenth of the mean |s| of its edges, at least
// twice the angle between its two normals) and the umbilic weight w in [0, 1], from the spread
// of the normal curvature estimates 2 s_ref / |d| of its edges: w = 1 - spread / 0.25 with
// spread = (max - min) / (|max| + |min|), 0 when the estimates change sign and at boundary and
// crease vertices. Empty reference normals: every factor is 1.
class FittedLengths {
  public:
    FittedLengths(const TriangleMesh& mesh, const MeshTopology& topo,
                  const std::vector<uint8_t>& creases, const std::vector<glm::dvec3>& normals,
                  const std::vector<glm::dvec3>& reference) {
        if (reference.empty()) return;
        const size_t vertexCount = mesh.positions.size();
        std::vector<double> sumAbs(vertexCount, 0.0), kMin(vertexCount, HUGE_VAL),
            kMax(vertexCount, -HUGE_VAL), disagreement(vertexCount, 0.0);
        std::vector<uint32_t> count(vertexCount, 0);
        std::vector<uint8_t> excluded(vertexCount, 0);
        for (uint32_t h = 0; h < topo.twin.size(); ++h) {  // each end of every half-edge
            const uint32_t end[2] = {halfedgeOrigin(mesh, h), halfedgeTarget(mesh, h)};
            const uint32_t corner[2] = {h, MeshTopology::next(h)};
            const glm::dvec3 d = mesh.positions[end[1]] - mesh.positions[end[0]];
            for (int i = 0; i < 2; ++i) {
                const uint32_t v = end[i];
                const glm::dvec3 chord = i == 0 ? d : -d;
                sumAbs[v] += std::abs(elevation(chord, normals[corner[i]]));
                ++count[v];
                const double k = 2.0 * elevation(chord, reference[corner[i]]) / glm::length(chord);
                kMin[v] = std::min(kMin[v], k), kMax[v] = std::max(kMax[v], k);
                const glm::dvec3& a = normals[corner[i]];
                const glm::dvec3& b = reference[corner[i]];
                disagreement[v] = std::max(disagreement[v],
                                           std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
                if (creases[h]) excluded[v] = 1;
            }
        }
        eps_.assign(vertexCount, 0.0);
        umbilic_.assign(vertexCount, 0.0);
        for (uint32_t v = 0; v < vertexCount; ++v) {
            if (count[v] == 0 || excluded[v] || topo.isBoundaryVertex[v]) continue;
            eps_[v] = std::max(kEpsFraction * sumAbs[v] / count[v], kEpsDisagreement * disagreement[v]);
            if (!(kMin[v] * kMax[v] > 0.0)) continue;
            const double spread = (kMax[v] - kMin[v]) / (std::abs(kMax[v]) + std::abs(kMin[v]));
            umbilic_[v] = std::max(0.0, 1.0 - spread / kSpreadLimit);
        }
    }

    /// Factor on the Arc length at the end `v` of `chord`, for that corner's two normals.
    double factor(uint32_t v, const glm::dvec3& chord, const glm::dvec3& normal,
                  const glm::dvec3& reference) const {
        if (umbilic_.empty() || umbilic_[v] == 0.0) return 1.0;
        const double s = elevation(chord, normal), sRef = elevation(chord, reference);
        const double eps2 = eps_[v] * eps_[v];
        const double den = s * s + eps2;
        if (!(den > 0.0)) return 1.0;
        const double ratio = std::clamp((sRef * s + eps2) / den, 1.0 / kMaxFactor, kMaxFactor);
        return 1.0 + umbilic_[v] * (ratio - 1.0);
    }

  private:
    // (docs/CONCEPTS.md, "Shape on sphere data", has the measurements behind these)
    static constexpr double kEpsFraction = 0.1;      // near-flat and asymptotic directions: k ~ 1
    static constexpr double kEpsDisagreement = 2.0;  // for nearly flat vertices (cgal_mushroom)
    static constexpr double kSpreadLimit = 0.25;     // near-umbilic only (a torus grid: w = 0)
    static constexpr double kMaxFactor = 1.25;
    std::vector<double> eps_, umbilic_;
};

// The edge-end index (2e or 2e + 1, as in Tangents::atEnd) of each direction of a fan.
void fanSlots(const Layout& layout, const VertexFan& fan, std::vector<uint32_t>& slots) {
    slots.resize(fan.size());
    for (size_t i = 0; i < fan.size(); ++i) {
        const uint32_t h = fan.halfedges[i], e = layout.edgeOf[h];
        const bool atOrigin = !fan.incoming(i);
        slots[i] = 2 * e + ((layout.canonical[e] == h) == atOrigin ? 0 : 1);
    }
}

// Projected corners, in the vertex's tangent plane, whose sine is below this (turned over,
// or within 0.06 deg of flat or of closed) make the fan's directions be spread out (below):
// their alpha = 0 equation has mu and lambda ~1 / sin (tuned for corners of exactly 180 deg).
constexpr double kMinCornerSine = 1e-3;
// Smallest and largest corner of a spread fan.
const double kSpreadMinCorner = 1.0 * M_PI / 180.0, kSpreadMaxCorner = 179.0 * M_PI / 180.0;

// One sector of a fan: its corners first .. first + corners - 1 (mod the fan's size), the
// frame (e1, e2) of its normal's tangent plane, and theta[j], the angle of direction first + j
// from e1.
struct Sector {
    size_t first = 0, corners = 0;
    bool cyclic = false;                ///< one sector all round, no fixed direction
    glm::dvec3 n, e1, e2;
    std::vector<double> theta;
};

// Lays out a degenerate sector's free directions (all, or those between its two fixed ones:
// boundary edges and creases) around its normal like an exponential map: corner angles
// proportional to the triangles' own corner angles (clamped to [1, 179] deg), filling 2 pi or
// the angle between the fixed directions, rotated to best match the projections.
void spreadSector(const VertexFan& fan, const std::vector<uint32_t>& slots, const Sector& sector,
                  std::vector<glm::dvec3>& dir) {
    const size_t k = fan.size(), s = sector.first, m = sector.corners;
    const bool cyclic = sector.cyclic;
    const std::vector<glm::dvec3>& chord = fan.chords;
    const std::vector<double>& theta = sector.theta;
    const glm::dvec3 &n = sector.n, &e1 = sector.e1, &e2 = sector.e2;
    // the angle to fill: all round, or from the first fixed direction to the last
    double total = 2.0 * M_PI;
    if (!cyclic) {
        total = theta[m] - theta[0];
        while (total <= 0.0) total += 2.0 * M_PI;
    }
    std::vector<double> alpha(m), beta(m);
    double alphaSum = 0.0;
    for (size_t j = 0; j < m; ++j) {
        const glm::dvec3 a = chord[(s + j) % k], b = chord[(s + j + 1) % k];
        alpha[j] = std::max(1e-9, std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
        alphaSum += alpha[j];
    }
    // A boundary edge's direction is fixed only by its projection (it has no G1 condition, and
    // its curve belongs to one patch): where the projected angle between the sector's ends is
    // out of its corners' reach (a boundary fan folded over itself, both boundary edges
    // projected onto nearly one direction), such an end moves, and the sector spans its
    // triangles' own angle instead.
    const bool startFree = !fan.closed && s == 0, endFree = !fan.closed && s + m == k - 1;
    const double maxTotal = std::min(m * kSpreadMaxCorner, 2.0 * M_PI - kSpreadMinCorner);
    const bool reachable = total >= m * kSpreadMinCorner && total <= maxTotal;
    if (!cyclic && !reachable && (startFree || endFree)) total = std::clamp(alphaSum, m * kSpreadMinCorner, maxTotal);
    const bool moveStart = !cyclic && !reachable && startFree;
    const bool moveEnd = !cyclic && !reachable && endFree;
    // proportional corners, clamped (water filling: clamped corners keep their bound, the
    // others share the rest in proportion)
    std::vector<uint8_t> clamped(m, 0);
    const bool feasible = total >= m * kSpreadMinCorner && total <= m * kSpreadMaxCorner;
    for (size_t pass = 0; pass <= m; ++pass) {
        double fixedSum = 0.0, freeAlpha = 0.0;
        for (size_t j = 0; j < m; ++j)
            if (clamped[j]) fixedSum += beta[j];
            else freeAlpha += alpha[j];
        bool more = false;
        for (size_t j = 0; j < m; ++j) {
            if (clamped[j]) continue;
            beta[j] = (total - fixedSum) * alpha[j] / freeAlpha;
            if (!feasible) continue;
            if (beta[j] < kSpreadMinCorner) beta[j] = kSpreadMinCorner, clamped[j] = more = true;
            else if (beta[j] > kSpreadMaxCorner) beta[j] = kSpreadMaxCorner, clamped[j] = more = true;
        }
        if (!more) break;
    }
    // rotation: a fixed first direction stays; all round, the best fit to the projections,
    // weighted by how far each chord is from the normal
    double phi0 = theta[0];
    if (moveStart && !moveEnd) {  // the end stays
        phi0 = theta[m] - total;
    } else if (cyclic || moveStart) {
        double c = 0.0, sn = 0.0, cumulative = 0.0;
        for (size_t j = 0; j < (cyclic ? m : m + 1); ++j) {
            const glm::dvec3 d = chord[(s + j) % k];
            const double w = glm::length(d - glm::dot(d, n) * n) / glm::length(d) + 1e-3;
            c += w * std::cos(theta[j] - cumulative), sn += w * std::sin(theta[j] - cumulative);
            if (j < m) cumulative += beta[j];
        }
        phi0 = std::atan2(sn, c);
    }
    double phi = phi0;
    for (size_t j = 0; j <= m; ++j) {
        const bool free = cyclic ? j < m : (j > 0 && j < m) || (j == 0 && moveStart) || (j == m && moveEnd);
        if (free) dir[slots[(s + j) % k]] = std::cos(phi) * e1 + std::sin(phi) * e2;
        if (j < m) phi += beta[j];
    }
}

// Spreads the tangent directions of sectors whose projected corners are turned over or
// degenerate (spreadSector). Projection is the right tangent rule wherever the triangles face
// the vertex normal, and unfoldCornerNormals arranges that where it can; a fan folded over
// itself (no direction faces all its triangles), or one with a corner of 0 or 180 deg, has no
// good projection. Every patch corner then has its interpolated normal, and the G1 equations
// keep the two sides of every edge on the same side. Returns the number of vertices changed.
uint32_t spreadDegenerateFans(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                              const std::vector<glm::dvec3>& cornerNormals, std::vector<glm::dvec3>& dir) {
    uint32_t changed = 0;
    VertexFan fan;
    std::vector<uint32_t> slots;
    std::vector<uint8_t> fixed;
    Sector sector;
    for (uint32_t v = 0; v < layout.vertexCount; ++v) {
        walkFan(mesh, topo, v, fan);
        const size_t k = fan.size();
        if (k < 2) continue;
        fanSlots(layout, fan, slots);
        const size_t corners = fan.corners();
        // sectors end where the fan is open or the normal changes (a crease between two sectors)
        fanSectorEnds(fan, cornerNormals, fixed);
        size_t first = 0;
        while (first < k && !fixed[first]) ++first;
        const bool cyclic = first == k;  // one sector all round, no fixed direction
        if (cyclic) first = 0;
        bool vertexChanged = false;
        for (size_t s = first;;) {
            // the sector starting at direction s: corners s .. s + m - 1 (mod k)
            size_t m = 0;
            if (cyclic) m = k;
            else {
                do ++m;
                while (!fixed[(s + m) % k] && m < corners);
            }
            const glm::dvec3 n = cornerNormals[fan.halfedges[s]];
            glm::dvec3 e1 = dir[slots[s]] - glm::dot(dir[slots[s]], n) * n;
            if (!(glm::length(e1) > 1e-12)) break;
            e1 = glm::normalize(e1);
            const glm::dvec3 e2 = glm::cross(n, e1);
            auto angleOf = [&](const glm::dvec3& t) { return std::atan2(glm::dot(t, e2), glm::dot(t, e1)); };
            sector.theta.resize(m + 1);
            for (size_t j = 0; j <= m; ++j) sector.theta[j] = angleOf(dir[slots[(s + j) % k]]);
            bool degenerate = false;
            double sum = 0.0;
            for (size_t j = 0; j < m; ++j) {
                const glm::dvec3 a = dir[slots[(s + j) % k]], b = dir[slots[(s + j + 1) % k]];
                const double delta = std::atan2(glm::dot(glm::cross(a, b), n), glm::dot(a, b));
                sum += delta;
                if (!(delta > 0.0) || std::sin(delta) < kMinCornerSine) degenerate = true;
            }
            if (cyclic ? std::abs(sum - 2.0 * M_PI) > 1e-6 : sum >= 2.0 * M_PI) degenerate = true;
            if (degenerate) {
                sector.first = s, sector.corners = m, sector.cyclic = cyclic;
                sector.n = n, sector.e1 = e1, sector.e2 = e2;
                spreadSector(fan, slots, sector, dir);
                vertexChanged = true;
            }
            if (cyclic) break;
            s = (s + m) % k;
            if (s == first || (!fan.closed && s == k - 1)) break;
        }
        changed += vertexChanged;
    }
    return changed;
}

// The direction of every edge end: the chord projected onto the tangent plane, or the crease
// tangent; dir[2e] at the origin of the canonical half-edge, dir[2e + 1] at its target.
std::vector<glm::dvec3> tangentDirections(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                                          const std::vector<glm::dvec3>& cornerNormals) {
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
    return dir;
}

// Zero-mu edge ends and X vertices. Around vertex v the fan's tangents t_0..t_{k-1} (outgoing
// half-edges in fan order; at a boundary vertex the last one is the incoming boundary edge). The
// cross tangents of edge i are t_{i-1} and t_{i+1}; when they are (nearly) opposite, mu of edge i
// at v is (nearly) zero and e_1 drops out of its alpha = 1 equation. Nearly-opposite free
// directions are snapped to exactly opposite, so that mu = 0 holds exactly (g1_scalars.cpp)
// instead of a tiny mu that would need points of size 1/mu. Sets tg.muZero, tg.isX, tg.xCount.
void snapOppositeCrossTangents(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                               const std::vector<uint8_t>& creases, double tolerance,
                               std::vector<glm::dvec3>& dir, Tangents& tg) {
    tg.muZero.assign(2 * layout.edgeCount, 0);
    tg.isX.assign(layout.vertexCount, 0);
    const double cosTol = std::cos(tolerance);
    auto isG1 = [&](uint32_t h) { return topo.twin[h] != kNoHalfedge && !creases[h]; };
    VertexFan fan;
    std::vector<uint32_t> slots;
    std::vector<uint8_t> snapped;
    struct SnapCandidate {
        double negCos;
        uint32_t farVertex;
        size_t fanIndex;  ///< the edge between the two directions to snap
    };
    std::vector<SnapCandidate> candidates;
    for (uint32_t v = 0; v < layout.vertexCount; ++v) {
        walkFan(mesh, topo, v, fan);
        fanSlots(layout, fan, slots);
        const std::vector<uint32_t>& halfedges = fan.halfedges;
        const bool closed = fan.closed;
        if (slots.empty()) continue;
        const size_t k = slots.size();
        snapped.assign(k, 0);
        const size_t firstSnap = tg.snaps.size();
        glm::dvec3 before[4];
        if (closed && k == 4)
            for (size_t i = 0; i < 4; ++i) before[i] = dir[slots[i]];
        int zeroCount = 0;
        // Candidates, most nearly opposite first (ties: by the far vertex), so that where
        // snaps share a direction (valence 5 and up) the result does not depend on where the
        // fan walk starts, i.e. on the order of the triangles.
        candidates.clear();
        for (size_t i = 0; i < k; ++i) {
            if (!closed && (i == 0 || i + 1 == k)) continue;  // boundary edges: no G1 condition
            if (!isG1(halfedges[i])) continue;
            const double c = -glm::dot(dir[slots[(i + k - 1) % k]], dir[slots[(i + 1) % k]]);
            if (c >= cosTol) candidates.push_back({-c, halfedgeTarget(mesh, halfedges[i]), i});
        }
        std::sort(candidates.begin(), candidates.end(), [](const SnapCandidate& x, const SnapCandidate& y) {
            return x.negCos != y.negCos ? x.negCos < y.negCos : x.farVertex < y.farVertex;
        });
        for (const SnapCandidate& candidate : candidates) {
            const size_t i = candidate.fanIndex;
            const size_t im = (i + k - 1) % k, ip = (i + 1) % k;
            glm::dvec3& dm = dir[slots[im]];
            glm::dvec3& dp = dir[slots[ip]];
            const double c = -glm::dot(dm, dp);
            if (c < cosTol) continue;
            // at a valence-3 vertex the two cross tangents bound the third corner: opposite
            // ones would make it flat (a degenerate patch corner whose normal flips; helmet.off)
            if (closed && k == 3) continue;
            // a neighbour that is a boundary or crease edge has a fixed direction
            const bool freeM = (closed || im != 0) && isG1(halfedges[im]) && !snapped[im];
            const bool freeP = (closed || ip + 1 != k) && isG1(halfedges[ip]) && !snapped[ip];
            // Never rotate a direction by more than a quarter of an adjacent corner angle: that
            // would fold thin corners (fans of valence 64).
            auto cornerAngle = [&](size_t a, size_t b) {
                return std::acos(std::clamp(glm::dot(dir[slots[a]], dir[slots[b]]), -1.0, 1.0));
            };
            auto room = [&](size_t j) {
                double r = HUGE_VAL;
                if (closed || j > 0) r = std::min(r, cornerAngle((j + k - 1) % k, j));
                if (closed || j + 1 < k) r = std::min(r, cornerAngle(j, (j + 1) % k));
                return 0.25 * r;
            };
            const double deviation = std::acos(std::clamp(c, -1.0, 1.0));
            uint32_t mode = 3;
            if (freeM && freeP) {
                if (0.5 * deviation > std::min(room(im), room(ip))) continue;
                const glm::dvec3 t = glm::normalize(dm - dp);
                dm = t, dp = -t;
                mode = 0;
            } else if (freeM) {
                if (deviation > room(im)) continue;
                dm = -dp;
                mode = 1;
            } else if (freeP) {
                if (deviation > room(ip)) continue;
                dp = -dm;
                mode = 2;
            } else if (c < 1.0 - 1e-15) {
                continue;  // both fixed and not collinear to rounding: leave mu as computed
            }
            tg.snaps.push_back({slots[im], slots[ip], mode});
            snapped[im] = snapped[ip] = 1;
            tg.muZero[slots[i]] = 1;
            ++zeroCount;
        }
        if (closed && k == 4 && zeroCount == 4) {
            tg.isX[v] = 1;
            ++tg.xCount;
        } else if (closed && k == 4 && zeroCount > 0) {
            // Half an X: one pair of cross tangents snapped opposite makes the product of the
            // four lambdas 1, so the vertex's twist system is singular like an X vertex's, but
            // without the X compatibility treatment (the G1 equations were inconsistent on a
            // fuzzed grid). All four or none: undone.
            for (size_t i = 0; i < 4; ++i) {
                dir[slots[i]] = before[i];
                tg.muZero[slots[i]] = 0;
            }
            tg.snaps.resize(firstSnap);
        }
    }
}

} // namespace

Tangents computeTangents(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                         const std::vector<glm::dvec3>& cornerNormals,
                         const std::vector<glm::dvec3>& referenceNormals,
                         const std::vector<uint8_t>& creases, const G1Options& options) {
    Tangents tg;
    std::vector<glm::dvec3> dir = tangentDirections(mesh, topo, layout, cornerNormals);
    tg.spreadFans = spreadDegenerateFans(mesh, topo, layout, cornerNormals, dir);
    snapOppositeCrossTangents(mesh, topo, layout, creases, options.xVertexTolerance, dir, tg);

    // the lengths: the Arc rule, times the Fitted factor on interior non-crease edges
    const FittedLengths fitted(mesh, topo, creases, cornerNormals, referenceNormals);
    tg.atEnd.resize(2 * layout.edgeCount);
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        const uint32_t h = layout.canonical[e];
        const uint32_t va = halfedgeOrigin(mesh, h), vb = halfedgeTarget(mesh, h);
        const glm::dvec3 a = mesh.positions[va], b = mesh.positions[vb];
        double ka = 1.0, kb = 1.0;
        if (!referenceNormals.empty() && topo.twin[h] != kNoHalfedge && !creases[h]) {
            ka = fitted.factor(va, b - a, cornerNormals[h], referenceNormals[h]);
            kb = fitted.factor(vb, a - b, cornerNormals[MeshTopology::next(h)],
                               referenceNormals[MeshTopology::next(h)]);
        }
        tg.atEnd[2 * e] = ka * tangentLength(b - a, dir[2 * e]) * dir[2 * e];
        tg.atEnd[2 * e + 1] = kb * tangentLength(a - b, dir[2 * e + 1]) * dir[2 * e + 1];
    }
    return tg;
}

} // namespace quintess::g1
