// --strict and --weld, and the repair report, of the commands that build patches from a mesh.
#include <cstdio>

#include "commands.h"

namespace quintess::cli {

void addMeshInputOptions(CLI::App* cmd, MeshInputArgs& args) {
    cmd->add_flag("--strict", args.strict,
                  "Reject defects instead of repairing them (duplicate, degenerate or flipped faces, "
                  "non-manifold edges and vertices, bad or folding file normals, unknown PLY header lines)");
    cmd->add_option("--weld", args.weld,
                    "Weld vertices closer than EPS times the bounding-box diagonal (default 0: only "
                    "vertices at the same position)")
        ->check(CLI::Range(0.0, 1.0));
}

MeshInputOptions meshInputOptions(const MeshInputArgs& args, NormalMode normals) {
    MeshInputOptions options;
    options.strict = args.strict;
    options.weld = args.weld;
    options.normals = normals;
    return options;
}

void printMeshWarnings(const std::string& command, const MeshInputReport& report) {
    for (const std::string& w : report.warnings) std::fprintf(stderr, "quintess %s: warning: %s\n", command.c_str(), w.c_str());
}

} // namespace quintess::cli
