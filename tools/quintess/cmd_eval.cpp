// quintess eval PATCHES --coords COORDS [--derivatives 0|1|2] [--attributes] [--device cpu|vulkan]
//
// COORDS: text, one "patch u v" per line (curves: "segment t 0"); blank lines and lines starting
// with '#' are skipped. Output: one line per coordinate, x y z [du dv [duu duv dvv]], then with
// --attributes every attribute's values in the patch file's order, every number printed with
// %.17g so that it round-trips to the same double. --device vulkan evaluates
// with the compute evaluator (float; vk_evaluator.h) on the device QUINTESS_DEVICE selects and
// prints its float results widened to double, in the same format.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "quintess/evaluate.h"
#include "quintess/vk_evaluator.h"
#include "../../host/src/io/file_io.h"

namespace quintess::cli {
namespace {

struct EvalArgs {
    std::string patches, coords, device = "cpu";
    int derivatives = 0;
    bool attributes = false;
};

Result<std::vector<PatchCoord>> readCoords(const std::string& path, const PatchTable& table) {
    Result<std::string> text = io::readWholeFile(path);
    if (!text) return text.error();
    std::vector<PatchCoord> coords;
    std::istringstream in(*text);
    std::string line;
    size_t lineNo = 0;
    const uint32_t patches = table.patchCount();
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        auto where = [&] { return "'" + path + "' line " + std::to_string(lineNo) + ": "; };
        std::istringstream fields(line);
        long long patch;
        double u, v;
        std::string extra;
        if (!(fields >> patch >> u >> v)) return Error{where() + "expected 'patch u v'"};
        if (fields >> extra) return Error{where() + "unexpected '" + extra + "' after 'patch u v'"};
        if (patch < 0 || patch >= patches)
            return Error{where() + "patch " + std::to_string(patch) + " out of range (" +
                         std::to_string(patches) + " patches)"};
        if (!std::isfinite(u) || !std::isfinite(v)) return Error{where() + "u and v must be finite"};
        constexpr double eps = 1e-12;
        const bool triangle = isTrianglePatch(table.type);
        if (u < -eps || v < -eps || u > 1 + eps || v > 1 + eps || (triangle && u + v > 1 + eps))
            return Error{where() + "(u, v) = (" + std::to_string(u) + ", " + std::to_string(v) +
                         ") is outside the patch domain" + (triangle ? " (u, v >= 0, u + v <= 1)" : " [0,1]^2")};
        coords.push_back({uint32_t(patch), u, v});
    }
    return coords;
}

/// What the GPU evaluated: the samples (only the outputs `derivatives` asks for are filled) and,
/// with attributes, every attribute's values per coordinate, attribute after attribute.
struct VulkanResults {
    std::vector<PatchSample> samples;
    std::vector<double> attributes;
    size_t attributeStride = 0; ///< doubles per coordinate in `attributes`
};

Result<VulkanResults> evaluateOnVulkan(const PatchTable& table, const std::vector<PatchCoord>& coords,
                                       int derivatives, bool attributes) {
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext();
    if (!ctx) return Error{"--device vulkan: " + ctx.error().message};
    VulkanContext& c = **ctx;
    Result<GpuEvaluator> evaluator = createGpuEvaluator(c);
    if (!evaluator) return evaluator.error();
    Result<GpuPatchTable> gpuTable = uploadPatchTable(c, table);
    if (!gpuTable) {
        destroyGpuEvaluator(c, *evaluator);
        return gpuTable.error();
    }
    VulkanResults r;
    std::vector<PatchSample>& samples = r.samples;
    samples.resize(coords.size());
    // PatchSample is 7 dvec3s: describe its members as strided double outputs.
    double* base = samples.empty() ? nullptr : &samples[0].position.x;
    const size_t stride = sizeof(PatchSample) / sizeof(double);
    auto at = [&](size_t memberOffset) { return BufferDescriptor{memberOffset / sizeof(double), 3, stride}; };
    EvalOutputs out;
    if (base) {
        out.position = base; out.positionDesc = at(offsetof(PatchSample, position));
        if (derivatives >= 1) {
            out.du = base; out.duDesc = at(offsetof(PatchSample, du));
            out.dv = base; out.dvDesc = at(offsetof(PatchSample, dv));
        }
        if (derivatives >= 2) {
            out.duu = base; out.duuDesc = at(offsetof(PatchSample, duu));
            out.duv = base; out.duvDesc = at(offsetof(PatchSample, duv));
            out.dvv = base; out.dvvDesc = at(offsetof(PatchSample, dvv));
        }
    }
    std::vector<AttributeOutput> attributeOutputs;
    for (uint32_t k = 0; attributes && k < table.attributes.size(); ++k) {
        attributeOutputs.push_back({k, nullptr, {r.attributeStride, table.attributes[k].components, 0}});
        r.attributeStride += table.attributes[k].components;
    }
    r.attributes.resize(coords.size() * r.attributeStride);
    for (AttributeOutput& o : attributeOutputs) {
        o.buffer = r.attributes.empty() ? nullptr : r.attributes.data();
        o.desc.stride = r.attributeStride;
    }
    // The evaluator takes at most kMaxGpuAttributeOutputs at once.
    Status s;
    for (size_t first = 0; s && (first == 0 || first < attributeOutputs.size()); first += kMaxGpuAttributeOutputs) {
        EvalOutputs batch = first == 0 ? out : EvalOutputs{};
        batch.attributes = attributeOutputs.data() + first;
        batch.attributeCount = std::min<size_t>(kMaxGpuAttributeOutputs, attributeOutputs.size() - first);
        s = evaluatePatchesGpu(c, *evaluator, *gpuTable, coords.data(), coords.size(), batch);
    }
    destroyGpuPatchTable(c, *gpuTable);
    destroyGpuEvaluator(c, *evaluator);
    if (!s) return s.error();
    return r;
}

int runEval(const EvalArgs& a) {
    Result<PatchTable> table = readPatchFile(a.patches);
    if (!table) return fail("eval", table.error().message);
    Result<std::vector<PatchCoord>> coords = readCoords(a.coords, *table);
    if (!coords) return fail("eval", coords.error().message);
    std::string out;
    char buf[32];
    auto num = [&](double x) {
        std::snprintf(buf, sizeof(buf), "%.17g", x);
        if (!out.empty() && out.back() != '\n') out += ' ';
        out += buf;
    };
    auto vec = [&](const glm::dvec3& p) { num(p.x); num(p.y); num(p.z); };
    VulkanResults gpu;
    if (a.device == "vulkan") {
        Result<VulkanResults> r = evaluateOnVulkan(*table, *coords, a.derivatives, a.attributes);
        if (!r) return fail("eval", r.error().message);
        gpu = std::move(r).value();
    }
    for (size_t i = 0; i < coords->size(); ++i) {
        const PatchSample s = a.device == "vulkan" ? gpu.samples[i] : evaluatePatch(*table, (*coords)[i], a.derivatives);
        vec(s.position);
        if (a.derivatives >= 1) { vec(s.du); vec(s.dv); }
        if (a.derivatives >= 2) { vec(s.duu); vec(s.duv); vec(s.dvv); }
        if (a.attributes && a.device == "vulkan")
            for (size_t c = 0; c < gpu.attributeStride; ++c) num(gpu.attributes[i * gpu.attributeStride + c]);
        for (uint32_t k = 0; a.attributes && a.device != "vulkan" && k < table->attributes.size(); ++k) {
            double values[4];
            evaluateAttribute(*table, k, (*coords)[i], values);
            for (uint32_t c = 0; c < table->attributes[k].components; ++c) num(values[c]);
        }
        out += '\n';
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : fail("eval", "cannot write to standard output");
}

} // namespace

void addEvalCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<EvalArgs>();
    CLI::App* cmd = app.add_subcommand("eval", "Evaluate patches at patch coordinates");
    cmd->add_option("PATCHES", args->patches, "Patch file (from `quintess bb` or `quintess g1`)")->required();
    cmd->add_option("--coords", args->coords, "Text file, one 'patch u v' per line (curves: 'segment t 0')")->required();
    cmd->add_option("--derivatives", args->derivatives, "0: x y z; 1: also du dv; 2: also duu duv dvv")
        ->check(CLI::Range(0, 2));
    cmd->add_flag("--attributes", args->attributes,
                  "Append each attribute's values (texture coordinates, colours; all of them, in the patch file's "
                  "order) after the position and derivative columns");
    cmd->add_option("--device", args->device,
                    "Evaluator: cpu (double precision reference) or vulkan (compute shader, float; "
                    "device from env QUINTESS_DEVICE, see `quintess info`)")
        ->check(CLI::IsMember({"cpu", "vulkan"}));
    cmd->callback([args, &exitCode] { exitCode = runEval(*args); });
}

} // namespace quintess::cli
