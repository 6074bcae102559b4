// quintess g1 MESH -o PATCHES [--normals auto|file|angle|area|loop|sphere] [--crease-angle DEG]
//                             [--x-tolerance RAD] [--tangent-lengths auto|arc|fitted]
//                             [--part-faces N] [--threads N] [--strict] [--weld EPS]
//   builds G1 quintic triangle patches (host/include/quintess/g1_quintic.h); patch p is the
//   p-th triangle after triangulation of MESH and its repair (quintess/mesh_repair.h; none with
//   --strict), whose summary is a second line of output.
// quintess check PATCHES [--json] for QuinticTriangle tables: checkG1Patches below. The JSON keys
// are an interchange contract: g1_max_angle_rad, c0_max_gap, interp_max_error,
// normal_max_angle_rad, g1_residual, x_vertices, max_excursion (the keys), then
// surface_excursion (an extension).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"

namespace quintess::cli {

namespace {
// quintess g1 warns above this max excursion (edge lengths); the test meshes stay below 0.75
constexpr double kExcursionWarning = 2.0;
} // namespace

void addG1Command(CLI::App& app, int& exitCode) {
    struct Args {
        std::string mesh, output, normals = "auto", tangentLengths = "auto", construction = "global";
        double creaseAngle = -1.0;
        double xTolerance = G1Options{}.xVertexTolerance;
        uint32_t partFaces = G1Options{}.partFaces;
        int threads = 0;
    };
    auto args = std::make_shared<Args>();
    auto input = std::make_shared<MeshInputArgs>();
    CLI::App* cmd = app.add_subcommand("g1", "Build G1 quintic triangle patches from a triangle mesh");
    cmd->add_option("MESH", args->mesh, "Mesh file (OBJ, OFF, PLY, STL, glTF 2.0 .gltf/.glb)")->required();
    cmd->add_option("-o,--output", args->output, "Patch file to write")->required();
    cmd->add_option("--construction", args->construction,
                    "global (quintic triangles, one constrained solve for the whole mesh; default) or "
                    "local (split-twist Gregory triangles: each from its neighbourhood, no solve)");
    cmd->add_option("--normals", args->normals,
                    "Vertex normals: auto (file if present, else angle), file, angle, area, loop, sphere");
    cmd->add_option("--crease-angle", args->creaseAngle,
                    "Dihedral angle (degrees) above which an edge is a C0 crease; default: none");
    cmd->add_option("--x-tolerance", args->xTolerance,
                    "Snap edge-end cross tangents within this angle (radians) of opposite to "
                    "exactly opposite (nearly-X vertices); default 0.2")
        ->check(CLI::Range(0.0, 1.5));
    cmd->add_option("--tangent-lengths", args->tangentLengths,
                    "Tangent point lengths: auto (fitted for estimated normals, arc for file and "
                    "sphere normals), arc (reproduce circular arcs), fitted (arc, corrected towards "
                    "sphere-exact normals at near-umbilic vertices)");
    cmd->add_option("--part-faces", args->partFaces,
                    "Solve meshes of more than 3 times this many triangles in parts of about this "
                    "many (linear time; 0: always one solve); default " +
                        std::to_string(G1Options{}.partFaces))
        ->check(CLI::Range(0u, 1u << 30));
    cmd->add_option("--threads", args->threads, "Threads solving the parts (0: all cores); default 0")
        ->check(CLI::Range(0, 1024));
    addMeshInputOptions(cmd, *input);
    cmd->callback([args, input, &exitCode] {
        Result<NormalMode> normals = parseOption(parseNormalMode, "--normals", args->normals);
        if (!normals) { exitCode = fail("g1", normals.error().message); return; }
        Result<TangentLengths> lengths = parseOption(parseTangentLengths, "--tangent-lengths", args->tangentLengths);
        if (!lengths) { exitCode = fail("g1", lengths.error().message); return; }
        Result<G1Construction> construction = parseOption(parseG1Construction, "--construction", args->construction);
        if (!construction) { exitCode = fail("g1", construction.error().message); return; }
        MeshInputReport inputReport;
        Result<TriangleMesh> mesh = loadMesh(args->mesh, meshInputOptions(*input, *normals), &inputReport);
        printMeshWarnings("g1", inputReport);
        if (!mesh) { exitCode = fail("g1", mesh.error().message); return; }
        const std::string repaired = repairSummary(inputReport.repair);
        G1Options options;
        options.construction = *construction;
        options.normals = *normals;
        options.creaseAngleDegrees = args->creaseAngle;
        options.xVertexTolerance = args->xTolerance;
        options.tangentLengths = *lengths;
        options.partFaces = args->partFaces;
        options.threads = args->threads;
        if (isatty(STDERR_FILENO)) {
            options.progress = [](const char* stage, double fraction) {
                std::fprintf(stderr, "\rquintess g1: %-12s %3d%%", stage, int(100.0 * fraction));
                std::fflush(stderr);
            };
        }
        G1BuildReport report;
        Result<PatchTable> table = buildG1Patches(*mesh, options, &report);
        if (options.progress) std::fprintf(stderr, "\r%40s\r", "");
        if (!table && !repaired.empty()) std::fprintf(stderr, "quintess g1: %s\n", repaired.c_str());
        if (!table) { exitCode = fail("g1", table.error().message); return; }
        Status written = writePatchFile(*table, args->output);
        if (!written) { exitCode = fail("g1", written.error().message); return; }
        std::printf("wrote %u patches to %s: %u unknowns, %u equations, %u X vertices, "
                    "G1 residual %.2e, max excursion %.3f",
                    table->patchCount(), args->output.c_str(), report.unknowns, report.equations,
                    report.xVertices, report.g1Residual, report.maxExcursion);
        std::printf(", %s construction", g1ConstructionName(options.construction));
        // (only when it happened: the line above is what scripts have parsed so far)
        if (report.solveParts > 1) std::printf(", solved in %u parts", report.solveParts);
        if (report.tiltedNormals)
            std::printf(", %u vertex normals tilted so that no triangle faces away from them",
                        report.tiltedNormals);
        if (report.creaseKinks)
            std::printf(", %u crease vertices given one normal (kinked creases)", report.creaseKinks);
        if (report.spreadFans)
            std::printf(", %u vertex fans with tangents spread out", report.spreadFans);
        if (report.foldedVertices)
            std::fprintf(stderr,
                         "quintess g1: warning: %u vertices (the first: vertex %u) have fans folded over "
                         "themselves, which no normal faces: their tangents are spread out around the "
                         "estimated normal, so the patches twist there (see quintess check)\n",
                         report.foldedVertices, report.firstFoldedVertex);
        std::printf("\n");
        if (!repaired.empty()) std::printf("%s\n", repaired.c_str());
        // Far-flung control points are legal (the surface is still G1) but rarely what the user
        // wants; they come from needle and cap triangles and folds (docs/CONCEPTS.md)
        if (report.maxExcursion > kExcursionWarning) {
            const auto& tri = mesh->triangles[report.maxExcursionPatch];
            std::fprintf(stderr,
                         "quintess g1: warning: patch %u (vertices %u %u %u) has a control point %.1f edge "
                         "lengths from its triangle (a fold, a cone tip, or needle or cap triangles nearby)\n",
                         report.maxExcursionPatch, tri[0], tri[1], tri[2], report.maxExcursion);
        }
        exitCode = 0;
    });
}

int checkG1Patches(const PatchTable& table, bool json, nlohmann::ordered_json& j) {
    const G1CheckReport r = checkG1Table(table);
    {
        j["g1_max_angle_rad"] = r.g1MaxAngleRad;
        j["c0_max_gap"] = r.c0MaxGap;
        j["interp_max_error"] = r.interpMaxError;
        j["normal_max_angle_rad"] = r.normalMaxAngleRad;
        j["g1_residual"] = r.g1Residual;
        j["x_vertices"] = r.xVertices;
        j["max_excursion"] = r.maxExcursion;
        j["surface_excursion"] = r.surfaceExcursion;
    }
    if (json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::printf("%s: %u\n", table.type == PatchType::GregoryTriangle ? "G1 Gregory triangle patches (local construction)"
                                                                  : "G1 quintic triangle patches",
                table.patchCount());
    std::printf("  %-22s %.3e   (max angle between normals across interior edges)\n",
                "g1_max_angle_rad", r.g1MaxAngleRad);
    std::printf("  %-22s %.3e   (relative to the bounding box diagonal)\n", "c0_max_gap", r.c0MaxGap);
    std::printf("  %-22s %.3e   (relative to the bounding box diagonal)\n", "interp_max_error",
                r.interpMaxError);
    std::printf("  %-22s %.3e   (corner normals vs the given normals)\n", "normal_max_angle_rad",
                r.normalMaxAngleRad);
    std::printf("  %-22s %.3e   (relative residual of the G1 equations)\n", "g1_residual", r.g1Residual);
    std::printf("  %-22s %u\n", "x_vertices", r.xVertices);
    std::printf("  %-22s %.3f       (control points from the flat triangle / longest edge)\n",
                "max_excursion", r.maxExcursion);
    std::printf("  %-22s %.3f       (the surface from the flat triangle / longest edge)\n",
                "surface_excursion", r.surfaceExcursion);
    return 0;
}

} // namespace quintess::cli
