// glTF 2.0 accessors (The Khronos Group, "glTF 2.0 Specification", section 3.6 "Binary Data
// Storage"): element i of an accessor starts at bufferView.byteOffset + accessor.byteOffset +
// i * stride in the view's buffer; sparse accessors then replace the elements their indices name.
// Every range is checked against the buffer before it is read; tinygltf only parses the JSON.
#include "gltf_accessor.h"

#include <cmath>
#include <cstring>

namespace quintess::mesh {
namespace {

size_t componentBytes(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

std::string componentName(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
    case TINYGLTF_COMPONENT_TYPE_INT: return "int";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "double";
    default: return std::to_string(type);
    }
}

int componentsOf(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices: no attribute quintess reads has them
    }
}

// One component at p (in bounds): floats as they are, integers normalized or not.
double loadComponent(const unsigned char* p, int type, bool normalize) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return double(f); }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalize ? p[0] / 255.0 : double(p[0]);
    case TINYGLTF_COMPONENT_TYPE_BYTE: { const double v = double(int8_t(p[0])); return normalize ? std::max(v / 127.0, -1.0) : v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t u; std::memcpy(&u, p, 2); return normalize ? u / 65535.0 : double(u); }
    case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t s; std::memcpy(&s, p, 2); return normalize ? std::max(s / 32767.0, -1.0) : double(s); }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); return double(u); }
    default: return 0.0;
    }
}

// The bytes of buffer view `viewIndex` that hold `count` elements of `elementBytes` from
// `offset` on, `stride` apart; null with `error` set when they do not fit.
const unsigned char* viewBytes(const tinygltf::Model& model, int viewIndex, size_t offset, size_t count, size_t stride,
                               size_t elementBytes, const std::string& what, std::string& error) {
    if (viewIndex < 0 || size_t(viewIndex) >= model.bufferViews.size()) {
        error = what + ": buffer view " + std::to_string(viewIndex) + " does not exist (the file has " +
                std::to_string(model.bufferViews.size()) + ")";
        return nullptr;
    }
    const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
        error = what + ": buffer view " + std::to_string(viewIndex) + " names buffer " + std::to_string(view.buffer) +
                ", which does not exist";
        return nullptr;
    }
    const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
        error = what + ": buffer view " + std::to_string(viewIndex) + " (bytes " + std::to_string(view.byteOffset) +
                " + " + std::to_string(view.byteLength) + ") runs past the end of buffer " +
                std::to_string(view.buffer) + " (" + std::to_string(data.size()) + " bytes)";
        return nullptr;
    }
    // count elements need offset + (count - 1) * stride + elementBytes <= byteLength
    const size_t length = view.byteLength;
    const bool fits = count == 0 || (offset <= length && elementBytes <= length - offset &&
                                     (count - 1) <= (length - offset - elementBytes) / stride);
    if (!fits) {
        error = what + ": " + std::to_string(count) + " elements of " + std::to_string(elementBytes) +
                " bytes (stride " + std::to_string(stride) + ", offset " + std::to_string(offset) +
                ") do not fit in buffer view " + std::to_string(viewIndex) + " (" + std::to_string(length) + " bytes)";
        return nullptr;
    }
    return data.data() + view.byteOffset + offset;
}

// Sparse substitution (section 3.6.2.3): `count` indices, each naming an element to replace.
Status applySparse(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t elementBytes, bool normalize,
                   const std::string& what, AccessorValues& out) {
    const auto& sparse = a.sparse;
    if (sparse.count < 1 || size_t(sparse.count) > out.count)
        return Error{what + ": sparse count " + std::to_string(sparse.count) + " must be in [1, " +
                     std::to_string(out.count) + "] (the accessor's count)"};
    const int indexType = sparse.indices.componentType;
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return Error{what + ": sparse indices of component type " + componentName(indexType) +
                     " (expected unsigned byte, short or int)"};
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
        return Error{what + ": negative sparse byte offset"};
    const size_t count = size_t(sparse.count), indexBytes = componentBytes(indexType);
    std::string error;
    const unsigned char* indices = viewBytes(model, sparse.indices.bufferView, size_t(sparse.indices.byteOffset), count,
                                             indexBytes, indexBytes, what + " (sparse indices)", error);
    if (!indices) return Error{error};
    const unsigned char* values = viewBytes(model, sparse.values.bufferView, size_t(sparse.values.byteOffset), count,
                                            elementBytes, elementBytes, what + " (sparse values)", error);
    if (!values) return Error{error};
    const size_t typeBytes = componentBytes(a.componentType);
    for (size_t k = 0; k < count; ++k) {
        const double index = loadComponent(indices + k * indexBytes, indexType, false);
        if (!(index < double(out.count)))
            return Error{what + ": sparse index " + std::to_string(uint64_t(index)) + " (entry " + std::to_string(k) +
                         ") out of range (the accessor has " + std::to_string(out.count) + " elements)"};
        for (int j = 0; j < out.components; ++j)
            out.values[size_t(index) * out.components + j] =
                loadComponent(values + k * elementBytes + j * typeBytes, a.componentType, normalize);
    }
    return {};
}

std::string allowedTypes(const AccessorRule& rule) {
    std::string s;
    for (int t : rule.componentTypes) {
        if (!s.empty()) s += ", ";
        s += (rule.normalizedIntegers && t != TINYGLTF_COMPONENT_TYPE_FLOAT ? "normalized " : "") + componentName(t);
    }
    return s;
}

// The accessor's type and component type against the rule.
Status checkTypes(const tinygltf::Accessor& a, const AccessorRule& rule, const std::string& what) {
    const int components = componentsOf(a.type);
    bool componentsOk = false;
    for (int c : rule.components) componentsOk |= c == components;
    if (!componentsOk) {
        std::string allowed;
        for (int c : rule.components) allowed += std::string(allowed.empty() ? "" : " or ") + (c == 1 ? "SCALAR" : "VEC" + std::to_string(c));
        return Error{what + ": element type " + (components ? (components == 1 ? "SCALAR" : "VEC" + std::to_string(components)) : "MAT") +
                     " (expected " + allowed + ")"};
    }
    bool typeOk = false;
    for (int t : rule.componentTypes) typeOk |= t == a.componentType;
    const bool isInteger = a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    if (!typeOk || (rule.normalizedIntegers && isInteger && !a.normalized))
        return Error{what + ": component type " + (a.normalized ? "normalized " : "") + componentName(a.componentType) +
                     " (expected " + allowedTypes(rule) + ")"};
    return {};
}

} // namespace

Result<AccessorValues> decodeAccessor(const tinygltf::Model& model, int index, const AccessorRule& rule,
                                      const std::string& context, size_t sizeBound) {
    if (index < 0 || size_t(index) >= model.accessors.size())
        return Error{context + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                     std::to_string(model.accessors.size()) + ")"};
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    const std::string what = "accessor " + std::to_string(index) + " (" + context + ")";
    if (Status s = checkTypes(a, rule, what); !s) return s.error();
    AccessorValues out;
    out.components = componentsOf(a.type);
    out.count = a.count;
    const size_t typeBytes = componentBytes(a.componentType);
    const size_t elementBytes = typeBytes * size_t(out.components);
    const bool normalize = rule.normalizedIntegers;
    if (a.bufferView < 0) {
        // all zeros, then the sparse values (section 3.6.2.3)
        if (out.count > sizeBound)
            return Error{what + ": " + std::to_string(out.count) + " elements without a buffer view, more than the file can mean"};
        out.values.assign(out.count * size_t(out.components), 0.0);
    } else {
        const tinygltf::BufferView* view =
            size_t(a.bufferView) < model.bufferViews.size() ? &model.bufferViews[size_t(a.bufferView)] : nullptr;
        const size_t stride = view && view->byteStride ? view->byteStride : elementBytes;
        if (stride < elementBytes)
            return Error{what + ": byte stride " + std::to_string(stride) + " is less than the element's " +
                         std::to_string(elementBytes) + " bytes"};
        std::string error;
        const unsigned char* base = viewBytes(model, a.bufferView, a.byteOffset, out.count, stride, elementBytes, what, error);
        if (!base) return Error{error};
        out.values.resize(out.count * size_t(out.components));
        for (size_t i = 0; i < out.count; ++i)
            for (int j = 0; j < out.components; ++j)
                out.values[i * out.components + j] = loadComponent(base + i * stride + j * typeBytes, a.componentType, normalize);
    }
    if (a.sparse.isSparse)
        if (Status s = applySparse(model, a, elementBytes, normalize, what, out); !s) return s.error();
    if (rule.finite)
        for (size_t i = 0; i < out.values.size(); ++i)
            if (!std::isfinite(out.values[i]))
                return Error{what + ": non-finite value at element " + std::to_string(i / out.components)};
    return out;
}

} // namespace quintess::mesh
