// The Vulkan compute construction (vk_pose.h) against PosePlan::update in double, on lavapipe with
// validation and synchronization validation on (any message fails): control points within 1e-5
// of the bounding-box diagonal, the normals of the evaluated patches within 1e-4 rad (or the
// float resolution of the sample where that is coarser, pose_test_util.h), on meshes that
// exercise every planned decision; and the recorded pass inside a caller's command buffer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "quintess/mesh.h"
#include "quintess/pose_plan.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_pose.h"
#include "pose_test_util.h"

namespace quintess::test {

namespace {

TriangleMesh loadShared(const std::string& name) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/" + name);
    EXPECT_TRUE(mesh.ok()) << (mesh.ok() ? "" : mesh.error().message);
    return mesh ? std::move(*mesh) : TriangleMesh{};
}

// A smooth non-rigid motion at `s` in [0, 1]: a bend about the y axis and a wave along it.
std::vector<glm::dvec3> bent(const std::vector<glm::dvec3>& rest, double s) {
    const double d = diagonal(rest);
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : rest) centre += p / double(rest.size());
    std::vector<glm::dvec3> out(rest.size());
    for (size_t i = 0; i < rest.size(); ++i) {
        const glm::dvec3 q = rest[i] - centre;
        const double a = 0.6 * s * q.x / d;
        out[i] = centre + glm::dvec3(q.x * std::cos(a) - q.z * std::sin(a), q.y + 0.03 * s * d * std::sin(6.0 * q.x / d),
                                     q.x * std::sin(a) + q.z * std::cos(a));
    }
    return out;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

// The pose as a float vertex buffer holds it: the CPU reference gets the GPU's inputs, so that
// the figures measure the construction, not the rounding of the positions.
std::vector<glm::dvec3> asFloat(const std::vector<glm::dvec3>& positions) {
    const std::vector<glm::vec3> f(positions.begin(), positions.end());
    return {f.begin(), f.end()};
}

struct Errors {
    double points = 0.0;         // largest control-point difference over the diagonal
    double normals = 0.0;        // largest angle between evaluated normals (rad)
    double normalsScaled = 0.0;  // the same over its sample's tolerance (<= 1 passes)
    double cornerNormals = 0.0;  // largest angle between the tables' corner normals (rad)
    void worst(const Errors& e) {
        points = std::max(points, e.points), normals = std::max(normals, e.normals);
        normalsScaled = std::max(normalsScaled, e.normalsScaled), cornerNormals = std::max(cornerNormals, e.cornerNormals);
    }
};

Errors compare(const PatchTable& cpu, const PatchTable& gpu, double diag) {
    Errors e;
    for (size_t i = 0; i < cpu.controlPoints.size(); ++i)
        e.points = std::max(e.points, glm::length(glm::dvec3(cpu.controlPoints[i] - gpu.controlPoints[i])) / diag);
    for (size_t c = 0; c < cpu.source.cornerNormals.size(); ++c)
        e.cornerNormals = std::max(e.cornerNormals, angleBetween(cpu.source.cornerNormals[c], gpu.source.cornerNormals[c]));
    for (const PatchCoord& c : samples(cpu.patchCount())) {
        const PatchSample a = evaluatePatch(cpu, c), b = evaluatePatch(gpu, c);
        const double angle = angleBetween(a.normal, b.normal);
        e.normals = std::max(e.normals, angle);
        e.normalsScaled = std::max(e.normalsScaled, angle / normalTolerance(a));
    }
    return e;
}

class GpuPoseTest : public VulkanTest {
  protected:
    void TearDown() override {
        if (ctx) {
            destroyGpuPatchTable(*ctx, gpuTable);
            destroyGpuPosePlan(*ctx, gpuPlan);
        }
        VulkanTest::TearDown();
    }

    // Plans `mesh`, and uploads the plan and its rest table (destroyed in TearDown).
    void planOnGpu(const TriangleMesh& mesh, const G1Options& options, G1BuildReport* report = nullptr) {
        Result<PosePlan> p = PosePlan::create(mesh, options, {}, report);
        ASSERT_TRUE(p.ok()) << p.error().message;
        plan.emplace(std::move(*p));
        Result<GpuPosePlan> g = createGpuPosePlan(*ctx, *plan);
        ASSERT_TRUE(g.ok()) << g.error().message;
        gpuPlan = std::move(*g);
        Result<GpuPatchTable> t = uploadPatchTable(*ctx, plan->restTable());
        ASSERT_TRUE(t.ok()) << t.error().message;
        gpuTable = std::move(*t);
    }

    // Plans `rest`, poses every pose on the CPU and the GPU, checks and prints the differences.
    void poseAndCompare(const std::string& name, const TriangleMesh& rest, const G1Options& options,
                        const std::vector<std::vector<glm::dvec3>>& poses,
                        const std::vector<std::vector<glm::dvec3>>& normals = {}, G1BuildReport* report = nullptr) {
        planOnGpu(rest, options, report);
        if (HasFatalFailure()) return;
        Errors worst, worstDouble;
        std::vector<double> gpuUs;
        for (size_t i = 0; i < poses.size(); ++i) {
            const std::vector<glm::dvec3> none;
            const std::vector<glm::dvec3>& n = normals.empty() ? none : normals[i];
            const std::vector<glm::dvec3> pose = asFloat(poses[i]);
            PatchTable cpu = plan->restTable(), cpuDouble = plan->restTable(), gpu = plan->restTable();
            PoseReport cpuReport;
            ASSERT_TRUE(plan->update(pose, asFloat(n), cpu, &cpuReport).ok());
            ASSERT_TRUE(plan->update(poses[i], n, cpuDouble).ok());
            GpuPoseReport gpuReport;
            Status s = posePatchesGpu(*ctx, gpuPlan, gpuTable, poses[i], n, gpu, &gpuReport);
            ASSERT_TRUE(s.ok()) << s.error().message;
            EXPECT_EQ(gpuReport.foldedCorners, cpuReport.foldedCorners) << name << " pose " << i;
            if (cpuReport.foldedCorners && gpuReport.foldedCorners == cpuReport.foldedCorners) {
                EXPECT_EQ(gpuReport.firstFoldedVertex, cpuReport.firstFoldedVertex) << name << " pose " << i;
            }
            const double diag = diagonal(poses[i]);
            const Errors e = compare(cpu, gpu, diag), d = compare(cpuDouble, gpu, diag);
            EXPECT_LE(e.points, kPointTolerance) << name << " pose " << i;
            EXPECT_LE(d.points, kPointTolerance) << name << " pose " << i << " (against the double positions)";
            EXPECT_LE(e.normalsScaled, 1.0) << name << " pose " << i << ": normals within " << e.normals << " rad";
            EXPECT_LE(e.cornerNormals, kNormalTolerance) << name << " pose " << i;
            worst.worst(e);
            worstDouble.worst(d);
            gpuUs.push_back(gpuReport.gpuMicroseconds);
        }
        std::printf("GPU vs CPU, %s (%u triangles, %zu poses): control points %.1e of the diagonal, normals %.1e rad "
                    "(%.2f of the tolerance), corner normals %.1e rad; against the double positions: %.1e, %.1e rad; "
                    "GPU %.0f us per pose (median)\n",
                    name.c_str(), plan->triangleCount(), poses.size(), worst.points, worst.normals, worst.normalsScaled,
                    worst.cornerNormals, worstDouble.points, worstDouble.normals, median(gpuUs));
    }

    static G1Options local() {
        G1Options o;
        o.construction = G1Construction::Local;
        return o;
    }

    std::optional<PosePlan> plan;
    GpuPosePlan gpuPlan;
    GpuPatchTable gpuTable;
};

} // namespace

TEST_F(GpuPoseTest, SphereAngleNormalsFittedLengths) {
    const TriangleMesh mesh = loadShared("cgal_sphere966.obj");
    poseAndCompare("cgal_sphere966 angle fitted", mesh, local(), {mesh.positions, bent(mesh.positions, 1.0)});
}

TEST_F(GpuPoseTest, SphereAreaNormalsArcLengths) {
    const TriangleMesh mesh = loadShared("cgal_sphere966.obj");
    G1Options o = local();
    o.normals = NormalMode::Area;
    o.tangentLengths = TangentLengths::Arc;
    poseAndCompare("cgal_sphere966 area arc", mesh, o, {mesh.positions, bent(mesh.positions, 1.0)});
}

TEST_F(GpuPoseTest, SphereSphereNormals) {
    const TriangleMesh mesh = loadShared("cgal_sphere966.obj");
    G1Options o = local();
    o.normals = NormalMode::Sphere;
    poseAndCompare("cgal_sphere966 sphere", mesh, o, {mesh.positions, bent(mesh.positions, 0.5)});
}

// Given normals: the pose's corner normals (here the exact sphere's, rotated with the pose).
TEST_F(GpuPoseTest, SphereGivenNormals) {
    TriangleMesh mesh = loadShared("cgal_sphere966.obj");
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : mesh.positions) centre += p / double(mesh.positions.size());
    for (const auto& t : mesh.triangles)
        for (uint32_t v : t) mesh.cornerNormals.push_back(glm::normalize(mesh.positions[v] - centre));
    const double a = 0.7;
    auto rotate = [a](const glm::dvec3& p) {
        return glm::dvec3(p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a), p.z);
    };
    std::vector<glm::dvec3> rotated = mesh.positions, rotatedNormals = mesh.cornerNormals;
    for (glm::dvec3& p : rotated) p = rotate(p);
    for (glm::dvec3& n : rotatedNormals) n = rotate(n);
    G1Options o = local();
    o.tangentLengths = TangentLengths::Fitted;
    poseAndCompare("cgal_sphere966 given", mesh, o, {mesh.positions, rotated}, {mesh.cornerNormals, rotatedNormals});
}

TEST_F(GpuPoseTest, CowTiltsAndSpreadFans) {
    const TriangleMesh mesh = loadShared("cgal_cow.off");
    G1BuildReport report;
    poseAndCompare("cgal_cow", mesh, local(), {mesh.positions, bent(mesh.positions, 0.5), bent(mesh.positions, 1.0)}, {},
                   &report);
    EXPECT_GT(report.tiltedNormals, 0u);
    EXPECT_GT(report.spreadFans, 0u);
}

TEST_F(GpuPoseTest, CowArcLengths) {
    const TriangleMesh mesh = loadShared("cgal_cow.off");
    G1Options o = local();
    o.tangentLengths = TangentLengths::Arc;
    poseAndCompare("cgal_cow arc", mesh, o, {bent(mesh.positions, 1.0)});
}

TEST_F(GpuPoseTest, TripodKinkedCreases) {
    const TriangleMesh mesh = loadShared("cgal_tripod.off");
    G1Options o = local();
    o.creaseAngleDegrees = 50.0;
    G1BuildReport report;
    poseAndCompare("cgal_tripod crease 50", mesh, o, {mesh.positions, bent(mesh.positions, 1.0)}, {}, &report);
    EXPECT_GT(report.creaseKinks, 0u);
}

TEST_F(GpuPoseTest, MushroomBoundary) {
    const TriangleMesh mesh = loadShared("cgal_mushroom.obj");
    poseAndCompare("cgal_mushroom", mesh, local(), {mesh.positions, bent(mesh.positions, 1.0)});
}

// The twisted xord shape, 24 steps to full twist: one plan, every pose on both devices.
TEST_F(GpuPoseTest, TwistedSequence) {
    const TriangleMesh mesh = loadShared("loop_xord_interior.obj");
    std::vector<std::vector<glm::dvec3>> poses;
    for (int step = 0; step <= 24; ++step) poses.push_back(twisted(mesh.positions, step / 24.0));
    poseAndCompare("loop_xord_interior twisted", mesh, local(), poses);
}

// The pass recorded into the caller's command buffer between its own writes of the vertex buffer
// (transfers, stride 4 after a 4-float header) and a compute evaluation of the control points,
// twice: synchronization validation checks the barriers (the caller's writes before the pass, the
// evaluation after it, the second pose's writes after the first pose's reads).
TEST_F(GpuPoseTest, RecordedBetweenTheCallersWritesAndAnEvaluation) {
    const TriangleMesh mesh = loadShared("loop_xord_interior.obj");
    planOnGpu(mesh, local());
    if (HasFatalFailure()) return;
    Result<GpuEvaluator> evaluator = createGpuEvaluator(*ctx);
    ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;

    const uint32_t vertices = plan->vertexCount(), patches = plan->triangleCount();
    const std::vector<glm::dvec3> poses[2] = {asFloat(twisted(mesh.positions, 0.5)), asFloat(twisted(mesh.positions, 1.0))};
    const VkDeviceSize vertexBytes = (4 + 4 * VkDeviceSize(vertices)) * sizeof(float);
    Result<GpuBuffer> vertexBuffer = createBuffer(*ctx, vertexBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
    ASSERT_TRUE(vertexBuffer.ok()) << vertexBuffer.error().message;
    GpuBuffer staging[2];
    for (int k = 0; k < 2; ++k) {
        std::vector<float> data(4 + 4 * size_t(vertices), -1.0f);
        for (uint32_t v = 0; v < vertices; ++v)
            for (int c = 0; c < 3; ++c) data[4 + 4 * v + c] = float(poses[k][v][c]);
        Result<GpuBuffer> b = createBuffer(*ctx, vertexBytes, 0, MemoryUsage::HostVisible);
        ASSERT_TRUE(b.ok()) << b.error().message;
        staging[k] = std::move(*b);
        ASSERT_TRUE(uploadBuffer(*ctx, staging[k], data.data(), vertexBytes).ok());
    }
    const std::vector<PatchCoord> coords = samples(patches);
    const uint32_t count = uint32_t(coords.size());
    Result<GpuBuffer> coordBuffer = uploadPatchCoords(*ctx, gpuTable, coords.data(), count);
    ASSERT_TRUE(coordBuffer.ok()) << coordBuffer.error().message;
    GpuBuffer outputs[2];
    for (GpuBuffer& o : outputs) {
        Result<GpuBuffer> b = createBuffer(*ctx, VkDeviceSize(count) * 6 * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                           MemoryUsage::HostVisible);
        ASSERT_TRUE(b.ok()) << b.error().message;
        o = std::move(*b);
    }

    Status recorded;
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        for (int k = 0; k < 2 && recorded; ++k) {
            const VkBufferCopy copy{0, 0, vertexBytes};
            vkCmdCopyBuffer(cmd, staging[k].buffer, vertexBuffer->buffer, 1, &copy);
            GpuPoseInputs inputs;
            inputs.positions = {vertexBuffer->buffer, 4, 3, 4};
            recorded = recordPosePatches(*ctx, gpuPlan, cmd, inputs, gpuTable);
            GpuEvalOutputs out;
            out.position = {outputs[k].buffer, 0, 3, 6};
            out.normal = {outputs[k].buffer, 3, 3, 6};
            if (recorded) recorded = recordEvaluatePatches(*ctx, *evaluator, cmd, gpuTable, coordBuffer->buffer, count, out);
        }
        recordHostReadBarrier(cmd);
    }).ok());
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;

    for (int k = 0; k < 2; ++k) {
        std::vector<float> gpu(size_t(count) * 6);
        ASSERT_TRUE(readbackBuffer(*ctx, outputs[k], gpu.data(), gpu.size() * sizeof(float)).ok());
        PatchTable table = plan->restTable();
        ASSERT_TRUE(plan->update(poses[k], table).ok());
        const double diag = diagonal(poses[k]);
        double worstPoint = 0.0, worstNormal = 0.0;
        for (uint32_t i = 0; i < count; ++i) {
            const PatchSample cpu = evaluatePatch(table, coords[i]);
            const glm::dvec3 p(gpu[6 * i], gpu[6 * i + 1], gpu[6 * i + 2]), n(gpu[6 * i + 3], gpu[6 * i + 4], gpu[6 * i + 5]);
            worstPoint = std::max(worstPoint, glm::length(p - cpu.position) / diag);
            worstNormal = std::max(worstNormal, angleBetween(n, cpu.normal) / normalTolerance(cpu));
        }
        EXPECT_LE(worstPoint, kPointTolerance) << "pose " << k;
        EXPECT_LE(worstNormal, 1.0) << "pose " << k;
    }
    for (GpuBuffer* b : {&outputs[0], &outputs[1], &*coordBuffer, &staging[0], &staging[1], &*vertexBuffer})
        destroyBuffer(*ctx, *b);
    destroyGpuEvaluator(*ctx, *evaluator);
}

TEST_F(GpuPoseTest, ClearErrors) {
    const TriangleMesh mesh = loadShared("loop_xord_interior.obj");
    G1Options global;
    global.construction = G1Construction::Global;
    Result<PosePlan> globalPlan = PosePlan::create(mesh, global);
    ASSERT_TRUE(globalPlan.ok()) << globalPlan.error().message;
    Result<GpuPosePlan> refused = createGpuPosePlan(*ctx, *globalPlan);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("global construction"), std::string::npos) << refused.error().message;

    G1Options loop = local();
    loop.normals = NormalMode::Loop;
    Result<PosePlan> loopPlan = PosePlan::create(mesh, loop);
    ASSERT_TRUE(loopPlan.ok()) << loopPlan.error().message;
    refused = createGpuPosePlan(*ctx, *loopPlan);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("Loop normals"), std::string::npos) << refused.error().message;

    planOnGpu(mesh, local());
    if (HasFatalFailure()) return;
    PatchTable table = plan->restTable();
    std::vector<glm::dvec3> positions = mesh.positions;
    positions.pop_back();
    Status s = posePatchesGpu(*ctx, gpuPlan, gpuTable, positions, {}, table);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("positions for a plan of"), std::string::npos) << s.error().message;
    positions = mesh.positions;
    positions[7].y = std::nan("");
    s = posePatchesGpu(*ctx, gpuPlan, gpuTable, positions, {}, table);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("vertex 7"), std::string::npos) << s.error().message;
    PatchTable other = table;
    other.controlPoints.pop_back();
    s = posePatchesGpu(*ctx, gpuPlan, gpuTable, mesh.positions, {}, other);
    ASSERT_FALSE(s.ok());

    // recordPosePatches: a malformed descriptor, another table
    Result<GpuPatchTable> quintic = uploadPatchTable(*ctx, randomQuinticTable(4, 1));
    ASSERT_TRUE(quintic.ok()) << quintic.error().message;
    Status recorded;
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        GpuPoseInputs inputs;
        inputs.positions = {gpuTable.controlPoints.buffer, 0, 3, 2};
        Status stride = recordPosePatches(*ctx, gpuPlan, cmd, inputs, gpuTable);
        ASSERT_FALSE(stride.ok());
        EXPECT_NE(stride.error().message.find("stride"), std::string::npos) << stride.error().message;
        inputs.positions.stride = 3;
        recorded = recordPosePatches(*ctx, gpuPlan, cmd, inputs, *quintic);
    }).ok());
    ASSERT_FALSE(recorded.ok());
    EXPECT_NE(recorded.error().message.find("restTable"), std::string::npos) << recorded.error().message;
    destroyGpuPatchTable(*ctx, *quintic);
}

} // namespace quintess::test
