// quintess check PATCHES [--json] [--max KEY=VALUE]... [--min KEY=VALUE]...: continuity and
// interpolation report; the metrics depend on the patch family (BB splines: cmd_bb.cpp, G1
// quintic triangles: cmd_g1.cpp). Limits turn the report into a gate for scripts and CI: exit 1
// when a metric is above a --max or below a --min (the report is printed either way), 2 on bad
// input or a limit that names no metric of this patch family.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "commands.h"

namespace quintess::cli {

namespace {

struct Limit {
    std::string key;
    double value = 0.0;
    bool isMax = true;
};

// "KEY=VALUE" of --max (isMax) or --min.
Result<Limit> parseLimit(const std::string& text, bool isMax) {
    const std::string flag = isMax ? "--max" : "--min";
    const size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        return Error{flag + " '" + text + "': expected KEY=VALUE, e.g. " + flag + " g1_max_angle_rad=1e-9"};
    Limit limit;
    limit.key = text.substr(0, eq);
    const std::string number = text.substr(eq + 1);
    char* end = nullptr;
    errno = 0;
    limit.value = std::strtod(number.c_str(), &end);
    if (end != number.c_str() + number.size() || errno == ERANGE || !std::isfinite(limit.value))
        return Error{flag + " '" + text + "': '" + number + "' is not a finite number"};
    limit.isMax = isMax;
    return limit;
}

std::string keysOf(const nlohmann::ordered_json& metrics) {
    std::string keys;
    for (auto it = metrics.begin(); it != metrics.end(); ++it) keys += (keys.empty() ? "" : ", ") + it.key();
    return keys;
}

} // namespace

void addCheckCommand(CLI::App& app, int& exitCode) {
    auto path = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    auto maxima = std::make_shared<std::vector<std::string>>();
    auto minima = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand("check", "Measure continuity and interpolation of a patch file");
    cmd->add_option("PATCHES", *path, "Patch file")->required();
    cmd->add_flag("--json", *json, "Print a JSON object instead of a table");
    cmd->add_option("--max", *maxima,
                    "KEY=VALUE: exit 1 if the metric KEY (a JSON key) is above VALUE (repeatable)");
    cmd->add_option("--min", *minima, "KEY=VALUE: exit 1 if the metric KEY is below VALUE (repeatable)");
    cmd->callback([path, json, maxima, minima, &exitCode] {
        std::vector<Limit> limits;
        for (int pass = 0; pass < 2; ++pass)
            for (const std::string& text : pass == 0 ? *maxima : *minima) {
                Result<Limit> limit = parseLimit(text, pass == 0);
                if (!limit) { exitCode = fail("check", limit.error().message); return; }
                limits.push_back(*limit);
            }
        Result<PatchTable> table = readPatchFile(*path);
        if (!table) { exitCode = fail("check", table.error().message); return; }
        nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
        exitCode = isTrianglePatch(table->type) ? checkG1Patches(*table, *json, metrics)
                                                             : checkBBPatches(*table, *json, metrics);
        if (exitCode != 0) return;
        for (const Limit& l : limits) {
            if (!metrics.contains(l.key) || !metrics[l.key].is_number()) {
                exitCode = fail("check", std::string(l.isMax ? "--max" : "--min") + " " + l.key +
                                             ": no such metric for these patches (metrics: " +
                                             keysOf(metrics) + ")");
                return;
            }
            const double v = metrics[l.key].get<double>();
            const bool violated = l.isMax ? !(v <= l.value) : !(v >= l.value);
            if (violated) {
                std::fprintf(stderr, "quintess check: %s = %.6g is %s the %s %.6g\n", l.key.c_str(), v,
                             l.isMax ? "above" : "below", l.isMax ? "--max" : "--min", l.value);
                exitCode = 1;
            }
        }
    });
}

} // namespace quintess::cli
