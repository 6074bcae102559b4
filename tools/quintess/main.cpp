// quintess: build, check, evaluate and render G1 quintic and rational BB spline patches.
#include <cstdio>
#include <iostream>

#include "commands.h"

namespace quintess::cli {
int fail(const std::string& command, const std::string& message) {
    std::fprintf(stderr, "quintess %s: %s\n", command.c_str(), message.c_str());
    return 2;
}
} // namespace quintess::cli

int main(int argc, char** argv) {
    using namespace quintess::cli;
    CLI::App app{"quintess: smooth surface patches (G1 quintic triangles, C2 rational BB splines) "
                 "from triangle meshes and point grids, evaluated on the CPU and with Vulkan."};
    app.set_version_flag("--version", std::string("quintess ") + QUINTESS_VERSION);
    app.require_subcommand(1);
    int exitCode = 0;
    addInfoCommand(app, exitCode);
    addBBCommand(app, exitCode);
    addG1Command(app, exitCode);
    addAnimateCommand(app, exitCode);
    addEvalCommand(app, exitCode);
    addCheckCommand(app, exitCode);
    addDiffCommand(app, exitCode);
    addRenderCommand(app, exitCode);
    addTessellateCommand(app, exitCode);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    return exitCode;
}
