// The G1 solve (host/src/g1/g1_solve.cpp) on a system small enough to know its answer.
#include <gtest/gtest.h>

#include <cmath>

#include "g1/g1_internal.h"
#include "quintess/mesh_topology.h"

using namespace quintess;
using namespace quintess::g1;

// Two nearly dependent equations on two interior points of one patch (t = the twists at corners
// 0 and 1, c = the corners):
//   t0 + t1 - 2 c0 = 0,   t0 + (1 + d) t1 - 2 c0 - d c1 = 0,   so t1 = c1, t0 = 2 c0 - c1,
// consistent for every d, with a second singular value of about d / 2. The refinement converges
// at about eps / (eps + sigma^2) per step: at d = 1e-7 it alone stopped at a residual of 1.1e-8
// (the builder needs 1e-9) with both points 0.53 from the answer; GMRES on the same
// preconditioner takes over and meets both equations to rounding.
TEST(G1Solve, NearlyDependentEquationsConverge) {
    TriangleMesh mesh;
    mesh.positions = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.2, 0.9, 0.0}};
    mesh.triangles = {{0, 1, 2}};
    Result<MeshTopology> topo = buildTopology(mesh);
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    const Layout layout = makeLayout(mesh, *topo);
    // every control point at its place on the flat triangle
    std::vector<glm::dvec3> points(layout.pointCount());
    for (const Bary& b : patchBary())
        points[layout.patchPoint(mesh, 0, b.n[0], b.n[1], b.n[2])] =
            (double(b.n[0]) * mesh.positions[0] + double(b.n[1]) * mesh.positions[1] +
             double(b.n[2]) * mesh.positions[2]) / 5.0;
    const uint32_t t0 = layout.faceBase(0), t1 = t0 + 1;
    for (double d : {1e-3, 1e-7}) {
        std::vector<Equation> equations(2);
        equations[0].terms = {{0, -2.0}, {t0, 1.0}, {t1, 1.0}};
        equations[1].terms = {{0, -2.0}, {1, -d}, {t0, 1.0}, {t1, 1.0 + d}};
        SolveInput in;
        in.mesh = &mesh;
        in.layout = &layout;
        in.equations = &equations;
        in.isUnknown.assign(layout.pointCount(), 0);
        for (int s = 0; s < 6; ++s) in.isUnknown[layout.faceBase(0) + s] = 1;
        in.rowScale = {1.0, 1.0};
        const SolveOutput out = solveG1(in, points, G1Options{});
        EXPECT_LE(out.residual, 1e-11) << "d = " << d << " after " << out.iterations << " iterations";
        EXPECT_LE(glm::length(out.points[t1] - mesh.positions[1]), 1e-8) << "d = " << d;
        EXPECT_LE(glm::length(out.points[t0] - (2.0 * mesh.positions[0] - mesh.positions[1])), 1e-8) << "d = " << d;
        std::printf("    d = %.0e: residual %.1e after %u iterations\n", d, out.residual, out.iterations);
    }
}
