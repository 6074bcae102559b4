// Patch file reader and writer. Format (docs/FORMATS.md): little-endian, a 16-byte header
// ("QUINTESS", u32 version, u32 section count), then tagged sections, each
// (char tag[4], u32 zero, u64 byte length, payload padded to 8 bytes). Readers skip sections
// they do not know, so later versions can add sections without breaking older readers.
#include <cstring>

#include "io/file_io.h"
#include "quintess/patch_table.h"

namespace quintess {
namespace {

constexpr char kMagic[8] = {'Q', 'U', 'I', 'N', 'T', 'E', 'S', 'S'};
constexpr uint32_t kVersion = 1;

struct HeadSection {
    uint32_t type, patchCount, pointsPerPatch, controlPointCount;
    uint32_t rows, cols, endU, endV;
};

class Writer {
public:
    template <class T> void pod(const T& v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
    void section(const char tag[4], const void* data, uint64_t size) {
        bytes.append(tag, 4);
        pod(uint32_t(0));
        pod(size);
        bytes.append(static_cast<const char*>(data), size_t(size));
        bytes.append(size_t((8 - size % 8) % 8), '\0');
        ++sections;
    }
    template <class T> void vec(const char tag[4], const std::vector<T>& v) {
        if (!v.empty()) section(tag, v.data(), v.size() * sizeof(T));
    }
    std::string bytes;
    uint32_t sections = 0;
};

// ATTR: u32 attribute count, u32 0, then per attribute u32 components, u32 name bytes,
// u64 value count, the name zero-padded to a multiple of 8, the f64 values.
std::string attributeSection(const std::vector<PatchAttribute>& attributes) {
    Writer w;
    w.pod(uint32_t(attributes.size()));
    w.pod(uint32_t(0));
    for (const PatchAttribute& a : attributes) {
        w.pod(a.components);
        w.pod(uint32_t(a.name.size()));
        w.pod(uint64_t(a.values.size()));
        w.bytes += a.name;
        w.bytes.append((8 - a.name.size() % 8) % 8, '\0');
        w.bytes.append(reinterpret_cast<const char*>(a.values.data()), a.values.size() * sizeof(double));
    }
    return std::move(w.bytes);
}

// Parses an ATTR payload; every length is checked against the bytes present before allocating.
Result<std::vector<PatchAttribute>> parseAttributeSection(std::string_view b) {
    std::vector<PatchAttribute> out;
    size_t pos = 8;
    if (b.size() < 8) return Error{"section ATTR is truncated"};
    uint32_t count;
    std::memcpy(&count, b.data(), 4);
    if (count > b.size() / 16) return Error{"section ATTR: " + std::to_string(count) + " attributes cannot fit in it"};
    for (uint32_t i = 0; i < count; ++i) {
        const std::string where = "section ATTR: attribute " + std::to_string(i);
        if (b.size() - pos < 16) return Error{where + " is truncated"};
        uint32_t components, nameBytes;
        uint64_t valueCount;
        std::memcpy(&components, b.data() + pos, 4);
        std::memcpy(&nameBytes, b.data() + pos + 4, 4);
        std::memcpy(&valueCount, b.data() + pos + 8, 8);
        pos += 16;
        const size_t paddedName = (size_t(nameBytes) + 7) / 8 * 8;
        if (nameBytes > 255 || paddedName > b.size() - pos) return Error{where + ": bad name length " + std::to_string(nameBytes)};
        PatchAttribute a;
        a.name.assign(b.data() + pos, nameBytes);
        a.components = components;
        pos += paddedName;
        if (valueCount > (b.size() - pos) / sizeof(double))
            return Error{where + " '" + a.name + "': " + std::to_string(valueCount) + " values run past the section"};
        a.values.resize(size_t(valueCount));
        if (valueCount > 0) std::memcpy(a.values.data(), b.data() + pos, size_t(valueCount) * sizeof(double));
        pos += size_t(valueCount) * sizeof(double);
        out.push_back(std::move(a));
    }
    return out;
}

} // namespace

Status writePatchFile(const PatchTable& t, const std::string& path) {
    if (Status st = validatePatchTable(t); !st) return Error{"cannot write '" + path + "': " + st.error().message};
    Writer w;
    w.bytes.append(kMagic, 8);
    w.pod(kVersion);
    w.pod(uint32_t(0)); // section count, patched below
    const HeadSection head{uint32_t(t.type), t.patchCount(), pointsPerPatch(t.type),
                           uint32_t(t.controlPoints.size()), t.source.rows, t.source.cols,
                           uint32_t(t.source.endU), uint32_t(t.source.endV)};
    w.section("HEAD", &head, sizeof(head));
    w.vec("CPTS", t.controlPoints);
    w.vec("CIDX", t.controlIndices);
    w.vec("EDGE", t.edges);
    w.vec("SPTS", t.source.points);
    w.vec("SWGT", t.source.weights);
    w.vec("SNRM", t.source.cornerNormals);
    w.vec("SCVX", t.source.cornerVertices);
    if (!t.attributes.empty()) {
        const std::string attr = attributeSection(t.attributes);
        w.section("ATTR", attr.data(), attr.size());
    }
    std::memcpy(w.bytes.data() + 12, &w.sections, 4);
    return io::writeFileAtomically(path, w.bytes);
}

Result<PatchTable> readPatchFile(const std::string& path) {
    Result<std::string> data = io::readWholeFile(path);
    if (!data) return data.error();
    return parsePatchFile(*data, path);
}

Result<PatchTable> parsePatchFile(std::string_view b, const std::string& path) {
    auto fail = [&](const std::string& why) { return Error{"'" + path + "': " + why}; };
    if (b.size() < 16 || std::memcmp(b.data(), kMagic, 8) != 0)
        return fail("not a quintess patch file (bad magic)");
    uint32_t version, sectionCount;
    std::memcpy(&version, b.data() + 8, 4);
    std::memcpy(&sectionCount, b.data() + 12, 4);
    if (version != kVersion) return fail("unsupported patch file version " + std::to_string(version));

    PatchTable t;
    bool haveHead = false;
    HeadSection head{};
    size_t pos = 16;
    for (uint32_t s = 0; s < sectionCount; ++s) {
        if (b.size() - pos < 16) return fail("truncated section header at byte " + std::to_string(pos));
        char tag[5] = {};
        std::memcpy(tag, b.data() + pos, 4);
        uint64_t size;
        std::memcpy(&size, b.data() + pos + 8, 8);
        pos += 16;
        // Every length is checked against the bytes actually present before anything is allocated.
        if (size > b.size() - pos) return fail(std::string("section ") + tag + " is truncated");
        const char* payload = b.data() + pos;
        auto load = [&](auto& vec) -> bool {
            using T = typename std::decay_t<decltype(vec)>::value_type;
            if (size % sizeof(T) != 0) return false;
            vec.resize(size_t(size / sizeof(T)));
            if (size > 0) std::memcpy(vec.data(), payload, size_t(size)); // data() may be null

            return true;
        };
        bool good = true;
        const std::string_view name(tag, 4);
        if (name == "HEAD") {
            if (size != sizeof(HeadSection)) good = false;
            else { std::memcpy(&head, payload, sizeof(head)); haveHead = true; }
        } else if (name == "CPTS") good = load(t.controlPoints);
        else if (name == "CIDX") good = load(t.controlIndices);
        else if (name == "EDGE") good = load(t.edges);
        else if (name == "SPTS") good = load(t.source.points);
        else if (name == "SWGT") good = load(t.source.weights);
        else if (name == "SNRM") good = load(t.source.cornerNormals);
        else if (name == "SCVX") good = load(t.source.cornerVertices);
        else if (name == "ATTR") {
            Result<std::vector<PatchAttribute>> attributes = parseAttributeSection(std::string_view(payload, size_t(size)));
            if (!attributes) return fail(attributes.error().message);
            t.attributes = std::move(*attributes);
        }
        if (!good) return fail(std::string("section ") + tag + " has a bad size (" + std::to_string(size) + " bytes)");
        pos += size_t(size);
        pos += std::min(size_t((8 - size % 8) % 8), b.size() - pos);
    }
    if (!haveHead) return fail("missing HEAD section");
    if (head.type < 1 || head.type > 4) return fail("unknown patch type " + std::to_string(head.type));
    t.type = PatchType(head.type);
    if (head.pointsPerPatch != pointsPerPatch(t.type)) return fail("HEAD: wrong points per patch");
    if (head.endU > 2 || head.endV > 2) return fail("HEAD: unknown end condition");
    t.source.rows = head.rows;
    t.source.cols = head.cols;
    t.source.endU = EndCondition(head.endU);
    t.source.endV = EndCondition(head.endV);
    if (t.controlPoints.size() != head.controlPointCount)
        return fail("CPTS holds " + std::to_string(t.controlPoints.size()) + " points, HEAD says " +
                    std::to_string(head.controlPointCount));
    if (t.patchCount() != head.patchCount || t.controlIndices.size() % head.pointsPerPatch != 0)
        return fail("CIDX holds " + std::to_string(t.controlIndices.size()) + " indices, HEAD says " +
                    std::to_string(head.patchCount) + " patches");
    if (Status st = validatePatchTable(t); !st) return fail(st.error().message);
    return t;
}

} // namespace quintess
