// Vertex fans: the walk around a vertex and where its sectors end, shared by the kinked-crease
// pass (g1_kinks.cpp) and the tangent rule (g1_tangents.cpp).
#include "g1_internal.h"

namespace quintess::g1 {

void walkFan(const TriangleMesh& mesh, const MeshTopology& topo, uint32_t v, VertexFan& fan) {
    fan.halfedges.clear();
    fan.chords.clear();
    fan.closed = false;
    const uint32_t h0 = topo.vertexHalfedge[v];
    if (h0 == kNoHalfedge) return;
    for (uint32_t h = h0;;) {
        fan.halfedges.push_back(h);
        const uint32_t nh = topo.nextAroundOrigin(h);
        if (nh == h0) {
            fan.closed = true;
            break;
        }
        if (nh == kNoHalfedge) {  // the incoming boundary edge closes the fan
            fan.halfedges.push_back(MeshTopology::prev(h));
            break;
        }
        h = nh;
    }
    const glm::dvec3 p = mesh.positions[v];
    for (size_t i = 0; i < fan.size(); ++i) {
        const uint32_t h = fan.halfedges[i];
        fan.chords.push_back(mesh.positions[fan.incoming(i) ? halfedgeOrigin(mesh, h) : halfedgeTarget(mesh, h)] - p);
    }
}

size_t fanSectorEnds(const VertexFan& fan, const std::vector<glm::dvec3>& cornerNormals,
                     std::vector<uint8_t>& fixed) {
    const size_t k = fan.size();
    fixed.assign(k, 0);
    if (k == 0) return 0;
    if (!fan.closed) fixed[0] = fixed[k - 1] = 1;
    size_t creases = 0;
    for (size_t i = fan.closed ? 0 : 1; i < (fan.closed ? k : k - 1); ++i)
        if (cornerNormals[fan.halfedges[(i + k - 1) % k]] != cornerNormals[fan.halfedges[i]]) fixed[i] = 1, ++creases;
    return creases;
}

} // namespace quintess::g1
