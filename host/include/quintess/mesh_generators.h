// quintess — small procedural triangle meshes for tests, benchmarks and demos.
//
// Every generator returns a consistently oriented (counter-clockwise seen from outside / from +z),
// manifold mesh with no degenerate triangles, that buildTopology() accepts. sourceFace[t] = t and
// sourceLine[t] = 0; sourceName names the generator (e.g. "icosphere(2)") so that errors read well.
// Vertex and triangle order is deterministic and documented per function.
#pragma once

#include <cstdint>
#include <functional>

#include "quintess/mesh.h"

namespace quintess {

/// Regular icosahedron inscribed in the unit sphere: 12 vertices (valence 5), 20 triangles.
TriangleMesh makeIcosahedron();

/// The icosahedron subdivided `subdivisions` times (each triangle into 4 at edge midpoints),
/// every vertex projected onto the unit sphere: 10*4^s + 2 vertices, 20*4^s triangles.
/// The 12 original vertices come first and keep valence 5; all others have valence 6.
TriangleMesh makeIcosphere(uint32_t subdivisions);

/// Regular octahedron with vertices +-x, +-y, +-z (in that order: +x,-x,+y,-y,+z,-z), valence 4.
TriangleMesh makeOctahedron();

/// Regular tetrahedron inscribed in the unit sphere, valence 3.
TriangleMesh makeTetrahedron();

/// The cube [-1,1]^3: 8 vertices, each square face split into 2 triangles along the diagonal
/// through its corner of lowest vertex index (12 triangles; corner valences 3..6).
TriangleMesh makeCube();

enum class GridDiagonals {
    /// Every cell split along the same diagonal: interior valence 6.
    Regular,
    /// Cell (i, j) split along one diagonal when i+j is even, the other when odd ("union jack"):
    /// interior vertices with i+j even have valence 8, odd ones valence 4.
    Alternating,
};

/// A torus of major radius R and minor radius r about the z axis, n cells around the major
/// circle and m around the minor one; vertex (i, j) = index i*m + j at angles 2*pi*i/n (major)
/// and 2*pi*j/m (minor), starting at the outer equator. With Alternating diagonals n and m must
/// be even for the pattern to close (asserted). Closed, genus 1, Euler characteristic 0.
TriangleMesh makeTorus(uint32_t n, uint32_t m, double R = 1.0, double r = 0.4,
                       GridDiagonals diagonals = GridDiagonals::Regular);

/// A grid of nx * ny square cells over [-1,1]^2, vertex (i, j) = index j*(nx+1) + i at
/// x = -1 + 2i/nx, y = -1 + 2j/ny, z = height(x, y) (0 when height is empty). Has a boundary;
/// facing +z.
TriangleMesh makeGrid(uint32_t nx, uint32_t ny, GridDiagonals diagonals = GridDiagonals::Alternating,
                      const std::function<double(double, double)>& height = {});

/// A disk around a centre vertex of valence `valence` (>= 3; e.g. 3, 64, 360): vertex 0 at the
/// origin, then `rings` rings of `valence` vertices at radii k/rings (ring k, vertex i at angle
/// 2*pi*i/valence is index 1 + (k-1)*valence + i), z = height * (1 - rho^2). With rings >= 2
/// the first-ring vertices are interior too (valence 5: the quads between rings are split along
/// the diagonal from ring k vertex i to ring k+1 vertex i+1). Boundary: the outer ring; facing +z.
TriangleMesh makeFan(uint32_t valence, uint32_t rings = 1, double height = 0.0);

/// Adds a deterministic pseudo-random offset, uniform in [-amplitude, amplitude]^3, to every
/// vertex (same seed -> same mesh on every platform).
void perturbVertices(TriangleMesh& mesh, double amplitude, uint64_t seed = 1);

} // namespace quintess
