// quintess tessellate PATCHES (--level N | --adaptive PIXELS [--camera ...]) [--device vulkan|cpu]
//   [--displace HEIGHT.png --displace-scale S [--displace-mid M]] -o OUT.obj|OUT.ply
//
// --device cpu: the CPU reference path (cpu_tessellate.h); --displace on either device.
// Tessellates the patches on the GPU (vk_tessellation.h: the same pipelines a renderer draws
// with, plus a geometry stage that captures the triangles) and writes the mesh with positions
// and normals, and the patch table's texture coordinates ("uv": OBJ `vt`, PLY `s t`) and
// colours ("color": OBJ `v x y z r g b`, PLY `red green blue alpha`). The patches share their
// corner and edge vertices by topology (tessellateToMesh), so a closed patch table gives a
// closed mesh at every level; attributes split a vertex only at their seams. BB curves are written as line
// segments (OBJ `l`, PLY `edge`).
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "commands.h"
#include "cpu_tessellate.h"
#include "quintess/image.h"
#include "quintess/vk_tessellation.h"
#include "../../host/src/io/file_io.h"

namespace quintess::cli {
namespace {

struct TessellateArgs {
    std::string patches, output;
    float level = 0.0f, adaptive = 0.0f, maxLevel = 0.0f;
    std::vector<double> camera; // eye x y z, target x y z
    double fov = 45.0;
    std::vector<uint32_t> viewport = {1024, 1024};
    std::string device = "vulkan", displace;
    double displaceScale = 0.0, displaceMid = 0.5;
};

// The attributes a file can carry: texture coordinates ("uv", 2 components) and colours
// ("color", RGBA) when the patch table has them.
struct WrittenAttributes {
    const TessellatedAttribute* uv = nullptr;
    const TessellatedAttribute* color = nullptr;
};

WrittenAttributes writtenAttributes(const std::vector<TessellatedAttribute>& all) {
    WrittenAttributes w;
    for (const TessellatedAttribute& a : all) {
        if (a.name == "uv" && a.components == 2 && !w.uv) w.uv = &a;
        if (a.name == "color" && a.components >= 3 && !w.color) w.color = &a;
    }
    return w;
}

// Per-vertex output (PLY vertices, OBJ `v` with colours): a mesh vertex is written once per
// distinct combination of the given attributes' entries at it, so it is split only at their seams.
struct SplitVertices {
    std::vector<uint32_t> source;                    // per written vertex: its mesh vertex
    std::vector<std::array<uint32_t, 2>> entries;    // per written vertex: entry of each attribute
    std::vector<uint32_t> indices;                   // per mesh index: its written vertex
};

SplitVertices splitVertices(const TessellatedMesh& m, const std::array<const TessellatedAttribute*, 2>& by) {
    SplitVertices s;
    if (!by[0] && !by[1]) { // nothing to split by: the mesh's own vertices
        s.source.resize(m.positions.size());
        for (uint32_t v = 0; v < s.source.size(); ++v) s.source[v] = v;
        s.entries.assign(s.source.size(), {0u, 0u});
        s.indices = m.indices;
        return s;
    }
    std::map<std::array<uint32_t, 3>, uint32_t> seen; // (mesh vertex, entries) -> written vertex
    for (size_t i = 0; i < m.indices.size(); ++i) {
        const std::array<uint32_t, 2> e = {by[0] ? by[0]->indices[i] : 0u, by[1] ? by[1]->indices[i] : 0u};
        auto [it, inserted] = seen.try_emplace({m.indices[i], e[0], e[1]}, uint32_t(s.source.size()));
        if (inserted) {
            s.source.push_back(m.indices[i]);
            s.entries.push_back(e);
        }
        s.indices.push_back(it->second);
    }
    return s;
}

std::string toObj(const TessellatedMesh& m, const WrittenAttributes& w, const std::string& what) {
    std::ostringstream out;
    out.precision(9);
    out << "# quintess tessellate: " << what << "\n";
    // Colours are per `v` (r g b after x y z); texture coordinates have their own indices.
    const SplitVertices s = splitVertices(m, {w.color, nullptr});
    for (size_t i = 0; i < s.source.size(); ++i) {
        const glm::dvec3& p = m.positions[s.source[i]];
        out << "v " << p.x << ' ' << p.y << ' ' << p.z;
        if (w.color)
            for (int k = 0; k < 3; ++k) out << ' ' << w.color->values[size_t(s.entries[i][0]) * w.color->components + k];
        out << '\n';
    }
    if (w.uv)
        for (size_t i = 0; i + 2 <= w.uv->values.size(); i += 2) out << "vt " << w.uv->values[i] << ' ' << w.uv->values[i + 1] << '\n';
    if (!m.lines)
        for (const glm::dvec3& n : m.normals) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    const size_t k = m.lines ? 2 : 3;
    for (size_t i = 0; i + k <= m.indices.size(); i += k) {
        out << (m.lines ? 'l' : 'f');
        for (size_t j = 0; j < k; ++j) {
            out << ' ' << s.indices[i + j] + 1;
            if (w.uv) out << '/' << w.uv->indices[i + j] + 1;
            if (!m.lines) out << (w.uv ? "/" : "//") << m.indices[i + j] + 1;
        }
        out << '\n';
    }
    return out.str();
}

std::string toPly(const TessellatedMesh& m, const WrittenAttributes& w, const std::string& what) {
    std::ostringstream out;
    out.precision(9);
    const size_t k = m.lines ? 2 : 3;
    const SplitVertices s = splitVertices(m, {w.uv, w.color});
    out << "ply\nformat ascii 1.0\ncomment quintess tessellate: " << what << "\nelement vertex "
        << s.source.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (!m.lines) out << "property float nx\nproperty float ny\nproperty float nz\n";
    if (w.uv) out << "property float s\nproperty float t\n";
    if (w.color) out << "property float red\nproperty float green\nproperty float blue\nproperty float alpha\n";
    if (m.lines)
        out << "element edge " << m.indices.size() / 2 << "\nproperty int vertex1\nproperty int vertex2\n";
    else
        out << "element face " << m.indices.size() / 3 << "\nproperty list uchar int vertex_indices\n";
    out << "end_header\n";
    for (size_t i = 0; i < s.source.size(); ++i) {
        const glm::dvec3& p = m.positions[s.source[i]];
        out << p.x << ' ' << p.y << ' ' << p.z;
        if (!m.lines) {
            const glm::dvec3& n = m.normals[s.source[i]];
            out << ' ' << n.x << ' ' << n.y << ' ' << n.z;
        }
        if (w.uv) out << ' ' << w.uv->values[2 * size_t(s.entries[i][0])] << ' ' << w.uv->values[2 * size_t(s.entries[i][0]) + 1];
        if (w.color) {
            const size_t at = size_t(s.entries[i][1]) * w.color->components;
            for (uint32_t c = 0; c < 4; ++c) out << ' ' << (c < w.color->components ? w.color->values[at + c] : 1.0);
        }
        out << '\n';
    }
    for (size_t i = 0; i + k <= m.indices.size(); i += k) {
        if (!m.lines) out << "3";
        for (size_t j = 0; j < k; ++j) out << (j || !m.lines ? " " : "") << s.indices[i + j];
        out << '\n';
    }
    return out.str();
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Writes the mesh as OBJ or PLY with its attributes; `what` is the comment and summary line.
int writeMesh(const TessellateArgs& a, const PatchTable& table, const TessellatedMesh& mesh, std::ostringstream& what) {
    const std::vector<TessellatedAttribute> attributes = tessellatedAttributes(mesh, table);
    const WrittenAttributes w = writtenAttributes(attributes);
    if (w.uv) what << ", " << w.uv->values.size() / 2 << " texture coordinates";
    const bool obj = endsWith(a.output, ".obj");
    Status written = io::writeFileAtomically(a.output, obj ? toObj(mesh, w, what.str()) : toPly(mesh, w, what.str()));
    if (!written) return fail("tessellate", written.error().message);
    std::printf("wrote %s: %s\n", a.output.c_str(), what.str().c_str());
    return std::fflush(stdout) == 0 ? 0 : fail("tessellate", "cannot write to standard output");
}

// --displace: the height map read into `height` and `d` set to displace by it; nothing without
// --displace.
Status readDisplacement(const TessellateArgs& a, Image& height, Displacement& d) {
    if (a.displace.empty()) return {};
    Result<Image> h = readPng(a.displace);
    if (!h) return Error{"--displace: " + h.error().message};
    height = std::move(*h);
    d = {&height, a.displaceScale, a.displaceMid};
    return {};
}

// --device cpu: the reference path (cpu_tessellate.h), optionally displaced.
int runCpu(const TessellateArgs& a, const PatchTable& table) {
    Image height;
    Displacement d;
    if (Status s = readDisplacement(a, height, d); !s) return fail("tessellate", s.error().message);
    Result<TessellatedMesh> mesh = tessellateOnCpu(table, uint32_t(a.level), a.displace.empty() ? nullptr : &d);
    if (!mesh) return fail("tessellate", mesh.error().message);
    std::ostringstream what;
    what << table.patchCount() << " patches, level " << a.level << ", " << mesh->positions.size() << " vertices, "
         << mesh->indices.size() / (mesh->lines ? 2 : 3) << (mesh->lines ? " segments" : " triangles") << ", device 'cpu'";
    if (!a.displace.empty()) what << ", displaced by " << a.displace << " (scale " << a.displaceScale << ", mid " << a.displaceMid << ")";
    return writeMesh(a, table, *mesh, what);
}

int runTessellate(const TessellateArgs& a) {
    const bool obj = endsWith(a.output, ".obj"), ply = endsWith(a.output, ".ply");
    if (!obj && !ply) return fail("tessellate", "output '" + a.output + "' must end in .obj or .ply");
    if ((a.level > 0) == (a.adaptive > 0)) return fail("tessellate", "give exactly one of --level N or --adaptive PIXELS");
    if (a.level > 0 && !(a.level >= 1 && a.level <= 1008)) return fail("tessellate", "--level must be in [1, 1008]");
    if (!(a.maxLevel == 0 || (a.maxLevel >= 1 && a.maxLevel <= 1008)))
        return fail("tessellate", "--max-level must be in [1, 1008], or 0 for what the view needs");
    if (!a.camera.empty() && a.camera.size() != 6)
        return fail("tessellate", "--camera takes 6 numbers: eye x y z, target x y z");
    if (a.viewport.size() != 2 || a.viewport[0] == 0 || a.viewport[1] == 0)
        return fail("tessellate", "--viewport takes 2 positive numbers: width height");
    if (a.device != "vulkan" && a.device != "cpu")
        return fail("tessellate", "--device '" + a.device + "': expected vulkan or cpu");
    const bool cpu = a.device == "cpu";
    if (cpu && (a.adaptive > 0 || a.level != std::floor(a.level)))
        return fail("tessellate", "--device cpu takes a uniform integer --level (no --adaptive)");
    if (!a.displace.empty() && !std::isfinite(a.displaceScale + a.displaceMid))
        return fail("tessellate", "--displace-scale and --displace-mid must be finite");
    Result<PatchTable> table = readPatchFile(a.patches);
    if (!table) return fail("tessellate", table.error().message);
    if (cpu) return runCpu(a, *table);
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
    params.maxLevel = a.maxLevel;
    Image height;
    Displacement d;
    if (Status s = readDisplacement(a, height, d); !s) return fail("tessellate", s.error().message);
    // For the levels and the host-memory bound below (tessellateToMesh sets it itself too).
    if (!a.displace.empty()) params.displacementBound = float(displacementBound(d));
    // Every edge at its adaptive level, past 64 where the view asks for it (split patches).
    if (a.adaptive > 0 && a.maxLevel == 0) params.maxLevel = adaptiveLevelNeeded(*table, params);
    {
        // Before the device is opened: the mesh and its text, at most (adaptive levels: every patch
        // at the highest level its edges can get). The OBJ or PLY text is built whole beside the
        // mesh: an eighth more in all (measured on 52k patches at level 8: docs/PERFORMANCE.md,
        // "Host memory").
        std::ostringstream option;
        if (a.level > 0) option << "--level " << a.level;
        else option << "--adaptive " << a.adaptive;
        const std::string what = std::to_string(table->patchCount()) + " patches (the mesh and its text)";
        const uint64_t mesh = tessellationHostBytes(*table, params, true);
        if (Status s = checkHostMemory(option.str(), what, mesh + mesh / 8); !s) return fail("tessellate", s.error().message);
    }

    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext();
    if (!ctx) return fail("tessellate", ctx.error().message);
    TessellationPipelineOptions o;
    o.type = table->type;
    o.capturePrimitives = true;
    Result<GpuTessellator> tess = createGpuTessellator(**ctx, o);
    if (!tess) return fail("tessellate", tess.error().message);
    Result<TessellatedMesh> mesh = tessellateToMesh(**ctx, *tess, *table, params, a.displace.empty() ? nullptr : &d);
    destroyGpuTessellator(**ctx, *tess);
    if (!mesh) return fail("tessellate", mesh.error().message);
    const size_t prims = mesh->indices.size() / (mesh->lines ? 2 : 3);
    std::ostringstream what;
    what << table->patchCount() << " patches, ";
    if (a.level > 0) what << "level " << a.level;
    else what << "adaptive " << a.adaptive << " px";
    what << ", " << mesh->positions.size() << " vertices, " << prims << (mesh->lines ? " segments" : " triangles")
         << ", device '" << (*ctx)->info.name << "'";
    if (!a.displace.empty()) what << ", displaced by " << a.displace << " (scale " << a.displaceScale << ", mid " << a.displaceMid << ")";
    return writeMesh(a, *table, *mesh, what);
}

} // namespace

void addTessellateCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<TessellateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "tessellate", "Tessellate patches on the GPU and write the mesh (positions, normals, texture coordinates and "
        "colours; vertices shared along patch edges)");
    cmd->add_option("PATCHES", args->patches, "Patch file (from `quintess bb` or `quintess g1`)")->required();
    cmd->add_option("-o,--output", args->output, "OUT.obj or OUT.ply")->required();
    cmd->add_option("--level", args->level,
                    "Uniform tessellation level in [1, 1008] (fractional odd spacing; above 64 each patch is drawn "
                    "as K x K sub-patches)");
    cmd->add_option("--max-level", args->maxLevel,
                    "With --adaptive: the highest edge level, in [1, 1008]; 0 (default): what the view needs");
    cmd->add_option("--adaptive", args->adaptive,
                    "Adaptive levels: target edge length in pixels, from the projected boundary control "
                    "polygons (crack-free)");
    cmd->add_option("--camera", args->camera, "Eye x y z and target x y z (default: fits the bounding box)")
        ->expected(6);
    cmd->add_option("--fov", args->fov, "Vertical field of view in degrees (default 45)");
    cmd->add_option("--viewport", args->viewport, "Viewport width height in pixels (default 1024 1024)")->expected(2);
    cmd->add_option("--device", args->device,
                    "vulkan (the hardware tessellator, default) or cpu (the reference path: a regular grid at an "
                    "integer --level, evaluated on the CPU)");
    cmd->add_option("--displace", args->displace,
                    "Height PNG: every vertex moves by (h(uv) - MID) * SCALE along the normal (needs the attribute uv)");
    cmd->add_option("--displace-scale", args->displaceScale, "SCALE of --displace (world units)");
    cmd->add_option("--displace-mid", args->displaceMid, "MID of --displace: the height that does not move (default 0.5)");
    cmd->callback([args, &exitCode] { exitCode = runTessellate(*args); });
}

} // namespace quintess::cli
