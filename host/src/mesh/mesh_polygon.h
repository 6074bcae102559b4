// Internal: triangulating a file's polygons (shared by the OBJ, OFF, PLY and ASCII STL readers).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace quintess::mesh {

/// Polygons above this many vertices are always fanned (ear clipping is quadratic).
constexpr size_t kMaxEarClippedCorners = 4096;

/// The triangles of the polygon `corners` (n >= 3 vertex indices into `positions`), as triples of
/// local corner numbers 0..n-1: the fan from the first corner, (0, k, k+1); or, when `earClip` and
/// a fan triangle faces against the polygon's Newell normal (a concave polygon, whose fan would
/// fold over), ear clipping in the polygon's plane. Returns true when it ear-clipped.
bool triangulatePolygon(const std::vector<glm::dvec3>& positions, const uint32_t* corners, size_t n, bool earClip,
                        std::vector<std::array<uint32_t, 3>>& triangles);

} // namespace quintess::mesh
