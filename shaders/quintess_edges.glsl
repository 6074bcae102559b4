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

QtSharedPoint qtSharedPoint(uint patchType, uint patchIndex, vec2 uv, vec3 tessCoord) {
    QtSharedPoint r;
    r.kind = QUINTESS_POINT_INTERIOR;
    r.uv = uv;
    r.position = r.normal = r.ownerDu = r.ownerDv = vec3(0.0);
    r.owner = patchIndex;
    r.ownerUV = uv;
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
    uint base = qtEdgeTableBase();
    uint owner;
    vec2 ownerUV;
    if (where.x == QUINTESS_POINT_EDGE) {
        uint e = where.y;
        float level = qtEdgeOuterLevel(patchType, e);
        // Not an odd integer (a caller's own control stage): the spacing is not uniform and
        // the step cannot be recovered, so the vertex stays the patch's own.
        if (level != qtOddLevel(level)) return r;
        uint n = uint(level);
        uint i = uint(clamp(round(along * level), 0.0, level));
        bool reversed = qtEdgeReversed(patchType, patchIndex, e);
        uint k = reversed ? n - i : i; // steps from the lower end
        r.kind = QUINTESS_POINT_EDGE;
        r.uv = qtEdgeUV(patchType, e, float(i) / float(n));
        r.position = qtEdgeCurve(patchType, patchIndex, e, reversed, float(k) / float(n));
        uint entry = qtEdgeEntry(base, patchIndex, e);
        owner = patchIndex;
        uint ownerEdge = e;
        if (entry != QUINTESS_EDGE_NONE && (entry & QUINTESS_EDGE_CREASE) == 0u && (entry >> QUINTESS_EDGE_PATCH_SHIFT) < patchIndex) {
            owner = entry >> QUINTESS_EDGE_PATCH_SHIFT;
            ownerEdge = entry & 3u;
        }
        uint ownerStep = qtEdgeReversed(patchType, owner, ownerEdge) ? n - k : k;
        ownerUV = qtEdgeUV(patchType, ownerEdge, float(ownerStep) / float(n));
    } else {
        uint c = where.y;
        uint corners[4] = uint[4](0u, 5u, 20u, 0u);
        uint quadCorners[4] = uint[4](5u, 6u, 10u, 9u);
        vec4 h = qtControlPoints[qtGlobalPoint(patchType, patchIndex, patchType == QUINTESS_PATCH_BB_SURFACE ? quadCorners[c] : corners[c])];
        r.kind = QUINTESS_POINT_CORNER;
        r.uv = qtCornerUV(patchType, c);
        r.position = h.xyz / h.w;
        uvec2 o = qtCornerOwner(patchType, base, patchIndex, c);
        owner = o.x;
        ownerUV = qtCornerUV(patchType, o.y);
    }
    // One evaluation for every side, on the owner's data: the same operations on the same inputs.
    vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
    qtFetchPatch(patchType, owner, cp);
    QtSample o = qtEvaluate(patchType, cp, ownerUV.x, ownerUV.y);
    r.normal = o.normal;
    r.owner = owner;
    r.ownerUV = ownerUV;
    r.ownerDu = o.du;
    r.ownerDv = o.dv;
    return r;
}

#endif // QUINTESS_EDGES_GLSL
