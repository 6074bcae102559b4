// Internal: glTF 2.0 accessors decoded to doubles, every offset and count checked.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "quintess/status.h"

namespace quintess::mesh {

/// What an attribute or index accessor may be.
struct AccessorRule {
    /// Components per element that are allowed (1 = SCALAR, 2 = VEC2, ...).
    std::initializer_list<int> components;
    /// glTF component types that are allowed (TINYGLTF_COMPONENT_TYPE_*).
    std::initializer_list<int> componentTypes;
    /// Integer components must be normalized (attributes), and are mapped to [0, 1]
    /// (unsigned) or [-1, 1] (signed); otherwise they are taken as they are (indices).
    bool normalizedIntegers = true;
    /// Non-finite float values are errors (false for normals a lenient read keeps for repair).
    bool finite = true;
};

/// The elements of an accessor, element-major (`components` values each).
struct AccessorValues {
    int components = 0;
    size_t count = 0;
    std::vector<double> values;
};

/// Decodes accessor `index` (byte strides, sparse substitution, accessors without a buffer
/// view as zeros). `what` names it in errors, e.g. "POSITION of mesh 0 primitive 1";
/// `sizeBound` bounds the elements of an accessor without a buffer view (memory proportional
/// to the input).
Result<AccessorValues> decodeAccessor(const tinygltf::Model& model, int index, const AccessorRule& rule,
                                      const std::string& what, size_t sizeBound);

} // namespace quintess::mesh
