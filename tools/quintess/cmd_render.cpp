// quintess render INPUT -o OUT.png [--size WxH] [--yaw DEG --pitch DEG --distance D --fov DEG]
//   [--level N | --adaptive PIXELS] [--msaa N] [--background R,G,B] [--shading MODE]
//   [--wireframe] [--control-net] [--mesh-edges] [--patches g1|pn|flat]
//   [--curvature-range MIN,MAX] [--no-legend] [--validation] [--strict] [--weld EPS]
//   [--texture IMG.png] [--displace H.png --displace-scale S [--displace-mid M]]
//
// INPUT: a mesh (.obj/.off/.ply/.stl/.gltf/.glb, repaired unless --strict; patches built with
// default options: G1, or --patches pn / flat),
// a BB JSON grid (.json, as for `quintess bb`), or a patch file (anything else). Renders
// offscreen with Vulkan (lavapipe needs no display) and writes the PNG atomically: on any error
// no output file is left behind. Exit status 0 ok, 2 error.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>


#include "commands.h"
#include "quintess/load_patches.h"
#include "quintess/render.h"

namespace quintess::cli {
namespace {

struct RenderArgs {
    std::string input, output, size = "800x600", background, shading = "lit", patches = "g1", curvatureRange, texture;
    std::string displace;
    double displaceScale = 0.0, displaceMid = 0.5;
    double yaw = 30.0, pitch = 20.0, distance = 0.0, fov = 35.0;
    float level = 0.0f, adaptive = 8.0f, maxLevel = 0.0f;
    uint32_t msaa = 1;
    bool wireframe = false, controlNet = false, meshEdges = false, noLegend = false, validation = false;
    MeshInputArgs meshInput;
};

Result<std::vector<double>> parseList(const std::string& text, size_t count, const std::string& what) {
    std::vector<double> values;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(item, &used);
        } catch (...) {
            used = 0;
        }
        if (item.empty() || used != item.size() || !std::isfinite(v))
            return Error{what + " '" + text + "': '" + item + "' is not a number"};
        values.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (values.size() != count)
        return Error{what + " '" + text + "': expected " + std::to_string(count) + " comma-separated numbers"};
    return values;
}

// "R,G,B": integers 0..255, or numbers in [0, 1] when any is written with a decimal point.
Result<glm::vec3> parseBackground(const std::string& text) {
    Result<std::vector<double>> v = parseList(text, 3, "--background");
    if (!v) return v.error();
    const double scale = text.find('.') != std::string::npos ? 1.0 : 255.0;
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        if ((*v)[i] < 0.0 || (*v)[i] > scale)
            return Error{"--background '" + text + "': components must be in [0, " + (scale == 1.0 ? "1" : "255") + "]"};
        c[i] = float((*v)[i] / scale);
    }
    return c;
}

// The input's patches; for a mesh, the reader's and the repair's warnings go to stderr and the
// repair's summary to `repaired`.
Result<PatchTable> loadInput(const RenderArgs& a, std::string& repaired) {
    MeshInputReport report;
    Result<PatchTable> table = loadPatches(a.input, a.patches, meshInputOptions(a.meshInput, NormalMode::Auto), &report);
    printMeshWarnings("render", report);
    repaired = repairSummary(report.repair);
    return table;
}

int runRender(const RenderArgs& a, bool patchesGiven) {
    RenderOptions o;
    unsigned w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(a.size.c_str(), "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0 || w > 16384 || h > 16384)
        return fail("render", "--size '" + a.size + "': expected WxH with 1 <= W, H <= 16384, e.g. 800x600");
    o.width = w;
    o.height = h;
    Result<RenderShading> shading = parseOption(parseRenderShading, "--shading", a.shading);
    if (!shading) return fail("render", shading.error().message);
    o.shading = *shading;
    if (!a.background.empty()) {
        Result<glm::vec3> bg = parseBackground(a.background);
        if (!bg) return fail("render", bg.error().message);
        o.background = *bg;
    }
    if (!a.curvatureRange.empty()) {
        Result<std::vector<double>> r = parseList(a.curvatureRange, 2, "--curvature-range");
        if (!r) return fail("render", r.error().message);
        if (!((*r)[1] > (*r)[0])) return fail("render", "--curvature-range: MIN must be below MAX");
        o.curvatureMin = (*r)[0];
        o.curvatureMax = (*r)[1];
    }
    o.yawDegrees = a.yaw;
    o.pitchDegrees = a.pitch;
    o.distance = a.distance;
    o.fovDegrees = a.fov;
    o.level = a.level;
    o.adaptivePixels = a.adaptive;
    o.maxLevel = a.maxLevel;
    o.msaa = a.msaa;
    o.wireframe = a.wireframe;
    o.controlNet = a.controlNet;
    o.meshEdges = a.meshEdges;
    o.legend = !a.noLegend;
    if (!a.texture.empty()) {
        if (o.shading != RenderShading::Lit && o.shading != RenderShading::Texture)
            return fail("render", "--texture shades lit with the texture's colour; it does not combine with --shading " +
                                      a.shading);
        o.shading = RenderShading::Texture;
    }
    if (fileExtension(a.output) != ".png") return fail("render", "-o '" + a.output + "': the output must be a .png file");
    if (patchesGiven && !isMeshPath(a.input))
        return fail("render", "--patches applies to mesh inputs (.obj, .off, .ply, .stl, .gltf, .glb) only");

    std::string repaired;
    Result<PatchTable> table = loadInput(a, repaired);
    if (!table) return fail("render", table.error().message);
    if (Status s = checkShadingAttributes(*table, o.shading, !a.texture.empty()); !s)
        return fail("render", a.input + ": " + s.error().message);
    Result<Image> texture = Image{};
    if (!a.texture.empty()) {
        texture = readPng(a.texture);
        if (!texture) return fail("render", "--texture: " + texture.error().message);
        o.texture = &*texture;
    }
    Result<Image> height = Image{};
    Displacement displacement;
    if (!a.displace.empty()) {
        height = readPng(a.displace);
        if (!height) return fail("render", "--displace: " + height.error().message);
        displacement = {&*height, a.displaceScale, a.displaceMid};
        if (Result<uint32_t> uv = displacementAttribute(*table, displacement); !uv)
            return fail("render", a.input + ": " + uv.error().message);
        o.displacement = &displacement;
    }
    VulkanContextOptions co;
    co.validation = a.validation;
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext(co);
    if (!ctx) return fail("render", ctx.error().message);
    if (o.texture)
        if (Status s = checkTexture(**ctx, *o.texture); !s) return fail("render", "--texture '" + a.texture + "': " + s.error().message);
    RenderStats stats;
    Result<Image> image = renderPatchesToImage(**ctx, *table, o, &stats);
    if (!image) return fail("render", image.error().message);
    if ((*ctx)->validation && validationIssueCount(**ctx) > 0)
        return fail("render", "the Vulkan validation layer reported problems (no image written):\n" +
                                  validationReport(**ctx));
    if (Status s = writePng(*image, a.output); !s) return fail("render", s.error().message);
    std::printf("%s: %u patches, %ux%u, %s, %.3f s setup + %.3f s draw on %s\n", a.output.c_str(), stats.patches,
                o.width, o.height, renderShadingName(o.shading), stats.setupSeconds, stats.drawSeconds,
                stats.device.c_str());
    if (o.shading == RenderShading::MeanCurvature || o.shading == RenderShading::GaussianCurvature)
        std::printf("curvature map range: %.6g .. %.6g\n", stats.mapMin, stats.mapMax);
    if (!repaired.empty()) std::printf("%s\n", repaired.c_str());
    return 0;
}

} // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render patches (or a mesh / BB grid built with default options) "
                                                 "offscreen to a PNG with Vulkan");
    cmd->add_option("INPUT", a->input, "Mesh (.obj/.off/.ply/.stl/.gltf/.glb), BB JSON grid (.json) or patch file")->required();
    cmd->add_option("-o,--output", a->output, "PNG to write (atomically)")->required();
    cmd->add_option("--size", a->size, "Image size WxH")->capture_default_str();
    cmd->add_option("--yaw", a->yaw, "Camera yaw about +y in degrees")->capture_default_str();
    cmd->add_option("--pitch", a->pitch, "Camera pitch in degrees")->capture_default_str();
    cmd->add_option("--distance", a->distance,
                    "Eye distance from the bounding-box centre (world units; default: auto-framed)");
    cmd->add_option("--fov", a->fov, "Vertical field of view in degrees")->capture_default_str();
    CLI::Option* level = cmd->add_option("--level", a->level, "Uniform tessellation level (1-1008; above 64 split patches)")
                             ->check(CLI::Range(1.0f, 1008.0f));
    cmd->add_option("--max-level", a->maxLevel,
                    "With --adaptive: the highest edge level (1-1008); 0 (default): what the view needs")
        ->check(CLI::Range(0.0f, 1008.0f));
    CLI::Option* adaptive = cmd->add_option("--adaptive", a->adaptive,
                                            "Adaptive tessellation: target segment length in pixels (default 8)")
                                ->check(CLI::PositiveNumber);
    level->excludes(adaptive);
    cmd->add_option("--msaa", a->msaa, "Samples per pixel (1, 2, 4, 8, as the device supports)")->capture_default_str();
    cmd->add_option("--background", a->background,
                    "Background R,G,B: integers 0-255, or 0-1 with a decimal point (default 255,255,255)");
    cmd->add_option("--shading", a->shading,
                    "lit|normals|zebra|isophotes|mean-curvature|gaussian-curvature|g1-error|patch-id|uv|color|texture "
                    "(uv: a checker of the texture coordinates; color: the vertex colours)")
        ->capture_default_str();
    cmd->add_option("--texture", a->texture,
                    "PNG shaded through the texture coordinates (attribute uv), lit (--shading texture)");
    cmd->add_option("--displace", a->displace,
                    "Height PNG: the surface moves by (h(uv) - MID) * SCALE along its normal (needs the attribute uv)");
    cmd->add_option("--displace-scale", a->displaceScale, "SCALE of --displace (world units)");
    cmd->add_option("--displace-mid", a->displaceMid, "MID of --displace: the height that does not move (default 0.5)");
    cmd->add_flag("--wireframe", a->wireframe, "Overlay the tessellation");
    cmd->add_flag("--control-net", a->controlNet, "Overlay the control nets");
    cmd->add_flag("--mesh-edges", a->meshEdges, "Overlay the patch boundaries (the mesh edges)");
    CLI::Option* patches = cmd->add_option("--patches", a->patches,
                                           "Mesh input: g1 (G1 quintic, global construction), local (G1 Gregory, local construction), pn (PN triangles, C0) or flat (the mesh)")
                               ->check(CLI::IsMember({"g1", "local", "pn", "flat"}))->capture_default_str();
    cmd->add_option("--curvature-range", a->curvatureRange, "Curvature colour map MIN,MAX (default: automatic)");
    cmd->add_flag("--no-legend", a->noLegend, "No colour legend in curvature and g1-error modes");
    cmd->add_flag("--validation", a->validation, "Vulkan validation; any message is an error (also QUINTESS_VALIDATION=1)");
    addMeshInputOptions(cmd, a->meshInput);
    cmd->callback([a, patches, &exitCode] { exitCode = runRender(*a, patches->count() > 0); });
}

} // namespace quintess::cli
