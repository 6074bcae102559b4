// quintess — tessellation-stage helpers shared by tess.tesc and the three tess_*.tese stages.
// Composable: a renderer's own stages may include this after quintess_shared.h and
// quintess_buffers.glsl, with GpuTessParams as push constants named `qtParams`.
//
// Parameter convention (where Vulkan's differs, this is where it bites):
//  * Triangles: our (u, v) = (gl_TessCoord.x, gl_TessCoord.y), w = gl_TessCoord.z = 1-u-v.
//    Vulkan: gl_TessLevelOuter[0] spaces the edge gl_TessCoord.x = 0, [1] the edge y = 0,
//    [2] the edge z = 0. Our edges (patch_table.h PatchEdge): edge 0 is v = 0, edge 1 is
//    u + v = 1, edge 2 is u = 0. So outer[0] <- our edge 2, outer[1] <- edge 0, outer[2] <- edge 1.
//  * Quads (BB surfaces): our (u, v) = gl_TessCoord.xy; outer[0] spaces u = 0, outer[1] v = 0,
//    outer[2] u = 1, outer[3] v = 1; inner[0] the u direction, inner[1] the v direction.
//  * Isolines (BB curves): t = gl_TessCoord.x; outer[0] = 1 line, outer[1] = segments.
// The tests check these by giving every edge a different level and counting vertices.
#ifndef QUINTESS_TESS_GLSL
#define QUINTESS_TESS_GLSL

// GpuTessParams::viewport.w: the displacement bound B in world units (0: none; quintess_displace.glsl,
// GpuDisplacementHeader::bound): culling then keeps patches within B of the frustum, and
// adaptive levels count up to 2B more per edge.
#define QUINTESS_TESS_DISPLACEMENT_BOUND qtParams.viewport.w

vec4 qtClip(vec3 p) {
    vec4 p1 = vec4(p, 1.0);
    return vec4(dot(qtParams.viewProjRow0, p1), dot(qtParams.viewProjRow1, p1),
                dot(qtParams.viewProjRow2, p1), dot(qtParams.viewProjRow3, p1));
}

// QUINTESS_TESS_FLAG_FRUSTUM in GpuTessParams::viewport.z: the control stage culls patches outside the view frustum.
// Bits of the clip planes (x, y in [-w, w], z in [0, w]) a homogeneous control point lies
// outside of. Clip coordinates are linear in the homogeneous point and the weights are
// positive, so when every control point lies outside one plane the whole patch does (convex
// hull property): a culled patch is never visible.
uint qtOutsideClipPlanes(vec4 h) {
    vec4 c = vec4(dot(qtParams.viewProjRow0, h), dot(qtParams.viewProjRow1, h), dot(qtParams.viewProjRow2, h),
                  dot(qtParams.viewProjRow3, h));
    float bound = QUINTESS_TESS_DISPLACEMENT_BOUND;
    if (bound > 0.0) {
        // A point within B of p has clip coordinates within r_i = B |row_i.xyz| of p's: outside
        // a plane only when all of them are.
        c /= h.w;
        vec4 r = bound * vec4(length(qtParams.viewProjRow0.xyz), length(qtParams.viewProjRow1.xyz),
                              length(qtParams.viewProjRow2.xyz), length(qtParams.viewProjRow3.xyz));
        return (c.x + c.w + r.x + r.w < 0.0 ? 1u : 0u) | (c.x - c.w - r.x - r.w > 0.0 ? 2u : 0u) |
               (c.y + c.w + r.y + r.w < 0.0 ? 4u : 0u) | (c.y - c.w - r.y - r.w > 0.0 ? 8u : 0u) |
               (c.z + r.z < 0.0 ? 16u : 0u) | (c.z - c.w - r.z - r.w > 0.0 ? 32u : 0u);
    }
    return (c.x < -c.w ? 1u : 0u) | (c.x > c.w ? 2u : 0u) | (c.y < -c.w ? 4u : 0u) | (c.y > c.w ? 8u : 0u) |
           (c.z < 0.0 ? 16u : 0u) | (c.z > c.w ? 32u : 0u);
}

// K of QUINTESS_TESS_SPLIT_SHIFT: 1 draws every patch whole (levels up to 64); K > 1 draws it
// as qtSubPatchCount sub-patches, each edge in K segments of level up to 63.
uint qtTessSplit() { return min(((uint(qtParams.viewport.z) >> QUINTESS_TESS_SPLIT_SHIFT) & 0xFFu) + 1u, QUINTESS_TESS_MAX_SPLIT); }

uint qtSubPatchCount(uint patchType) {
    uint k = qtTessSplit();
    return patchType == QUINTESS_PATCH_BB_CURVE ? k : k * k;
}

// The highest level of a whole patch edge (its K segments together).
float qtTessMaxEdgeLevel() {
    uint k = qtTessSplit();
    return k == 1u ? QUINTESS_TESS_MAX_LEVEL : float(k) * (QUINTESS_TESS_MAX_LEVEL - 1.0);
}

// Sub-patch `sub` of a patch split K ways, on the lattice of (u, v) in K-ths: local (x, y) is
// lattice point origin + x * du + y * dv. Triangles: row r (v from r/K) holds K - r upright
// triangles (origin (i, r), axes (1, 0) (0, 1)) and then K - r - 1 inverted ones (origin
// (i + 1, r + 1), axes (-1, 0) (0, -1)): K^2 in all, each with the patch's orientation. Quads:
// (i, r) = (sub % K, sub / K), upright. Curves: segment sub of K.
struct QtSubPatch {
    ivec2 origin, du, dv;
};

QtSubPatch qtSubPatchOf(uint patchType, uint sub) {
    int k = int(qtTessSplit());
    int s = int(sub);
    if (patchType != QUINTESS_PATCH_QUINTIC_TRIANGLE && patchType != QUINTESS_PATCH_GREGORY_TRIANGLE) {
        if (patchType == QUINTESS_PATCH_BB_CURVE) return QtSubPatch(ivec2(s, 0), ivec2(1, 0), ivec2(0, 1));
        return QtSubPatch(ivec2(s % k, s / k), ivec2(1, 0), ivec2(0, 1));
    }
    int r = 0;
    while (r + 1 < k && s >= 2 * (k - r) - 1) {
        s -= 2 * (k - r) - 1;
        ++r;
    }
    if (s < k - r) return QtSubPatch(ivec2(s, r), ivec2(1, 0), ivec2(0, 1));
    return QtSubPatch(ivec2(s - (k - r) + 1, r + 1), ivec2(-1, 0), ivec2(0, -1));
}

// Lattice point of local corner c (triangles (0,0) (1,0) (0,1); quads (0,0) (1,0) (1,1) (0,1)).
ivec2 qtSubCorner(uint patchType, QtSubPatch s, uint c) {
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    return c == 0u ? s.origin : c == 1u ? s.origin + s.du : quad && c == 2u ? s.origin + s.du + s.dv : s.origin + s.dv;
}

// The patch edge (PatchEdge numbering) that lattice point p lies on, starting the search at
// edge `from`, or -1. Triangles: v = 0, u + v = K, u = 0; quads: v = 0, u = K, v = K, u = 0.
int qtLatticeEdge(uint patchType, ivec2 p, int from) {
    int k = int(qtTessSplit());
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    int edges = quad ? 4 : 3;
    for (int e = from; e < edges; ++e) {
        bool on = e == 0 ? p.y == 0 : e == 1 ? (quad ? p.x == k : p.x + p.y == k) : e == 2 ? (quad ? p.y == k : p.x == 0) : p.x == 0;
        if (on) return e;
    }
    return -1;
}

// The patch edge that holds the whole lattice segment a -> b, or -1 (an interior sub-edge).
int qtLatticeSegmentEdge(uint patchType, ivec2 a, ivec2 b) {
    for (int e = qtLatticeEdge(patchType, a, 0); e >= 0; e = qtLatticeEdge(patchType, a, e + 1))
        if (qtLatticeEdge(patchType, b, e) == e) return e;
    return -1;
}

// Lattice steps from patch edge e's first corner to point p on it.
int qtLatticeStep(uint patchType, int e, ivec2 p) {
    int k = int(qtTessSplit());
    bool quad = patchType == QUINTESS_PATCH_BB_SURFACE;
    if (e == 0) return p.x;
    if (e == 1) return p.y;
    if (e == 2) return quad ? k - p.x : k - p.y;
    return k - p.y;
}

// Projected (pixel) position of a homogeneous control point; w <= 0 (behind the eye) gives
// a far-away point so that the edge gets the maximum level.
vec2 qtScreen(vec4 h) {
    vec4 c = qtClip(h.xyz / h.w);
    if (c.w <= 1e-6) return vec2(1e9);
    return (c.xy / c.w * 0.5 + 0.5) * qtParams.viewport.xy;
}

// Pixels per world unit at homogeneous point h (at its depth), 0 behind the eye.
float qtPixelsPerUnit(vec4 h) {
    float w = qtClip(h.xyz / h.w).w;
    return w <= 1e-6 ? 0.0 : 0.5 * qtParams.viewport.y * length(qtParams.viewProjRow1.xyz) / w;
}

// The length a displaced edge may add: B at each end, in pixels at the end's depth (symmetric
// in the ends, so both patches of the edge add the same).
float qtDisplacedLength(vec4 first, vec4 last) {
    float bound = QUINTESS_TESS_DISPLACEMENT_BOUND;
    return bound > 0.0 ? bound * (qtPixelsPerUnit(first) + qtPixelsPerUnit(last)) : 0.0;
}

// Tessellation level of an edge from the projected length of its boundary control polygon.
// Crack-free: both patches sharing the edge see the same control points (stored once, patch
// table invariant), and the sum below is symmetric in the point order, so the two patches
// compute bit-identical levels even when they traverse the edge in opposite directions.
float qtEdgeLevel4(vec4 a, vec4 b, vec4 c, vec4 d) {
    if (qtParams.adaptivePixels <= 0.0) return qtParams.uniformLevel;
    vec2 p0 = qtScreen(a), p1 = qtScreen(b), p2 = qtScreen(c), p3 = qtScreen(d);
    precise float len = (distance(p0, p1) + distance(p2, p3)) + distance(p1, p2);
    if (QUINTESS_TESS_DISPLACEMENT_BOUND > 0.0) len += qtDisplacedLength(a, d);
    return clamp(len / qtParams.adaptivePixels, 1.0, qtTessMaxEdgeLevel());
}

float qtEdgeLevel6(vec4 a, vec4 b, vec4 c, vec4 d, vec4 e, vec4 f) {
    if (qtParams.adaptivePixels <= 0.0) return qtParams.uniformLevel;
    vec2 p0 = qtScreen(a), p1 = qtScreen(b), p2 = qtScreen(c), p3 = qtScreen(d), p4 = qtScreen(e),
         p5 = qtScreen(f);
    precise float len = ((distance(p0, p1) + distance(p4, p5)) + (distance(p1, p2) + distance(p3, p4))) +
                        distance(p2, p3);
    if (QUINTESS_TESS_DISPLACEMENT_BOUND > 0.0) len += qtDisplacedLength(a, f);
    return clamp(len / qtParams.adaptivePixels, 1.0, qtTessMaxEdgeLevel());
}

// A surface patch's level, rounded up to the odd integer that fractional_odd_spacing uses
// anyway: an edge keeps its segment count, but its segments become equal, so that the
// evaluation stage can recover each vertex's step index (quintess_edges.glsl). Inner levels
// too: with fractional inner and integer outer levels lavapipe's tessellator left open edges
// (docs/CONCEPTS.md).
float qtOddLevel(float level) {
    float l = clamp(level, 1.0, QUINTESS_TESS_MAX_LEVEL - 1.0);
    return 2.0 * ceil((l - 1.0) * 0.5) + 1.0;
}

// Inner levels of a quad patch from its odd outer levels (u = 0, v = 0, u = 1, v = 1 edges).
// An inner level of 1 next to any level above 1 is treated as 1 + eps (Vulkan's quad rule):
// an inner ring eps from the boundary, whose points round onto the boundary in float and become
// extra points on an edge that its neighbour does not have. Such a level is raised to 3.
vec2 qtQuadInnerLevels(float u0, float v0, float u1, float v1) {
    vec2 inner = vec2(max(v0, v1), max(u0, u1));
    if (max(inner.x, inner.y) > 1.0) inner = max(inner, vec2(3.0));
    return inner;
}

#endif // QUINTESS_TESS_GLSL
