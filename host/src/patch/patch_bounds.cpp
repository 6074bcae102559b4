// boundingBox: the extent of a patch table's source points, or of its control points.
#include "quintess/patch_table.h"

namespace quintess {

BoundingBox boundingBox(const PatchTable& t) {
    BoundingBox box;
    bool first = true;
    auto add = [&](const glm::dvec3& p) {
        if (first) { box.min = box.max = p; first = false; }
        box.min = glm::min(box.min, p);
        box.max = glm::max(box.max, p);
    };
    if (!t.source.points.empty())
        for (const glm::dvec3& p : t.source.points) add(p);
    else
        for (const glm::dvec4& p : t.controlPoints) add(glm::dvec3(p) / p.w);
    return box;
}

} // namespace quintess
