// quintess — the local G1 construction of one pose on the GPU (recordPosePatches, vk_pose.h):
// the five passes of host/src/g1/g1_local_pose.cpp in float, transcribed line by line (its
// comments explain them), one invocation per item of the pass. Each pass is its own stage,
// quintess_pose_<pass>.comp, which defines QUINTESS_POSE_PASS and includes this: it declares the
// buffers it writes writeonly and all others readonly, so that drivers and synchronization
// validation see what each dispatch reads and writes. The normal mode and the length rule are
// specialization constants, so that a CPU implementation (lavapipe runs both sides of every
// branch under a mask) runs only the plan's.
// Where float needs it, the arithmetic differs from the CPU's but not the values: corner angles
// come from an accurate atan (angleOf), the curves and rows are summed relative to their first
// corner (quintess_pose_row.glsl), and the rows read the edge ends' tangents rather than the
// rounded curve points (docs/CONCEPTS.md: the GPU construction's accuracy).
#ifndef QUINTESS_POSE_GLSL
#define QUINTESS_POSE_GLSL

#include "quintess_shared.h"
#include "quintess_pose_row.glsl"

layout(local_size_x = QUINTESS_POSE_WORKGROUP_SIZE) in;

layout(constant_id = QUINTESS_SPEC_POSE_NORMALS) const uint kNormals = QUINTESS_POSE_NORMALS_ANGLE;
layout(constant_id = QUINTESS_SPEC_POSE_FITTED) const uint kFitted = 0u;

layout(push_constant) uniform QtPosePush {
    GpuPoseParams params;
};

layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_PLAN) readonly buffer QtPosePlan { uint qtPlan[]; };
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_TILTS) readonly buffer QtPoseTilts { vec4 qtSectorTilt[]; };
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_ENDS) readonly buffer QtPoseEnds { GpuPoseEnd qtEnds[]; };
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_POSITIONS) readonly buffer QtPosePositions { float qtPositions[]; };
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_NORMALS) readonly buffer QtPoseNormals { float qtCornerNormals[]; };
#if QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_SECTORS
#define QUINTESS_POSE_SECTORS_ACCESS writeonly
#else
#define QUINTESS_POSE_SECTORS_ACCESS readonly
#endif
#if QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_VERTICES
#define QUINTESS_POSE_VERTEX_FIT_ACCESS writeonly
#else
#define QUINTESS_POSE_VERTEX_FIT_ACCESS readonly
#endif
#if QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_ENDS
#define QUINTESS_POSE_TANGENTS_ACCESS writeonly
#else
#define QUINTESS_POSE_TANGENTS_ACCESS readonly
#endif
#if QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_VERTICES || QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_CURVES || QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_ROWS
#define QUINTESS_POSE_POINTS_ACCESS writeonly
#else
#define QUINTESS_POSE_POINTS_ACCESS readonly
#endif
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_SECTORS) QUINTESS_POSE_SECTORS_ACCESS buffer QtPoseSectors {
    GpuPoseSector qtSectors[];
};
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_VERTEX_FIT) QUINTESS_POSE_VERTEX_FIT_ACCESS buffer QtPoseVertexFit {
    vec2 qtVertexFit[];
};
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_TANGENTS) QUINTESS_POSE_TANGENTS_ACCESS buffer QtPoseTangents {
    vec4 qtTangent[];
};
layout(std430, set = 0, binding = QUINTESS_POSE_BINDING_CONTROL_POINTS) QUINTESS_POSE_POINTS_ACCESS buffer QtPosePoints {
    vec4 qtPoints[];
};

// ---- the plan's arrays (LocalPlan) and the pose's inputs ----
uint triangles(uint i) { return qtPlan[params.triangles + i]; }
uint edgeOf(uint h) { return qtPlan[params.edgeOf + h]; }
uint canonical(uint e) { return qtPlan[params.canonical + e]; }
uint cornerSector(uint h) { return qtPlan[params.cornerSector + h]; }
uint sectorStart(uint s) { return qtPlan[params.sectorStart + s]; }
uint sectorCorner(uint i) { return qtPlan[params.sectorCorner + i]; }
uint vertexStart(uint v) { return qtPlan[params.vertexStart + v]; }
uint vertexCorner(uint i) { return qtPlan[params.vertexCorner + i]; }
bool vertexExcluded(uint v) { return qtPlan[params.vertexExcluded + v] != 0u; }

uint edgeBase(uint e) { return params.vertexCount + 4u * e; }
uint rowBase(uint h) { return params.vertexCount + 4u * params.edgeCount + 3u * h; }
vec3 position(uint v) {
    uint i = params.positionOffset + v * params.positionStride;
    return vec3(qtPositions[i], qtPositions[i + 1u], qtPositions[i + 2u]);
}
vec3 givenNormal(uint h) {
    uint i = params.normalOffset + h * params.normalStride;
    return vec3(qtCornerNormals[i], qtCornerNormals[i + 1u], qtCornerNormals[i + 2u]);
}

// ---- helpers ----
struct Corner {
    vec3 p, next, prev;  // the corner's vertex and the other two, in triangle order
    vec3 faceCross;      // the face's cross product in its vertex order
};

Corner cornerAt(uint h) {
    uint t = h - h % 3u, c = h % 3u;
    vec3 q[3] = vec3[3](position(triangles(t)), position(triangles(t + 1u)), position(triangles(t + 2u)));
    Corner k;
    k.p = q[c];
    k.next = q[(c + 1u) % 3u];
    k.prev = q[(c + 2u) % 3u];
    k.faceCross = cross(q[1] - q[0], q[2] - q[0]);
    return k;
}

vec3 safeNormalize(vec3 v, vec3 fallback) {
    float len = length(v);
    return len > 0.0 ? v / len : fallback;
}

vec3 inPlane(vec3 chord, vec3 n) {
    vec3 t = chord - dot(chord, n) * n;
    float len = length(t);
    if (len > 0.0) return t / len;
    vec3 axis = abs(n.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0);
    return normalize(cross(n, axis));
}

vec3 tangentDirection(vec3 chord, vec3 n1, vec3 n2) {
    vec3 cr = cross(n1, n2);
    float crLen = length(cr);
    if (crLen > QUINTESS_POSE_CREASE_CROSS) {
        vec3 t = cr / crLen;
        return dot(t, chord) < 0.0 ? -t : t;
    }
    return inPlane(chord, n1);
}

float elevation(vec3 chord, vec3 normal) { return -dot(chord, normal) / length(chord); }

// atan(y, x) for y >= 0, in [0, pi], to a few ulps (the builtin need only be within 4096 ulps,
// and a sector normal sums angle-weighted terms that may cancel): Cephes' atanf on a reduced
// argument.
float angleOf(float y, float x) {
    if (x == 0.0) return y == 0.0 ? 0.0 : 1.57079632679;
    float t = y / abs(x), base = 0.0;
    if (t > 2.41421356237) {
        base = 1.57079632679;
        t = -1.0 / t;
    } else if (t > 0.414213562373) {
        base = 0.785398163397;
        t = (t - 1.0) / (t + 1.0);
    }
    float z = t * t;
    float a = base + ((((8.05374449538e-2 * z - 1.38776856032e-1) * z + 1.99777106478e-1) * z - 3.33329491539e-1) * z * t + t);
    return x > 0.0 ? a : 3.14159265359 - a;
}

float angleBetween(vec3 a, vec3 b) { return angleOf(length(cross(a, b)), dot(a, b)); }

#if QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_SECTORS
// ---- 1. sectors (with poseFolds: the sector's corners that face away from its normal) ----
void poseSector(uint sector) {
    vec3 sum = vec3(0.0), reference = vec3(0.0);
    uint first = sectorCorner(sectorStart(sector));
    for (uint i = sectorStart(sector); i < sectorStart(sector + 1u); ++i) {
        uint h = sectorCorner(i);
        Corner k = cornerAt(h);
        vec3 e1 = k.next - k.p, e2 = k.prev - k.p;
        vec3 sphere = k.faceCross / (dot(e1, e1) * dot(e2, e2));
        if (kNormals == QUINTESS_POSE_NORMALS_GIVEN) sum += givenNormal(h);
        else if (kNormals == QUINTESS_POSE_NORMALS_AREA) sum += k.faceCross;
        else if (kNormals == QUINTESS_POSE_NORMALS_SPHERE) sum += sphere;
        else sum += angleOf(length(k.faceCross), dot(e1, e2)) * normalize(k.faceCross);  // |e1 x e2|
        reference += sphere;
    }
    Corner k = cornerAt(first);
    vec3 faceNormal = safeNormalize(k.faceCross, vec3(0, 0, 1));
    vec3 n = safeNormalize(sum, faceNormal);
    vec4 tilt = qtSectorTilt[sector];
    if (tilt.w != 0.0) {
        vec3 x = inPlane(k.next - k.p, n), y = cross(n, x);
        n = normalize(tilt.x * n + tilt.y * x + tilt.z * y);
    }
    GpuPoseSector s;
    s.normal = vec4(n, 0.0);
    s.x = vec4(inPlane(k.next - k.p, n), 0.0);
    s.reference = vec4(kFitted != 0u ? safeNormalize(reference, n) : vec3(0.0), 0.0);
    s.foldedCorners = 0u;
    s.firstFoldedCorner = QUINTESS_POSE_NO_CORNER;
    for (uint i = sectorStart(sector); i < sectorStart(sector + 1u); ++i) {
        uint h = sectorCorner(i);
        if (dot(cornerAt(h).faceCross, n) > 0.0) continue;
        if (s.foldedCorners++ == 0u) s.firstFoldedCorner = h;
    }
    s.pad0 = 0u;
    s.pad1 = 0u;
    qtSectors[sector] = s;
}

#elif QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_VERTICES
// ---- 2. vertices: the copy into the control points, and the Fitted rule's data ----
void poseVertex(uint v) {
    qtPoints[v] = vec4(position(v), 1.0);
    if (kFitted == 0u) return;
    qtVertexFit[v] = vec2(0.0);
    if (vertexExcluded(v) || vertexStart(v) == vertexStart(v + 1u)) return;
    float sumAbs = 0.0, kMin = 3.0e38, kMax = -3.0e38, disagreement = 0.0;
    uint count = 0u;
    for (uint i = vertexStart(v); i < vertexStart(v + 1u); ++i) {
        uint h = vertexCorner(i);
        Corner k = cornerAt(h);
        vec3 n = qtSectors[cornerSector(h)].normal.xyz;
        vec3 r = qtSectors[cornerSector(h)].reference.xyz;
        for (int side = 0; side < 2; ++side) {
            vec3 chord = side == 0 ? k.next - k.p : k.prev - k.p;
            sumAbs += abs(elevation(chord, n));
            ++count;
            float curvature = 2.0 * elevation(chord, r) / length(chord);
            kMin = min(kMin, curvature), kMax = max(kMax, curvature);
        }
        disagreement = max(disagreement, angleBetween(n, r));
    }
    float eps = max(QUINTESS_POSE_EPS_FRACTION * sumAbs / float(count), QUINTESS_POSE_EPS_DISAGREEMENT * disagreement);
    float umbilic = 0.0;
    if (kMin * kMax > 0.0) {
        float spread = (kMax - kMin) / (abs(kMax) + abs(kMin));
        umbilic = max(0.0, 1.0 - spread / QUINTESS_POSE_SPREAD_LIMIT);
    }
    qtVertexFit[v] = vec2(eps, umbilic);
}

#elif QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_ENDS
// ---- 3. edge ends: the tangent vector c1 - c0 ----
vec3 endDirection(uint i) {
    GpuPoseEnd e = qtEnds[i];
    vec3 n1 = qtSectors[e.sector].normal.xyz;
    if ((e.flags & QUINTESS_POSE_END_FROZEN) != 0u) {
        vec3 x = qtSectors[e.sector].x.xyz, y = cross(n1, x);
        return safeNormalize(e.frozenX * x + e.frozenY * y, x);
    }
    return tangentDirection(position(e.other) - position(e.vertex), n1, qtSectors[e.otherSector].normal.xyz);
}

// The Arc length, times the Fitted factor on interior non-crease edges.
vec3 endTangent(uint i, vec3 dir) {
    GpuPoseEnd e = qtEnds[i];
    vec3 chord = position(e.other) - position(e.vertex);
    float len = length(chord);
    float cosPhi = clamp(dot(dir, chord) / len, 0.0, 1.0);
    float factor = 1.0;
    if (kFitted != 0u && (e.flags & QUINTESS_POSE_END_G1) != 0u && qtVertexFit[e.vertex].y != 0.0) {
        float eps = qtVertexFit[e.vertex].x, umbilic = qtVertexFit[e.vertex].y;
        vec3 n1 = qtSectors[e.sector].normal.xyz;
        float el = elevation(chord, n1), ref = elevation(chord, qtSectors[e.sector].reference.xyz);
        float den = el * el + eps * eps;
        if (den > 0.0)
            factor = 1.0 + umbilic * (clamp((ref * el + eps * eps) / den, 1.0 / QUINTESS_POSE_MAX_FACTOR, QUINTESS_POSE_MAX_FACTOR) - 1.0);
    }
    return (factor * 0.4 * len / (1.0 + cosPhi)) * dir;
}

void poseEnd(uint i) { qtTangent[i] = vec4(endTangent(i, endDirection(i)), 0.0); }

#elif QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_CURVES
// ---- 4. edges: the boundary curves ----
void poseCurve(uint e) {
    uint h = canonical(e);
    vec3 a = position(triangles(h));
    vec3 b = position(triangles(h - h % 3u + (h % 3u + 1u) % 3u));
    vec3 ta = qtTangent[2u * e].xyz, tb = qtTangent[2u * e + 1u].xyz;
    vec3 offset[3];
    qtHermiteCurve(b - a, ta, tb, offset);
    for (uint m = 0u; m < 3u; ++m) qtPoints[edgeBase(e) + m] = vec4(a + offset[m], 1.0);
    qtPoints[edgeBase(e) + 3u] = vec4(b + tb, 1.0);
}

#else
// ---- 5. half-edges: the rows next to the patch edges ----
// The CPU reads the curves and the tangent points towards the third corner from the control
// points; here they come from the tangents they were made of (the same values before rounding),
// so this pass needs only the edge-end pass before it.

// The tangent of half-edge h's curve at its origin (side 0) or its target (side 1).
vec3 curveTangent(uint h, uint side) {
    uint e = edgeOf(h);
    return qtTangent[2u * e + (canonical(e) == h ? side : 1u - side)].xyz;
}

void poseRow(uint h) {
    uint t = h / 3u, e = h % 3u;
    uint hn = 3u * t + (e + 1u) % 3u, hp = 3u * t + (e + 2u) % 3u;
    vec3 a = position(triangles(h)), b = position(triangles(hn));
    vec3 ta = curveTangent(h, 0u), tb = curveTangent(h, 1u);
    // towardsA - c0: on the curve of hp, next to a; towardsB - c4: on the curve of hn, next to b
    vec3 crossA = curveTangent(hp, 1u);
    vec3 crossB = curveTangent(hn, 0u) - tb;
    vec3 na = qtSectors[cornerSector(h)].normal.xyz;
    vec3 nb = qtSectors[cornerSector(hn)].normal.xyz;
    vec3 row[3];
    qtGregoryRow(b - a, ta, tb, crossA, crossB, na, nb, row);
    for (uint m = 0u; m < 3u; ++m) qtPoints[rowBase(h) + m] = vec4(a + row[m], 1.0);
}

#endif

void main() {
    if (gl_GlobalInvocationID.x >= params.count) return;
    uint i = params.first + gl_GlobalInvocationID.x;
#if QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_SECTORS
    poseSector(i);
#elif QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_VERTICES
    poseVertex(i);
#elif QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_ENDS
    poseEnd(i);
#elif QUINTESS_POSE_PASS == QUINTESS_POSE_PASS_CURVES
    poseCurve(i);
#else
    poseRow(i);
#endif
}

#endif // QUINTESS_POSE_GLSL
