// quintess check PATCHES [--json]: continuity and interpolation report; the metrics depend on
// the patch family (BB splines: cmd_bb.cpp, G1 quintic triangles: cmd_g1.cpp).
#include "commands.h"

namespace quintess::cli {

void addCheckCommand(CLI::App& app, int& exitCode) {
    auto path = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("check", "Measure continuity and interpolation of a patch file");
    cmd->add_option("PATCHES", *path, "Patch file")->required();
    cmd->add_flag("--json", *json, "Print a JSON object instead of a table");
    cmd->callback([path, json, &exitCode] {
        Result<PatchTable> table = readPatchFile(*path);
        if (!table) { exitCode = fail("check", table.error().message); return; }
        exitCode = table->type == PatchType::QuinticTriangle ? checkG1Patches(*table, *json)
                                                             : checkBBPatches(*table, *json);
    });
}

} // namespace quintess::cli
