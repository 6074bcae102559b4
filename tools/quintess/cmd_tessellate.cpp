// quintess tessellate PATCHES (--level N | --adaptive PIXELS [--camera ...]) -o OUT.obj|OUT.ply
//
// Tessellates the patches on the GPU (vk_tessellation.h: the same pipelines a renderer draws
// with, plus a geometry stage that captures the triangles) and writes the mesh with positions
// and normals. The patches share their corner and edge vertices by topology (tessellateToMesh),
// so a closed patch table gives a closed mesh at every level. BB curves are written as line
// segments (OBJ `l`, PLY `edge`).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "commands.h"
#include "quintess/vk_tessellation.h"
#include "../../host/src/io/file_io.h"

namespace quintess::cli {
namespace {

struct TessellateArgs {
    std::string patches, output;
    float level = 0.0f, adaptive = 0.0f;
    std::vector<double> camera; // eye x y z, target x y z
    double fov = 45.0;
    std::vector<uint32_t> viewport = {1024, 1024};
};

std::string toObj(const TessellatedMesh& m, const std::string& what) {
    std::ostringstream out;
    out.precision(9);
    out << "# quintess tessellate: " << what << "\n";
    for (const glm::dvec3& p : m.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    if (!m.lines)
        for (const glm::dvec3& n : m.normals) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    const size_t k = m.lines ? 2 : 3;
    for (size_t i = 0; i + k <= m.indices.size(); i += k) {
        out << (m.lines ? 'l' : 'f');
        for (size_t j = 0; j < k; ++j) {
            const uint32_t v = m.indices[i + j] + 1;
            out << ' ' << v;
            if (!m.lines) out << "//" << v;
        }
        out << '\n';
    }
    return out.str();
}

std::string toPly(const TessellatedMesh& m, const std::string& what) {
    std::ostringstream out;
    out.precision(9);
    const size_t k = m.lines ? 2 : 3;
    out << "ply\nformat ascii 1.0\ncomment quintess tessellate: " << what << "\nelement vertex "
        << m.positions.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (!m.lines) out << "property float nx\nproperty float ny\nproperty float nz\n";
    if (m.lines)
        out << "element edge " << m.indices.size() / 2 << "\nproperty int vertex1\nproperty int vertex2\n";
    else
        out << "element face " << m.indices.size() / 3 << "\nproperty list uchar int vertex_indices\n";
    out << "end_header\n";
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const glm::dvec3& p = m.positions[i];
        out << p.x << ' ' << p.y << ' ' << p.z;
        if (!m.lines) out << ' ' << m.normals[i].x << ' ' << m.normals[i].y << ' ' << m.normals[i].z;
        out << '\n';
    }
    for (size_t i = 0; i + k <= m.indices.size(); i += k) {
        if (!m.lines) out << "3";
        for (size_t j = 0; j < k; ++j) out << (j || !m.lines ? " " : "") << m.indices[i + j];
        out << '\n';
    }
    return out.str();
}

// Host memory a uniform level needs, about: the captured primitives (160 bytes each) and the
// shared mesh with its edge maps, ~400 bytes per triangle (fandisk at level 16: 5.6M triangles,
// 1.8 GB peak). Fractional odd spacing rounds the level up to the next odd integer.
double hostBytesForLevel(const PatchTable& table, double level) {
    const double n = 2.0 * std::ceil((level - 1.0) / 2.0) + 1.0;
    const double perPatch = table.type == PatchType::BBSurface ? 2.0 * n * n : table.type == PatchType::BBCurve ? n : n * n;
    return 400.0 * perPatch * table.patchCount();
}

// MemAvailable of /proc/meminfo in bytes; 0 where unknown.
double availableHostBytes() {
    std::FILE* f = std::fopen("/proc/meminfo", "r");
    if (!f) return 0.0;
    char line[256];
    double kib = 0.0;
    while (std::fgets(line, sizeof line, f))
        if (std::sscanf(line, "MemAvailable: %lf kB", &kib) == 1) break;
    std::fclose(f);
    return kib * 1024.0;
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int runTessellate(const TessellateArgs& a) {
    const bool obj = endsWith(a.output, ".obj"), ply = endsWith(a.output, ".ply");
    if (!obj && !ply) return fail("tessellate", "output '" + a.output + "' must end in .obj or .ply");
    if ((a.level > 0) == (a.adaptive > 0)) return fail("tessellate", "give exactly one of --level N or --adaptive PIXELS");
    if (a.level > 0 && !(a.level >= 1 && a.level <= 64)) return fail("tessellate", "--level must be in [1, 64]");
    if (!a.camera.empty() && a.camera.size() != 6)
        return fail("tessellate", "--camera takes 6 numbers: eye x y z, target x y z");
    if (a.viewport.size() != 2 || a.viewport[0] == 0 || a.viewport[1] == 0)
        return fail("tessellate", "--viewport takes 2 positive numbers: width height");
    Result<PatchTable> table = readPatchFile(a.patches);
    if (!table) return fail("tessellate", table.error().message);
    if (a.level > 0) {
        const double need = hostBytesForLevel(*table, a.level), have = availableHostBytes();
        if (have > 0 && need > have) {
            char msg[256];
            std::snprintf(msg, sizeof msg, "--level %g on %u patches needs about %.1f GiB of host memory, %.1f GiB "
                          "are available", a.level, table->patchCount(), need / 1073741824.0, have / 1073741824.0);
            return fail("tessellate", msg);
        }
    }
    const BoundingBox box = boundingBox(*table);
    const double diag = std::max(box.diagonal(), 1e-30);
    const glm::dvec3 center = 0.5 * (box.min + box.max);
    glm::dvec3 eye = center + glm::normalize(glm::dvec3(1.0, 0.8, 1.3)) * (2.0 * diag);
    glm::dvec3 target = center;
    if (!a.camera.empty()) {
        eye = {a.camera[0], a.camera[1], a.camera[2]};
        target = {a.camera[3], a.camera[4], a.camera[5]};
    }
    const glm::dvec3 forward = glm::normalize(target - eye);
    const glm::dvec3 up = std::abs(forward.z) > 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    const double distance = glm::length(target - eye);
    glm::dmat4 proj = glm::perspectiveRH_ZO(glm::radians(a.fov), double(a.viewport[0]) / a.viewport[1],
                                            std::max(1e-3 * distance, distance - 2.0 * diag), distance + 2.0 * diag);
    proj[1][1] *= -1.0; // Vulkan's clip y points down
    TessellationParams params;
    params.viewProjection = glm::mat4(proj * glm::lookAtRH(eye, target, up));
    params.viewport = {float(a.viewport[0]), float(a.viewport[1])};
    params.uniformLevel = a.level;
    params.adaptivePixels = a.adaptive;

    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext();
    if (!ctx) return fail("tessellate", ctx.error().message);
    TessellationPipelineOptions o;
    o.type = table->type;
    o.capturePrimitives = true;
    Result<GpuTessellator> tess = createGpuTessellator(**ctx, o);
    if (!tess) return fail("tessellate", tess.error().message);
    Result<TessellatedMesh> mesh = tessellateToMesh(**ctx, *tess, *table, params, 1e-6 * diag);
    destroyGpuTessellator(**ctx, *tess);
    if (!mesh) return fail("tessellate", mesh.error().message);
    const size_t prims = mesh->indices.size() / (mesh->lines ? 2 : 3);
    std::ostringstream what;
    what << table->patchCount() << " patches, ";
    if (a.level > 0) what << "level " << a.level;
    else what << "adaptive " << a.adaptive << " px";
    what << ", " << mesh->positions.size() << " vertices, " << prims << (mesh->lines ? " segments" : " triangles")
         << ", device '" << (*ctx)->info.name << "'";
    Status written = io::writeFileAtomically(a.output, obj ? toObj(*mesh, what.str()) : toPly(*mesh, what.str()));
    if (!written) return fail("tessellate", written.error().message);
    std::printf("wrote %s: %s\n", a.output.c_str(), what.str().c_str());
    return std::fflush(stdout) == 0 ? 0 : fail("tessellate", "cannot write to standard output");
}

} // namespace

void addTessellateCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<TessellateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "tessellate", "Tessellate patches on the GPU and write the mesh (positions, normals; vertices shared along patch edges)");
    cmd->add_option("PATCHES", args->patches, "Patch file (from `quintess bb` or `quintess g1`)")->required();
    cmd->add_option("-o,--output", args->output, "OUT.obj or OUT.ply")->required();
    cmd->add_option("--level", args->level, "Uniform tessellation level in [1, 64] (fractional odd spacing)");
    cmd->add_option("--adaptive", args->adaptive,
                    "Adaptive levels: target edge length in pixels, from the projected boundary control "
                    "polygons (crack-free)");
    cmd->add_option("--camera", args->camera, "Eye x y z and target x y z (default: fits the bounding box)")
        ->expected(6);
    cmd->add_option("--fov", args->fov, "Vertical field of view in degrees (default 45)");
    cmd->add_option("--viewport", args->viewport, "Viewport width height in pixels (default 1024 1024)")->expected(2);
    cmd->callback([args, &exitCode] { exitCode = runTessellate(*args); });
}

} // namespace quintess::cli
