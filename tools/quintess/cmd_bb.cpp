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
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "quintess/bb_spline.h"

namespace quintess::cli {
namespace {

using nlohmann::json;

struct BBArgs {
    std::string input, output;
    bool allowNonPositive = false;
};


int runBB(const BBArgs& a) {
    Result<BBSplineInput> in = readBBSplineJson(a.input);
    if (!in) return fail("bb", in.error().message);
    const BBSplineOptions options = BBSplineOptions{}.setAllowNonPositiveDenominator(a.allowNonPositive);
    Result<BBSpline> s = buildBBSpline(*in, options);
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

int checkBBPatches(const PatchTable& table, bool json, nlohmann::ordered_json& j) {
    Result<BBCheckReport> r = checkBBSpline(table);
    if (!r) return fail("check", r.error().message);
    {
        j["interp_max_error"] = r->interpMaxError;
        j["c0_max_jump"] = r->c0MaxJump;
        j["c1_max_jump"] = r->c1MaxJump;
        j["c2_max_jump"] = r->c2MaxJump;
        j["min_denominator"] = r->minDenominator;
    }
    if (json) {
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
