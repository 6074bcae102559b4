// quintess — shared edges and corners in the tessellation evaluation stages: a vertex on a patch
// edge or corner gets the same position and normal, bit for bit, from every patch that has it.
// Include in a tessellation evaluation stage after quintess_buffers.glsl, quintess_eval.glsl and
// quintess_tess.glsl; evaluate the patch at qtSharedPoint's uv (for its derivatives) and, at
// edges and corners, take its position and normal instead of the patch's own, which differ from
// them by rounding only.
//
// Why: the tessellator's coordinates along a shared edge are not bit-symmetric (1 - j/n in float
// is not i/n), and the two patches evaluate the edge from their own control points in opposite
// directions, so their float results differ by ulps: cracks and unwelded vertices. Here:
//  * the control stage gives every edge an odd integer level n (qtOddLevel), which under
//    fractional_odd_spacing divides the edge into n equal segments (the count is unchanged);
//  * an edge vertex's step index i is recovered from its coordinate, counted from the edge's end
//    of lower control index (both patches store the end points once: the same indices), and the
//    position is the edge's own boundary curve (the quintic's 6 boundary points, which Gregory
//    triangles share; a BB patch's matching boundary row) at t = i / n in that direction;
//  * the normal is evaluated on one canonical side: the patch of lower index across a smooth
//    edge (edge table, quintess_shared.h), each patch's own at a crease or without a neighbour;
//  * a corner's position is its control point; its normal is that of the patch of lowest index
//    around the vertex within its smooth sector (walked through the edge table; creases bound
//    the sectors, so each sector keeps its own normal).
// Both sides run the same code on the same inputs, so they round the same way.
#ifndef QUINTESS_EDGES_GLSL
#define QUINTESS_EDGES_GLSL

#define QUINTESS_POINT_INTERIOR 0u
#define QUINTESS_POINT_EDGE 1u
#define QUINTESS_POINT_CORNER 2u
// Patches visited around a corner in each direction (valences above this keep own normals).
#define QUINTESS_MAX_RING 32

struct QtSharedPoint {
    uint kind;     // QUINTESS_POINT_*
    vec2 uv;       // where this patch is evaluated: edges at step i / n exactly, not the
                   // tessellator's coordinate (lavapipe's is fixed point, ~1e-5 off)
    vec3 position; // edges and corners: the shared position
    vec3 normal;   // edges and corners: the shared normal
    // Edges and corners: the patch whose evaluation gave the normal, where (ownerUV), and its
    // derivatives there (what displacement evaluates from, quintess_displace.glsl).
    uint owner;
    vec2 ownerUV;
    vec3 ownerDu, ownerDv;
    // Where the point lies in the whole patch, in gl_TessCoord's layout (qtPatchCoord): the
    // tessellator's coordinate when patches are not split.
    vec3 patchCoord;
};

// First index of the edge table in the control-index buffer, or QUINTESS_EDGE_NONE without one.
uint qtEdgeTableBase() {
    uint len = uint(qtControlIndices.length());
    if (len < 2u || qtControlIndices[len - 2u] != QUINTESS_EDGE_TABLE_MAGIC) return QUINTESS_EDGE_NONE;
    return qtControlIndices[len - 1u];
}

uint qtEdgeEntry(uint base, uint patchIndex, uint edge) {
    return base == QUINTESS_EDGE_NONE ? QUINTESS_EDGE_NONE : qtControlIndices[base + 4u * patchIndex + edge];
}

// Local control point of the m-th point of edge e's boundary curve, in the edge's direction
// (corner e to corner e + 1; patch_table.h PatchEdge). Quads: corners (0,0) (1,0) (1,1) (0,1),
// the boundary row or column of BB(0) = (0,1,0,0) / BB(1) = (0,0,1,0), ends at m = 1 and 2.
uint qtEdgePoint(uint patchType, uint e, uint m) {
    if (patchType == QUINTESS_PATCH_BB_SURFACE) return e == 0u ? 4u + m : e == 1u ? 2u + 4u * m : e == 2u ? 11u - m : 13u - 4u * m;
    uint j = e == 0u ? m : e == 1u ? 5u - m : 0u;
    uint k = e == 0u ? 0u : e == 1u ? m : 5u - m;
    return k * (13u - k) / 2u + j;
}

uint qtGlobalPoint(uint patchType, uint patchIndex, uint local) {
    return qtControlIndices[patchIndex * qtPointsPerPatch(patchType) + local];
}

// Whether edge e runs from its higher end (control index) to its lower one: then the canonical
// direction is the reverse of the patch's.
bool qtEdgeReversed(uint patchType, uint patchIndex, uint e) {
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    uint a = qtGlobalPoint(patchType, patchIndex, qtEdgePoint(patchType, e, quad ? 1u : 0u));
    uint b = qtGlobalPoint(patchType, patchIndex, qtEdgePoint(patchType, e, quad ? 2u : 5u));
    return a > b;
}

// (u, v) of the point at s along edge e (from corner e), and of corner c.
vec2 qtEdgeUV(uint patchType, uint e, float s) {
    if (patchType == QUINTESS_PATCH_BB_SURFACE)
        return e == 0u ? vec2(s, 0.0) : e == 1u ? vec2(1.0, s) : e == 2u ? vec2(1.0 - s, 1.0) : vec2(0.0, 1.0 - s);
    return e == 0u ? vec2(s, 0.0) : e == 1u ? vec2(1.0 - s, s) : vec2(0.0, 1.0 - s);
}

vec2 qtCornerUV(uint patchType, uint c) {
    return c == 0u ? vec2(0.0) : c == 1u ? vec2(1.0, 0.0) : patchType == QUINTESS_PATCH_BB_SURFACE && c == 2u ? vec2(1.0) : vec2(0.0, 1.0);
}

// Edge e's boundary curve at t from its lower end (reversed: the patch's direction reversed).
vec3 qtEdgeCurve(uint patchType, uint patchIndex, uint e, bool reversed, float t) {
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    uint last = quad ? 3u : 5u;
    vec4 p[6];
    for (uint m = 0u; m <= last; ++m)
        p[m] = qtControlPoints[qtGlobalPoint(patchType, patchIndex, qtEdgePoint(patchType, e, reversed ? last - m : m))];
    vec4 h;
    if (quad) {
        vec4 b, b1, b2;
        qtBBBasis(t, b, b1, b2);
        h = b.x * p[0] + b.y * p[1] + b.z * p[2] + b.w * p[3];
    } else {
        float s = 1.0 - t;
        float s2 = s * s, t2 = t * t;
        h = (s2 * s2 * s) * p[0] + (5.0 * s2 * s2 * t) * p[1] + (10.0 * s2 * s * t2) * p[2] +
            (10.0 * s2 * t2 * t) * p[3] + (5.0 * s * t2 * t2) * p[4] + (t2 * t2 * t) * p[5];
    }
    return h.xyz / h.w;
}

// The patch and corner of lowest index around corner c of patchIndex, within its smooth sector:
// across the edge leaving the corner (e = c) the neighbour's corner is f + 1, across the edge
// arriving (e = c - 1) it is f, for the neighbour's edge f.
uvec2 qtCornerOwner(uint patchType, uint base, uint patchIndex, uint c) {
    uint corners = patchType == QUINTESS_PATCH_BB_SURFACE ? 4u : 3u;
    uvec2 best = uvec2(patchIndex, c);
    for (uint dir = 0u; dir < 2u; ++dir) {
        uvec2 at = uvec2(patchIndex, c);
        for (int i = 0; i < QUINTESS_MAX_RING; ++i) {
            uint entry = qtEdgeEntry(base, at.x, dir == 0u ? at.y : (at.y + corners - 1u) % corners);
            if (entry == QUINTESS_EDGE_NONE || (entry & QUINTESS_EDGE_CREASE) != 0u) break;
            uint f = entry & 3u;
            at = uvec2(entry >> QUINTESS_EDGE_PATCH_SHIFT, dir == 0u ? (f + 1u) % corners : f);
            if (at == uvec2(patchIndex, c)) return best; // the whole ring: no need to walk back
            if (at.x < best.x || (at.x == best.x && at.y < best.y)) best = at;
        }
    }
    return best;
}

// Where tessCoord (gl_TessCoord) lies: corner, edge (index, coordinate from corner e) or interior.
// Boundary coordinates are exact (0 or 1 across the edge), but a triangle's third coordinate
// may be 1 - u - v rounded, so u + v >= 1 also counts as on edge 1.
uvec2 qtClassify(uint patchType, vec3 c, out float along) {
    along = 0.0;
    if (patchType == QUINTESS_PATCH_BB_SURFACE) {
        bool u0 = c.x <= 0.0, u1 = c.x >= 1.0, v0 = c.y <= 0.0, v1 = c.y >= 1.0;
        if ((u0 || u1) && (v0 || v1)) return uvec2(QUINTESS_POINT_CORNER, v0 ? (u0 ? 0u : 1u) : (u0 ? 3u : 2u));
        along = v0 ? c.x : u1 ? c.y : v1 ? 1.0 - c.x : 1.0 - c.y;
        return u0 || u1 || v0 || v1 ? uvec2(QUINTESS_POINT_EDGE, v0 ? 0u : u1 ? 1u : v1 ? 2u : 3u) : uvec2(QUINTESS_POINT_INTERIOR, 0u);
    }
    bool u0 = c.x <= 0.0, v0 = c.y <= 0.0, w0 = c.z <= 0.0 || c.x + c.y >= 1.0;
    if (u0 && v0) return uvec2(QUINTESS_POINT_CORNER, 0u);
    if (v0 && w0) return uvec2(QUINTESS_POINT_CORNER, 1u);
    if (w0 && u0) return uvec2(QUINTESS_POINT_CORNER, 2u);
    along = v0 ? c.x : w0 ? c.y : 1.0 - c.y;
    return u0 || v0 || w0 ? uvec2(QUINTESS_POINT_EDGE, v0 ? 0u : w0 ? 1u : 2u) : uvec2(QUINTESS_POINT_INTERIOR, 0u);
}

// The outer level that spaces local edge e (quintess_tess.glsl's convention).
float qtEdgeOuterLevel(uint patchType, uint e) {
    return gl_TessLevelOuter[patchType == QUINTESS_PATCH_BB_SURFACE ? (e + 1u) % 4u : (e + 1u) % 3u];
}

// An interior point at uv (the patch's own evaluation).
QtSharedPoint qtInteriorPoint(uint patchIndex, vec2 uv, vec3 patchCoord) {
    QtSharedPoint r;
    r.kind = QUINTESS_POINT_INTERIOR;
    r.uv = uv;
    r.patchCoord = patchCoord;
    r.position = r.normal = r.ownerDu = r.ownerDv = vec3(0.0);
    r.owner = patchIndex;
    r.ownerUV = uv;
    return r;
}

// One evaluation for every side, on the owner's data: the same operations on the same inputs.
void qtOwnerNormal(uint patchType, uint owner, vec2 ownerUV, inout QtSharedPoint r) {
    vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
    qtFetchPatch(patchType, owner, cp);
    QtSample o = qtEvaluate(patchType, cp, ownerUV.x, ownerUV.y);
    r.normal = o.normal;
    r.owner = owner;
    r.ownerUV = ownerUV;
    r.ownerDu = o.du;
    r.ownerDv = o.dv;
}

// The point at step i of n along patch edge e (from corner e): its position from the edge's
// boundary curve in the canonical direction, its normal from the edge's owner.
QtSharedPoint qtSharedEdgePoint(uint patchType, uint patchIndex, uint e, uint i, uint n) {
    bool reversed = qtEdgeReversed(patchType, patchIndex, e);
    uint k = reversed ? n - i : i; // steps from the lower end
    QtSharedPoint r = qtInteriorPoint(patchIndex, qtEdgeUV(patchType, e, float(i) / float(n)), vec3(0.0));
    r.kind = QUINTESS_POINT_EDGE;
    r.position = qtEdgeCurve(patchType, patchIndex, e, reversed, float(k) / float(n));
    uint entry = qtEdgeEntry(qtEdgeTableBase(), patchIndex, e);
    uint owner = patchIndex;
    uint ownerEdge = e;
    if (entry != QUINTESS_EDGE_NONE && (entry & QUINTESS_EDGE_CREASE) == 0u && (entry >> QUINTESS_EDGE_PATCH_SHIFT) < patchIndex) {
        owner = entry >> QUINTESS_EDGE_PATCH_SHIFT;
        ownerEdge = entry & 3u;
    }
    uint ownerStep = qtEdgeReversed(patchType, owner, ownerEdge) ? n - k : k;
    qtOwnerNormal(patchType, owner, qtEdgeUV(patchType, ownerEdge, float(ownerStep) / float(n)), r);
    return r;
}

// Corner c of the patch: its control point, the normal of its sector's owner.
QtSharedPoint qtSharedCornerPoint(uint patchType, uint patchIndex, uint c) {
    uint corners[4] = uint[4](0u, 5u, 20u, 0u);
    uint quadCorners[4] = uint[4](5u, 6u, 10u, 9u);
    vec4 h = qtControlPoints[qtGlobalPoint(patchType, patchIndex, patchType == QUINTESS_PATCH_BB_SURFACE ? quadCorners[c] : corners[c])];
    QtSharedPoint r = qtInteriorPoint(patchIndex, qtCornerUV(patchType, c), vec3(0.0));
    r.kind = QUINTESS_POINT_CORNER;
    r.position = h.xyz / h.w;
    uvec2 o = qtCornerOwner(patchType, qtEdgeTableBase(), patchIndex, c);
    qtOwnerNormal(patchType, o.x, qtCornerUV(patchType, o.y), r);
    return r;
}

QtSharedPoint qtSharedPoint(uint patchType, uint patchIndex, vec2 uv, vec3 tessCoord) {
    QtSharedPoint r = qtInteriorPoint(patchIndex, uv, tessCoord);
    float along;
    uvec2 where = qtClassify(patchType, tessCoord, along);
    if (patchType == QUINTESS_PATCH_BB_CURVE) {
        // Segments share only their end points (P1 at t = 0, P2 at t = 1).
        if (tessCoord.x > 0.0 && tessCoord.x < 1.0) return r;
        vec4 h = qtControlPoints[qtGlobalPoint(patchType, patchIndex, tessCoord.x <= 0.0 ? 1u : 2u)];
        r.kind = QUINTESS_POINT_CORNER;
        r.position = h.xyz / h.w;
        return r;
    }
    if (where.x == QUINTESS_POINT_INTERIOR) return r;
    if (where.x == QUINTESS_POINT_CORNER) {
        QtSharedPoint c = qtSharedCornerPoint(patchType, patchIndex, where.y);
        c.patchCoord = tessCoord;
        return c;
    }
    uint e = where.y;
    float level = qtEdgeOuterLevel(patchType, e);
    // Not an odd integer (a caller's own control stage): the spacing is not uniform and the
    // step cannot be recovered, so the vertex stays the patch's own.
    if (level != qtOddLevel(level)) return r;
    uint n = uint(level);
    QtSharedPoint s = qtSharedEdgePoint(patchType, patchIndex, e, uint(clamp(round(along * level), 0.0, level)), n);
    s.patchCoord = tessCoord;
    return s;
}

// The patch coordinate (gl_TessCoord's layout: triangles (u, v, 1 - u - v), quads (u, v, 0),
// curves (t, 0, 0)) of a sub-patch point, exact at patch corners and edges (0 or 1 across the
// edge), as tessellateToMesh's topological sharing reads it.
vec3 qtPatchCoord(uint patchType, vec2 uv, uint kind, uint e) {
    if (patchType != QUINTESS_PATCH_QUINTIC_TRIANGLE && patchType != QUINTESS_PATCH_GREGORY_TRIANGLE) return vec3(uv, 0.0);
    if (kind == QUINTESS_POINT_EDGE && e == 1u) return vec3(uv, 0.0);
    if (kind == QUINTESS_POINT_EDGE && e == 2u) return vec3(0.0, uv.y, 1.0 - uv.y);
    if (kind == QUINTESS_POINT_EDGE && e == 0u) return vec3(uv.x, 0.0, 1.0 - uv.x);
    return vec3(uv, 1.0 - uv.x - uv.y);
}

// A lattice point of the split patch (qtTessSplit): a patch corner, a point on a patch edge
// (at step p of K along it, the same from every sub-patch and from the neighbour's), or an
// interior point at p / K.
QtSharedPoint qtLatticePoint(uint patchType, uint patchIndex, ivec2 p) {
    int k = int(qtTessSplit());
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    if (patchType == QUINTESS_PATCH_BB_CURVE) {
        if (p.x > 0 && p.x < k) return qtInteriorPoint(patchIndex, vec2(float(p.x) / float(k), 0.0), vec3(float(p.x) / float(k), 0.0, 0.0));
        QtSharedPoint r = qtInteriorPoint(patchIndex, vec2(p.x == 0 ? 0.0 : 1.0, 0.0), vec3(p.x == 0 ? 0.0 : 1.0, 0.0, 0.0));
        vec4 h = qtControlPoints[qtGlobalPoint(patchType, patchIndex, p.x == 0 ? 1u : 2u)];
        r.kind = QUINTESS_POINT_CORNER;
        r.position = h.xyz / h.w;
        return r;
    }
    int e = qtLatticeEdge(patchType, p, 0);
    if (e < 0) {
        vec2 uv = vec2(p) / float(k);
        return qtInteriorPoint(patchIndex, uv, qtPatchCoord(patchType, uv, QUINTESS_POINT_INTERIOR, 0u));
    }
    int step = qtLatticeStep(patchType, e, p);
    if (step == k || step == 0) {
        // On two edges: the corner that ends edge e (step K) or starts it (step 0).
        uint c = step == 0 ? uint(e) : (uint(e) + 1u) % (quad ? 4u : 3u);
        QtSharedPoint r = qtSharedCornerPoint(patchType, patchIndex, c);
        r.patchCoord = qtPatchCoord(patchType, r.uv, QUINTESS_POINT_CORNER, c);
        return r;
    }
    QtSharedPoint r = qtSharedEdgePoint(patchType, patchIndex, uint(e), uint(step), uint(k));
    r.patchCoord = qtPatchCoord(patchType, r.uv, QUINTESS_POINT_EDGE, uint(e));
    return r;
}

// The shared point of sub-patch `sub` at tessCoord (gl_TessCoord), or of the whole patch when
// patches are not split (qtSharedPoint). A sub-patch maps its coordinate onto the patch's
// lattice (qtSubPatchOf): its corners are lattice points; a point on one of its edges lies
// either on a patch edge (step i of its segment j: step j l + i of K l along the patch edge) or
// on an interior sub-edge shared with another sub-patch, where both compute (u, v) from the
// same integers; other points are the patch's own.
QtSharedPoint qtSharedSubPoint(uint patchType, uint patchIndex, uint sub, vec3 tessCoord, vec2 uv) {
    uint k = qtTessSplit();
    if (k == 1u) return qtSharedPoint(patchType, patchIndex, uv, tessCoord);
    QtSubPatch s = qtSubPatchOf(patchType, sub);
    if (patchType == QUINTESS_PATCH_BB_CURVE) {
        if (tessCoord.x <= 0.0 || tessCoord.x >= 1.0) return qtLatticePoint(patchType, patchIndex, s.origin + (tessCoord.x <= 0.0 ? ivec2(0) : s.du));
        float t = (float(s.origin.x) + tessCoord.x) / float(k);
        return qtInteriorPoint(patchIndex, vec2(t, 0.0), vec3(t, 0.0, 0.0));
    }
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    float along;
    uvec2 where = qtClassify(patchType, tessCoord, along);
    if (where.x == QUINTESS_POINT_CORNER) return qtLatticePoint(patchType, patchIndex, qtSubCorner(patchType, s, where.y));
    if (where.x == QUINTESS_POINT_INTERIOR) {
        vec2 p = (vec2(s.origin) + tessCoord.x * vec2(s.du) + tessCoord.y * vec2(s.dv)) / float(k);
        return qtInteriorPoint(patchIndex, p, qtPatchCoord(patchType, p, QUINTESS_POINT_INTERIOR, 0u));
    }
    uint f = where.y;
    float level = qtEdgeOuterLevel(patchType, f);
    uint l = uint(level);
    uint i = uint(clamp(round(along * level), 0.0, level));
    ivec2 a = qtSubCorner(patchType, s, f), b = qtSubCorner(patchType, s, (f + 1u) % (quad ? 4u : 3u));
    int e = qtLatticeSegmentEdge(patchType, a, b);
    if (e >= 0) {
        int from = qtLatticeStep(patchType, e, a), to = qtLatticeStep(patchType, e, b);
        uint step = to > from ? uint(from) * l + i : uint(from) * l - i;
        QtSharedPoint r = qtSharedEdgePoint(patchType, patchIndex, uint(e), step, k * l);
        r.patchCoord = qtPatchCoord(patchType, r.uv, QUINTESS_POINT_EDGE, uint(e));
        return r;
    }
    // (a (l - i) + b i) / (K l): symmetric in the two ends, so both sub-patches get the same bits.
    ivec2 num = a * int(l - i) + b * int(i);
    vec2 p = vec2(num) / float(k * l);
    return qtInteriorPoint(patchIndex, p, qtPatchCoord(patchType, p, QUINTESS_POINT_INTERIOR, 0u));
}

#endif // QUINTESS_EDGES_GLSL
