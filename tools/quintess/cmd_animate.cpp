// quintess animate REST POSE... -o PATTERN [--construction local|global] [--device cpu|vulkan]
//                  [--normals MODE] [--crease-angle DEG] [--tangent-lengths MODE] [--strict] [--weld EPS]
//   plans the construction once from REST (quintess/pose_plan.h) and writes one patch file per
//   POSE to PATTERN (a printf pattern with one integer conversion, numbered from 0 in argument
//   order), printing one line per pose with its update time (and with --device vulkan the GPU
//   time of the compute construction, cmd_animate_vulkan.cpp). A pose that fails (unreadable,
//   other vertex count or triangles, non-finite positions) is reported and not written; the
//   others are, and the exit status is then 2. Unless --strict, REST is repaired (quintess/mesh_repair.h)
//   and every pose gets the same repair (applyRepair: poses have REST's vertices and triangles as
//   read, before the repair).
#include <cctype>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "commands.h"
#include "quintess/mesh.h"
#include "quintess/pose_plan.h"

namespace quintess::cli {

namespace {

// The file name of pose `index`, when `pattern` has exactly one integer conversion (flags and a
// width allowed) and no other conversion but %%; otherwise an error.
Result<std::string> poseFileName(const std::string& pattern, uint32_t index) {
    int conversions = 0;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        size_t j = i + 1;
        while (j < pattern.size() && std::string("-+ #0").find(pattern[j]) != std::string::npos) ++j;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
        if (j >= pattern.size() || std::string("diu").find(pattern[j]) == std::string::npos)
            return Error{"output pattern '" + pattern + "': only one integer conversion (%d, %u, %03d, ...) is allowed"};
        ++conversions;
        i = j;
    }
    if (conversions != 1)
        return Error{"output pattern '" + pattern + "' must contain exactly one integer conversion such as %03d (has " +
                     std::to_string(conversions) + ")"};
    std::vector<char> name(pattern.size() + 32);
    std::snprintf(name.data(), name.size(), pattern.c_str(), int(index));
    return std::string(name.data());
}

// How each pose is read: as REST was, and then given REST's repair.
struct PoseInput {
    bool strict = false;
    const RepairReport* repair = nullptr;
    const TriangleMesh* repairedRest = nullptr;
};

// Poses every POSE with `update` and writes its patch file; returns the exit code.
int animatePoses(const PosePlan& plan, const PoseInput& input, const std::vector<std::string>& poses,
                 const std::string& pattern, const PoseUpdate& update) {
    PatchTable table = plan.restTable();
    bool failed = false;
    for (uint32_t i = 0; i < poses.size(); ++i) {
        const std::string& path = poses[i];
        Result<TriangleMesh> pose = readMesh(path, MeshReadOptions{input.strict, nullptr});
        if (pose && !input.strict) pose = applyRepair(*input.repair, *input.repairedRest, *pose);
        Status ok = pose ? plan.matches(*pose) : Status(pose.error());
        PoseReport report;
        double us = 0.0, gpuUs = -1.0;
        if (ok) {
            const auto start = std::chrono::steady_clock::now();
            ok = update(*pose, table, report, gpuUs);
            us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        }
        const std::string name = *poseFileName(pattern, i);
        if (ok) ok = writePatchFile(table, name);
        if (!ok) {
            fail("animate", "pose " + std::to_string(i) + " (" + path + "): " + ok.error().message);
            failed = true;
            continue;
        }
        std::printf("pose %u: %s -> %s: update %.1f us (%.3f us per face)", i, path.c_str(), name.c_str(), us,
                    us / double(plan.triangleCount()));
        if (gpuUs >= 0.0) std::printf(", GPU %.1f us", gpuUs);
        if (plan.construction() == G1Construction::Global)
            std::printf(", %u iterations, G1 residual %.2e%s", report.iterations, report.g1Residual,
                        report.refactorised ? ", refactorised" : "");
        std::printf("\n");
        if (report.foldedCorners)
            std::fprintf(stderr,
                         "quintess animate: warning: pose %u: %u triangle corners face away from their "
                         "normal (the first at vertex %u): the patches fold over there\n",
                         i, report.foldedCorners, report.firstFoldedVertex);
    }
    return failed ? 2 : 0;
}

} // namespace

void addAnimateCommand(CLI::App& app, int& exitCode) {
    struct Args {
        std::string rest, output, construction = "local", device = "cpu", normals = "auto",
                                  tangentLengths = "auto";
        std::vector<std::string> poses;
        double creaseAngle = -1.0;
    };
    auto args = std::make_shared<Args>();
    auto input = std::make_shared<MeshInputArgs>();
    CLI::App* cmd = app.add_subcommand(
        "animate", "Plan G1 patches once from a rest mesh and pose them for every pose mesh");
    cmd->add_option("REST", args->rest, "Rest mesh (any format g1 reads): every decision is taken here")->required();
    cmd->add_option("POSE", args->poses, "Posed meshes: the rest mesh's vertex count and triangles")->required();
    cmd->add_option("-o,--output", args->output,
                    "Patch file pattern with one integer conversion, e.g. out/f%03d.qtp (poses numbered from 0)")
        ->required();
    cmd->add_option("--construction", args->construction,
                    "local (O(1) per face, no solve; default) or global (one constrained solve per pose)")
        ->check(CLI::IsMember({"local", "global"}));
    cmd->add_option("--device", args->device,
                    "cpu (default) or vulkan (the compute construction, read back; local construction only)")
        ->check(CLI::IsMember({"cpu", "vulkan"}));
    cmd->add_option("--normals", args->normals, "Vertex normals (as quintess g1): auto, file, angle, area, loop, sphere");
    cmd->add_option("--crease-angle", args->creaseAngle,
                    "Dihedral angle (degrees, at the rest pose) above which an edge is a C0 crease; default: none");
    cmd->add_option("--tangent-lengths", args->tangentLengths, "Tangent point lengths (as quintess g1): auto, arc, fitted");
    addMeshInputOptions(cmd, *input);
    cmd->callback([args, input, &exitCode] {
        G1Options options;
        Result<NormalMode> normals = parseNormalMode(args->normals);
        if (!normals) { exitCode = fail("animate", normals.error().message); return; }
        options.normals = *normals;
        Result<TangentLengths> lengths = parseTangentLengths(args->tangentLengths);
        if (!lengths) { exitCode = fail("animate", lengths.error().message); return; }
        options.tangentLengths = *lengths;
        options.creaseAngleDegrees = args->creaseAngle;
        options.construction = args->construction == "global" ? G1Construction::Global : G1Construction::Local;
        Result<std::string> firstName = poseFileName(args->output, 0);
        if (!firstName) { exitCode = fail("animate", firstName.error().message); return; }
        if (args->device == "vulkan" && options.construction != G1Construction::Local) {
            exitCode = fail("animate", "--device vulkan runs the local construction only (--construction local)");
            return;
        }

        MeshInputReport restReport;
        Result<TriangleMesh> rest = loadMesh(args->rest, meshInputOptions(*input, options.normals), &restReport);
        printMeshWarnings("animate", restReport);
        if (!rest) { exitCode = fail("animate", rest.error().message); return; }
        const auto planStart = std::chrono::steady_clock::now();
        Result<PosePlan> plan = PosePlan::create(*rest, options);
        if (!plan) { exitCode = fail("animate", plan.error().message); return; }
        const double planMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - planStart).count();
        std::printf("planned %s construction of %u triangles from %s in %.1f ms\n", args->construction.c_str(),
                    plan->triangleCount(), args->rest.c_str(), planMs);
        if (const std::string repaired = repairSummary(restReport.repair); !repaired.empty())
            std::printf("%s (the same for every pose)\n", repaired.c_str());
        PosePlan& p = *plan;
        PoseUpdate update = [&p](const TriangleMesh& pose, PatchTable& table, PoseReport& report, double&) {
            return p.update(pose.positions, pose.cornerNormals, table, &report);
        };
        if (args->device == "vulkan") {
            Result<PoseUpdate> gpu = vulkanPoseUpdate(p);
            if (!gpu) { exitCode = fail("animate", gpu.error().message); return; }
            update = std::move(*gpu);
        }
        const PoseInput poseInput{input->strict, &restReport.repair, &*rest};
        exitCode = animatePoses(p, poseInput, args->poses, args->output, update);
    });
}

} // namespace quintess::cli
