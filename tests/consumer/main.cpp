// Evaluates a flat quintic triangle through the installed library and checks the result; builds
// the local construction's Gregory triangles of an icosphere, checks that they interpolate the
// mesh and are G1, and evaluates them with the installed compute evaluator too.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <quintess/evaluate.h>
#include <quintess/g1_quintic.h>
#include <quintess/mesh_generators.h>
#include <quintess/vk_context.h>
#include <quintess/vk_evaluator.h>

namespace {

bool quinticOk() {
    quintess::PatchTable table;
    table.type = quintess::PatchType::QuinticTriangle;
    for (uint32_t k = 0; k <= 5; ++k)
        for (uint32_t j = 0; j + k <= 5; ++j) {
            table.controlIndices.push_back(uint32_t(table.controlPoints.size()));
            table.controlPoints.push_back({j / 5.0, k / 5.0, 0.0, 1.0});
        }
    const quintess::PatchSample s = quintess::evaluatePatch(table, {0, 0.25, 0.5}, 1);
    const bool good = s.position.x == 0.25 && s.position.y == 0.5 && s.normal.z == 1.0;
    std::printf("consumer: position (%g, %g, %g) %s\n", s.position.x, s.position.y, s.position.z,
                good ? "ok" : "WRONG");
    return good;
}

bool gregoryOk() {
    const quintess::TriangleMesh mesh = quintess::makeIcosphere(1);
    quintess::G1Options options;
    options.construction = quintess::G1Construction::Local;
    quintess::Result<quintess::PatchTable> table = quintess::buildG1Patches(mesh, options);
    if (!table) {
        std::printf("consumer: local construction failed: %s\n", table.error().message.c_str());
        return false;
    }
    // Corner (0, 0) of patch t is the triangle's first vertex; the centre is near the unit sphere.
    const quintess::PatchSample corner = quintess::evaluatePatch(*table, {0, 0.0, 0.0}, 2);
    const quintess::PatchSample centre = quintess::evaluatePatch(*table, {0, 1.0 / 3.0, 1.0 / 3.0}, 2);
    const double cornerError = glm::length(corner.position - mesh.positions[mesh.triangles[0][0]]);
    const double radius = glm::length(centre.position);
    const quintess::G1CheckReport check = quintess::checkG1Table(*table);
    // The same point on the GPU (float): the installed shaders know the type.
    double gpuPosition[3] = {0, 0, 0};
    std::string gpuError;
    if (quintess::Result<std::unique_ptr<quintess::VulkanContext>> ctx = quintess::createVulkanContext(); !ctx) {
        gpuError = ctx.error().message;
    } else if (quintess::Result<quintess::GpuEvaluator> e = quintess::createGpuEvaluator(**ctx); !e) {
        gpuError = e.error().message;
    } else {
        quintess::Result<quintess::GpuPatchTable> g = quintess::uploadPatchTable(**ctx, *table);
        const quintess::PatchCoord at{0, 1.0 / 3.0, 1.0 / 3.0};
        quintess::EvalOutputs out;
        out.position = gpuPosition;
        quintess::Status s = g ? quintess::evaluatePatchesGpu(**ctx, *e, *g, &at, 1, out) : quintess::Status(g.error());
        if (!s) gpuError = s.error().message;
        if (g) quintess::destroyGpuPatchTable(**ctx, *g);
        quintess::destroyGpuEvaluator(**ctx, *e);
    }
    const double gpuDifference =
        glm::length(glm::dvec3(gpuPosition[0], gpuPosition[1], gpuPosition[2]) - centre.position);
    if (!gpuError.empty()) std::printf("consumer: compute evaluator: %s\n", gpuError.c_str());
    const bool good = table->type == quintess::PatchType::GregoryTriangle &&
                      table->patchCount() == mesh.triangles.size() && cornerError < 1e-12 &&
                      std::abs(radius - 1.0) < 0.02 && check.g1MaxAngleRad < 1e-8 && gpuError.empty() &&
                      gpuDifference < 1e-5;
    std::printf("consumer: %u Gregory patches, corner error %.3g, centre radius %.4f, G1 %.3g rad, GPU - CPU "
                "%.3g %s\n", table->patchCount(), cornerError, radius, check.g1MaxAngleRad, gpuDifference,
                good ? "ok" : "WRONG");
    return good;
}

} // namespace

int main() {
    const bool quintic = quinticOk();
    const bool gregory = gregoryOk();
    return quintic && gregory ? 0 : 1;
}
