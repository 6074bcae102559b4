// The `quintess` command-line tool: one binary, one file per subcommand.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "quintess/g1_quintic.h"
#include "quintess/load_patches.h"
#include "quintess/mesh.h"
#include "quintess/patch_table.h"
#include "quintess/pose_plan.h"

namespace quintess::cli {

/// Each subcommand adds itself to the app; its callback sets `exitCode`.
void addInfoCommand(CLI::App& app, int& exitCode);
void addEvalCommand(CLI::App& app, int& exitCode);
void addCheckCommand(CLI::App& app, int& exitCode);
void addBBCommand(CLI::App& app, int& exitCode);
void addG1Command(CLI::App& app, int& exitCode);
void addAnimateCommand(CLI::App& app, int& exitCode);
void addDiffCommand(CLI::App& app, int& exitCode);
void addRenderCommand(CLI::App& app, int& exitCode);
void addTessellateCommand(CLI::App& app, int& exitCode);

/// `quintess check` for each patch family (cmd_bb.cpp, cmd_g1.cpp): prints the report and
/// stores its metrics (the JSON keys) in `metrics`; returns the exit code (0, or 2 on error).
int checkBBPatches(const PatchTable& table, bool json, nlohmann::ordered_json& metrics);
int checkG1Patches(const PatchTable& table, bool json, nlohmann::ordered_json& metrics);

/// One pose of `quintess animate`: poses `pose` into `table` (a copy of the plan's restTable()),
/// sets `gpuMicroseconds` where a GPU measured the construction.
using PoseUpdate = std::function<Status(const TriangleMesh& pose, PatchTable& table, PoseReport& report,
                                        double& gpuMicroseconds)>;
/// `quintess animate --device vulkan`: the compute construction of `plan` on the Vulkan device,
/// read back (cmd_animate_vulkan.cpp).
Result<PoseUpdate> vulkanPoseUpdate(const PosePlan& plan);

/// --strict and --weld (mesh_input.cpp), for the commands that build patches from a mesh.
struct MeshInputArgs {
    bool strict = false;
    double weld = 0.0;
};
void addMeshInputOptions(CLI::App* cmd, MeshInputArgs& args);
/// The library's options for a mesh input read with `args`, for patches using `normals`.
MeshInputOptions meshInputOptions(const MeshInputArgs& args, NormalMode normals);
/// The reader's and the repair's warnings, one "quintess <command>: warning: ..." line each.
void printMeshWarnings(const std::string& command, const MeshInputReport& report);

/// Prints "quintess <command>: <message>" to stderr and returns 2 (bad input / usage) .
int fail(const std::string& command, const std::string& message);

/// An option's value read by the library's parser of that option, the one list of the values it
/// accepts; the error is "--flag 'value': " and the parser's message.
template <class T>
Result<T> parseOption(Result<T> (*parse)(std::string_view), const std::string& flag, const std::string& value) {
    Result<T> parsed = parse(value);
    if (!parsed) return Error{flag + " '" + value + "': " + parsed.error().message};
    return parsed;
}

} // namespace quintess::cli
