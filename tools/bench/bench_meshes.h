// quintess-bench's generated meshes beyond mesh_generators.h (bench_meshes.cpp).
#pragma once

#include <cstdint>

#include "quintess/mesh.h"

namespace quintess::bench {

/// makeIcosphere(subdivisions) with edges flipped at random (seed: the same mesh on every
/// platform), so that irregular vertices are everywhere, as on a scanned mesh. Each edge is
/// visited once in a shuffled order and flipped when the flip keeps both end vertices at valence
/// >= 3, creates no edge that exists already, and leaves both new triangles with every angle
/// >= kMinFlipAngleDeg and facing the way the old ones did. sourceName: "flipped icosphere(s)".
TriangleMesh makeFlippedIcosphere(uint32_t subdivisions, uint64_t seed = 1);

/// The smallest angle of a triangle of the flipped meshes, in degrees.
constexpr double kMinFlipAngleDeg = 20.0;

/// Vertices whose valence is not 6 (the irregular vertices of a closed triangle mesh).
uint32_t irregularVertexCount(const TriangleMesh& mesh);

} // namespace quintess::bench
