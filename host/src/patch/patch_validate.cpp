// validatePatchTable: the structural invariants of a patch table (patch_table.h).
#include <cmath>

#include "quintess/patch_table.h"
#include "quintess_shared.h"

namespace quintess {

// Patch types and their sizes are numbers the shaders share (quintess_shared.h).
static_assert(uint32_t(PatchType::QuinticTriangle) == QUINTESS_PATCH_QUINTIC_TRIANGLE &&
              uint32_t(PatchType::BBSurface) == QUINTESS_PATCH_BB_SURFACE &&
              uint32_t(PatchType::BBCurve) == QUINTESS_PATCH_BB_CURVE &&
              uint32_t(PatchType::GregoryTriangle) == QUINTESS_PATCH_GREGORY_TRIANGLE);
static_assert(pointsPerPatch(PatchType::QuinticTriangle) == QUINTESS_POINTS_QUINTIC_TRIANGLE &&
              pointsPerPatch(PatchType::BBSurface) == QUINTESS_POINTS_BB_SURFACE &&
              pointsPerPatch(PatchType::BBCurve) == QUINTESS_POINTS_BB_CURVE &&
              pointsPerPatch(PatchType::GregoryTriangle) == QUINTESS_POINTS_GREGORY_TRIANGLE &&
              QUINTESS_MAX_POINTS_PER_PATCH == QUINTESS_POINTS_GREGORY_TRIANGLE &&
              kMaxPointsPerPatch == QUINTESS_MAX_POINTS_PER_PATCH);

namespace {

Status validateAttributes(const PatchTable& t) {
    const size_t points = size_t(t.patchCount()) * attributePointsPerPatch(t.type);
    for (size_t i = 0; i < t.attributes.size(); ++i) {
        const PatchAttribute& a = t.attributes[i];
        const std::string what = "attribute " + std::to_string(i) + " '" + a.name + "'";
        if (a.name.empty() || a.name.size() > 255) return Error{"attribute " + std::to_string(i) + ": name must have 1 to 255 bytes"};
        for (size_t j = 0; j < i; ++j)
            if (t.attributes[j].name == a.name) return Error{what + ": the name is used twice"};
        if (a.components < 1 || a.components > 4)
            return Error{what + ": " + std::to_string(a.components) + " components (1 to 4 accepted)"};
        if (a.values.size() != points * a.components)
            return Error{what + ": " + std::to_string(a.values.size()) + " values, expected " +
                         std::to_string(points * a.components) + " (" + std::to_string(a.components) + " at each of " +
                         std::to_string(attributePointsPerPatch(t.type)) + " points per patch)"};
        for (size_t k = 0; k < a.values.size(); ++k)
            if (!std::isfinite(a.values[k]))
                return Error{what + ": patch " + std::to_string(k / a.components / attributePointsPerPatch(t.type)) +
                             ": value is not finite"};
    }
    return {};
}

} // namespace

Status validatePatchTable(const PatchTable& t) {
    const uint32_t ppp = pointsPerPatch(t.type);
    if (t.type != PatchType::QuinticTriangle && t.type != PatchType::BBSurface &&
        t.type != PatchType::BBCurve && t.type != PatchType::GregoryTriangle)
        return Error{"unknown patch type " + std::to_string(uint32_t(t.type))};
    if (t.controlIndices.size() % ppp != 0)
        return Error{"control index count " + std::to_string(t.controlIndices.size()) +
                     " is not a multiple of " + std::to_string(ppp)};
    const uint32_t patches = t.patchCount();
    for (size_t i = 0; i < t.controlIndices.size(); ++i)
        if (t.controlIndices[i] >= t.controlPoints.size())
            return Error{"patch " + std::to_string(i / ppp) + ": control index " +
                         std::to_string(t.controlIndices[i]) + " out of range (" +
                         std::to_string(t.controlPoints.size()) + " control points)"};
    for (size_t i = 0; i < t.controlPoints.size(); ++i) {
        const glm::dvec4& p = t.controlPoints[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w))
            return Error{"control point " + std::to_string(i) + " is not finite"};
    }
    if (!t.edges.empty()) {
        if (!isTrianglePatch(t.type))
            return Error{"edge adjacency is only defined for triangle patches (quintic, Gregory)"};
        if (t.edges.size() != size_t(patches) * 3)
            return Error{"edge table has " + std::to_string(t.edges.size()) + " entries, expected " +
                         std::to_string(size_t(patches) * 3)};
        for (size_t i = 0; i < t.edges.size(); ++i) {
            const PatchEdge& e = t.edges[i];
            if (e.flags & kEdgeBoundary) continue;
            if (e.neighbourPatch >= patches || e.neighbourEdge > 2)
                return Error{"patch " + std::to_string(i / 3) + " edge " + std::to_string(i % 3) +
                             ": neighbour out of range"};
            const PatchEdge& back = t.edges[size_t(e.neighbourPatch) * 3 + e.neighbourEdge];
            if (back.neighbourPatch != i / 3 || back.neighbourEdge != i % 3)
                return Error{"patch " + std::to_string(i / 3) + " edge " + std::to_string(i % 3) +
                             ": adjacency is not symmetric"};
        }
    }
    const PatchSource& s = t.source;
    if (!s.weights.empty() && s.weights.size() != s.points.size())
        return Error{"source has " + std::to_string(s.weights.size()) + " weights for " +
                     std::to_string(s.points.size()) + " points"};
    if (!s.cornerNormals.empty() && s.cornerNormals.size() != size_t(patches) * 3)
        return Error{"source corner normals: expected 3 per patch"};
    if (!s.cornerVertices.empty()) {
        if (s.cornerVertices.size() != size_t(patches) * 3)
            return Error{"source corner vertices: expected 3 per patch"};
        for (size_t i = 0; i < s.cornerVertices.size(); ++i)
            if (s.cornerVertices[i] >= s.points.size())
                return Error{"patch " + std::to_string(i / 3) + " corner " + std::to_string(i % 3) +
                             ": source vertex out of range"};
    }
    return validateAttributes(t);
}

} // namespace quintess
