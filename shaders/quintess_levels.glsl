// quintess — the tessellation levels of the control stages (tess.tesc, render_patch.tesc): from a
// patch's boundary control points (world space), uniform or adaptive (quintess_tess.glsl), and
// for a sub-patch when patches are split past level 64 (qtTessSplit).
// Include in a tessellation control stage after quintess_tess.glsl.
#ifndef QUINTESS_LEVELS_GLSL
#define QUINTESS_LEVELS_GLSL

// Quintic b_ijk with i = 5 - j - k (patch_table.h order).
vec4 qtLevelQ(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], int j, int k) { return cp[k * (13 - k) / 2 + j]; }

// Unrounded level of every patch edge, in PatchEdge order (triangles v = 0, u + v = 1, u = 0;
// quads v = 0, u = 1, v = 1, u = 0; curves: x). Gregory triangles have the quintic's boundary
// curves (points 0..20 in the same order). A BB patch's boundary curve v = 0 is row 1 of its 4x4
// points (BB(0) = (0,1,0,0)), v = 1 is row 2, u = 0 column 1, u = 1 column 2: exactly the points
// the neighbour's matching boundary uses.
vec4 qtPatchEdgeLevels(uint patchType, vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH]) {
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE || patchType == QUINTESS_PATCH_GREGORY_TRIANGLE) {
        float e0 = qtEdgeLevel6(qtLevelQ(cp, 0, 0), qtLevelQ(cp, 1, 0), qtLevelQ(cp, 2, 0), qtLevelQ(cp, 3, 0),
                                qtLevelQ(cp, 4, 0), qtLevelQ(cp, 5, 0));
        float e1 = qtEdgeLevel6(qtLevelQ(cp, 5, 0), qtLevelQ(cp, 4, 1), qtLevelQ(cp, 3, 2), qtLevelQ(cp, 2, 3),
                                qtLevelQ(cp, 1, 4), qtLevelQ(cp, 0, 5));
        float e2 = qtEdgeLevel6(qtLevelQ(cp, 0, 5), qtLevelQ(cp, 0, 4), qtLevelQ(cp, 0, 3), qtLevelQ(cp, 0, 2),
                                qtLevelQ(cp, 0, 1), qtLevelQ(cp, 0, 0));
        return vec4(e0, e1, e2, 0.0);
    }
    if (patchType == QUINTESS_PATCH_BB_SURFACE)
        return vec4(qtEdgeLevel4(cp[4], cp[5], cp[6], cp[7]), qtEdgeLevel4(cp[2], cp[6], cp[10], cp[14]),
                    qtEdgeLevel4(cp[8], cp[9], cp[10], cp[11]), qtEdgeLevel4(cp[1], cp[5], cp[9], cp[13]));
    return vec4(qtEdgeLevel4(cp[0], cp[1], cp[2], cp[3]), 0.0, 0.0, 0.0);
}

// The odd level of one of K segments of an edge of unrounded level `level` (both patches of
// the edge compute the same: the same level, the same K).
float qtSegmentLevel(float level) {
    uint k = qtTessSplit();
    return qtOddLevel(k == 1u ? level : level / float(k));
}

// Writes gl_TessLevelOuter / Inner of sub-patch `sub` from the patch's edge levels `e`
// (qtPatchEdgeLevels). Outer[(f + 1) % n] spaces local edge f (quintess_tess.glsl). A sub-edge
// on patch edge e gets that edge's segment level; an interior one the level of the patch's
// finest edge (triangles) or of the finer of the two edges it runs beside (quads), the same
// from both sub-patches that share it.
void qtWriteLevels(uint patchType, uint sub, vec4 e) {
    if (patchType == QUINTESS_PATCH_BB_CURVE) {
        gl_TessLevelOuter[0] = 1.0;
        uint k = qtTessSplit();
        gl_TessLevelOuter[1] = k == 1u ? e.x : max(1.0, e.x / float(k));
        return;
    }
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    uint n = quad ? 4u : 3u;
    vec4 interior = quad ? vec4(max(e.x, e.z), max(e.y, e.w), max(e.x, e.z), max(e.y, e.w))
                         : vec4(max(e.x, max(e.y, e.z)));
    QtSubPatch s = qtSubPatchOf(patchType, sub);
    for (uint f = 0u; f < n; ++f) {
        int edge = qtTessSplit() == 1u ? int(f)
                                       : qtLatticeSegmentEdge(patchType, qtSubCorner(patchType, s, f),
                                                              qtSubCorner(patchType, s, (f + 1u) % n));
        // Quads: local edges 0 and 2 run along u, 1 and 3 along v, in every sub-patch.
        gl_TessLevelOuter[(f + 1u) % n] = qtSegmentLevel(edge >= 0 ? e[edge] : interior[f]);
    }
    if (quad) {
        const vec2 inner = qtQuadInnerLevels(gl_TessLevelOuter[0], gl_TessLevelOuter[1], gl_TessLevelOuter[2], gl_TessLevelOuter[3]);
        gl_TessLevelInner[0] = inner.x;
        gl_TessLevelInner[1] = inner.y;
    } else {
        gl_TessLevelInner[0] = qtSegmentLevel(interior.x);
    }
}

#endif // QUINTESS_LEVELS_GLSL
