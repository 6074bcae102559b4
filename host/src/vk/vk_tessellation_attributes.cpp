// The patch table's attributes on a tessellated mesh (tessellatedAttributes, vk_tessellation.h):
// evaluated on the CPU at each primitive corner's patch coordinate, then shared per vertex
// wherever the corners' values agree, so that only seam vertices get several entries.
#include <algorithm>
#include <cmath>

#include "quintess/vk_tessellation.h"

namespace quintess {
namespace {

// Values within this fraction of the attribute's scale are one entry (vk_tessellation.h says why).
constexpr double kSeamTolerance = 1e-6;

double attributeScale(const PatchAttribute& a) {
    double scale = 1.0;
    for (double x : a.values) scale = std::max(scale, std::abs(x));
    return scale;
}

TessellatedAttribute splitAtSeams(const TessellatedMesh& mesh, const PatchTable& table, uint32_t attribute) {
    const PatchAttribute& a = table.attributes[attribute];
    const uint32_t c = a.components;
    const double tolerance = kSeamTolerance * attributeScale(a);
    TessellatedAttribute out{a.name, c, {}, {}};
    out.indices.reserve(mesh.indices.size());
    // The entries of each vertex (usually one; a few at seams).
    std::vector<std::vector<uint32_t>> entries(mesh.positions.size());
    double value[4];
    auto same = [&](uint32_t entry) {
        for (uint32_t k = 0; k < c; ++k)
            if (!(std::abs(out.values[size_t(entry) * c + k] - value[k]) <= tolerance)) return false;
        return true;
    };
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
        evaluateAttribute(table, attribute, mesh.cornerCoords[i], value);
        std::vector<uint32_t>& mine = entries[mesh.indices[i]];
        const auto found = std::find_if(mine.begin(), mine.end(), same);
        if (found != mine.end()) {
            out.indices.push_back(*found);
            continue;
        }
        const uint32_t entry = uint32_t(out.values.size() / c);
        out.values.insert(out.values.end(), value, value + c);
        mine.push_back(entry);
        out.indices.push_back(entry);
    }
    return out;
}

} // namespace

std::vector<TessellatedAttribute> tessellatedAttributes(const TessellatedMesh& mesh, const PatchTable& table) {
    std::vector<TessellatedAttribute> out;
    if (mesh.cornerCoords.size() != mesh.indices.size()) return out;
    for (uint32_t a = 0; a < table.attributes.size(); ++a) out.push_back(splitAtSeams(mesh, table, a));
    return out;
}

} // namespace quintess
