// quintess bb INPUT.json -o PATCHES [--allow-nonpositive-denominator]
//   INPUT.json: {"kind": "surface", "rows": R, "cols": C, "points": [[x,y,z], ...],
//                "weights": [...], "u": "natural"|"closed"|"given", "v": ...}
//            or {"kind": "curve", "points": [...], "weights": [...], "end": ...}
//   (weights optional, default 1; points row-major; u along a row, v along a column).
// and the BB half of `quintess check` (checkBBPatches).
//
// Bad input never produces an output file: the patch file is written (atomically) only after
// parsing, validation and the denominator proof have all succeeded.
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "quintess/bb_spline.h"
#include "../../host/src/common/atomic_file.h"

namespace quintess::cli {
namespace {

using nlohmann::json;

struct BBArgs {
    std::string input, output;
    bool allowNonPositive = false;
};

struct BBInput {
    bool curve = false;
    uint32_t rows = 1, cols = 0;
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    EndCondition endU = EndCondition::Natural, endV = EndCondition::Natural;
};

Result<EndCondition> parseEnd(const json& j, const std::string& key) {
    if (!j.is_string()) return Error{"\"" + key + "\" must be \"natural\", \"closed\" or \"given\""};
    const std::string s = j.get<std::string>();
    if (s == "natural") return EndCondition::Natural;
    if (s == "closed") return EndCondition::Closed;
    if (s == "given") return EndCondition::Given;
    return Error{"\"" + key + "\" is \"" + s + "\"; expected \"natural\", \"closed\" or \"given\""};
}

Result<uint32_t> parseCount(const json& j, const std::string& key) {
    // Integral and positive; 1e9 bounds the grid long before memory does.
    if (!j.is_number_integer() || j.get<long long>() < 1 || j.get<long long>() > 1000000000)
        return Error{"\"" + key + "\" must be a positive integer"};
    return uint32_t(j.get<long long>());
}

Result<double> parseNumber(const json& j, const std::string& where) {
    if (!j.is_number()) return Error{where + " is not a number"};
    const double x = j.get<double>();
    if (!std::isfinite(x)) return Error{where + " is not finite"};
    return x;
}

Result<BBInput> parseInput(const std::string& path) {
    Result<std::string> text = detail::readWholeFile(path, size_t(1) << 32);
    if (!text) return text.error();
    auto fail = [&](const std::string& why) { return Error{"'" + path + "': " + why}; };
    json doc;
    try {
        doc = json::parse(*text);
    } catch (const json::exception& e) { // parse_error, and out_of_range for number overflow
        // e.what() names the byte and the reason, e.g. "number overflow parsing '1e999'" (JSON
        // has no NaN or Infinity, so non-finite numbers end up here).
        return fail(std::string("malformed JSON: ") + e.what());
    }
    if (!doc.is_object()) return fail("expected a JSON object");
    if (!doc.contains("kind") || !doc["kind"].is_string())
        return fail("missing \"kind\" (\"surface\" or \"curve\")");
    BBInput in;
    const std::string kind = doc["kind"].get<std::string>();
    if (kind != "surface" && kind != "curve") return fail("\"kind\" is \"" + kind + "\"; expected \"surface\" or \"curve\"");
    in.curve = kind == "curve";
    const std::set<std::string> allowed = in.curve ? std::set<std::string>{"kind", "points", "weights", "end"}
                                                   : std::set<std::string>{"kind", "rows", "cols", "points", "weights", "u", "v"};
    // Unknown keys are errors: a misspelt "weights" would otherwise silently mean all ones.
    for (const auto& item : doc.items())
        if (!allowed.count(item.key())) return fail("unknown key \"" + item.key() + "\" for a " + kind);
    for (const std::string& key : in.curve ? std::vector<std::string>{"points", "end"}
                                           : std::vector<std::string>{"rows", "cols", "points", "u", "v"})
        if (!doc.contains(key)) return fail("missing \"" + key + "\"");

    if (!in.curve) {
        Result<uint32_t> rows = parseCount(doc["rows"], "rows"), cols = parseCount(doc["cols"], "cols");
        if (!rows) return fail(rows.error().message);
        if (!cols) return fail(cols.error().message);
        in.rows = *rows;
        in.cols = *cols;
        Result<EndCondition> u = parseEnd(doc["u"], "u"), v = parseEnd(doc["v"], "v");
        if (!u) return fail(u.error().message);
        if (!v) return fail(v.error().message);
        in.endU = *u;
        in.endV = *v;
    } else {
        Result<EndCondition> e = parseEnd(doc["end"], "end");
        if (!e) return fail(e.error().message);
        in.endU = *e;
    }
    const json& pts = doc["points"];
    if (!pts.is_array()) return fail("\"points\" must be an array of [x, y, z]");
    in.points.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        const std::string where = "points[" + std::to_string(i) + "]";
        if (!pts[i].is_array() || pts[i].size() != 3) return fail(where + " must be [x, y, z]");
        glm::dvec3 p;
        for (int k = 0; k < 3; ++k) {
            Result<double> x = parseNumber(pts[i][k], where + "[" + std::to_string(k) + "]");
            if (!x) return fail(x.error().message);
            p[k] = *x;
        }
        in.points.push_back(p);
    }
    if (doc.contains("weights")) {
        const json& ws = doc["weights"];
        if (!ws.is_array()) return fail("\"weights\" must be an array of numbers");
        for (size_t i = 0; i < ws.size(); ++i) {
            Result<double> x = parseNumber(ws[i], "weights[" + std::to_string(i) + "]");
            if (!x) return fail(x.error().message);
            in.weights.push_back(*x);
        }
    }
    if (in.curve) in.cols = uint32_t(std::min<size_t>(in.points.size(), UINT32_MAX));
    return in;
}

int runBB(const BBArgs& a) {
    Result<BBInput> in = parseInput(a.input);
    if (!in) return fail("bb", in.error().message);
    const BBSplineOptions options = BBSplineOptions{}.setAllowNonPositiveDenominator(a.allowNonPositive);
    Result<BBSpline> s = in->curve
        ? buildBBSplineCurve(in->points, in->weights, in->endU, options)
        : buildBBSplineSurface(in->rows, in->cols, in->points, in->weights, in->endU, in->endV, options);
    if (!s) return fail("bb", "'" + a.input + "': " + s.error().message);
    if (Status st = writePatchFile(s->table, a.output); !st) return fail("bb", st.error().message);
    const PatchTable& t = s->table;
    if (in->curve)
        std::printf("%u curve segments from %u points (end %s)", t.patchCount(), in->cols, endConditionName(in->endU));
    else
        std::printf("%u surface patches from a %u x %u grid (u %s, v %s)", t.patchCount(), in->rows, in->cols,
                    endConditionName(in->endU), endConditionName(in->endV));
    std::printf(", %zu control points; min denominator %.6g (patch %u)\n", t.controlPoints.size(),
                s->minDenominator, s->minDenominatorPatch);
    if (s->unprovenPatches)
        std::fprintf(stderr, "quintess bb: warning: %u patches have a denominator that is not safely positive\n",
                     s->unprovenPatches);
    return 0;
}

} // namespace

void addBBCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<BBArgs>();
    CLI::App* cmd = app.add_subcommand("bb", "Build C2 rational BB spline curve or surface patches (Fang & Zhu)");
    cmd->add_option("INPUT", args->input, "JSON input: kind, points, weights, end conditions")->required();
    cmd->add_option("-o,--output", args->output, "Patch file to write")->required();
    cmd->add_flag("--allow-nonpositive-denominator", args->allowNonPositive,
                  "Build even where a patch denominator cannot be proven positive (poles possible)");
    cmd->callback([args, &exitCode] { exitCode = runBB(*args); });
}

int checkBBPatches(const PatchTable& table, bool json) {
    Result<BBCheckReport> r = checkBBSpline(table);
    if (!r) return fail("check", r.error().message);
    if (json) {
        nlohmann::ordered_json j;
        j["interp_max_error"] = r->interpMaxError;
        j["c0_max_jump"] = r->c0MaxJump;
        j["c1_max_jump"] = r->c1MaxJump;
        j["c2_max_jump"] = r->c2MaxJump;
        j["min_denominator"] = r->minDenominator;
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
    }
    const PatchSource& s = table.source;
    const bool curve = table.type == PatchType::BBCurve;
    if (curve)
        std::printf("BB curve: %u segments, %u points, end %s\n", r->patches, s.cols, endConditionName(s.endU));
    else
        std::printf("BB surface: %u patches, %u x %u grid, u %s, v %s\n", r->patches, s.rows, s.cols,
                    endConditionName(s.endU), endConditionName(s.endV));
    std::printf("  %-34s %.3e  (%u points)\n", "interpolation error (rel. bbox)", r->interpMaxError, r->interpolatedPoints);
    std::printf("  %-34s %.3e  (%u joins)\n", "C0 max jump (rel. bbox)", r->c0MaxJump, r->joins);
    std::printf("  %-34s %.3e\n", "C1 max jump (rel. bbox)", r->c1MaxJump);
    std::printf("  %-34s %.3e\n", "C2 max jump (rel. bbox)", r->c2MaxJump);
    std::printf("  %-34s %.3e\n", "natural end 2nd derivative (rel.)", r->naturalEndMaxSecondDerivative);
    std::printf("  %-34s %.6g\n", "min denominator", r->minDenominator);
    return 0;
}

} // namespace quintess::cli
