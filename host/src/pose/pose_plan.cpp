// PosePlan: the plan of an animated mesh and its per-pose update (local construction: the five
// passes of g1_local_pose.cpp on a worker pool; global: pose_global.cpp).
#include "quintess/pose_plan.h"

#include <algorithm>
#include <atomic>
#include <string>

#include "g1/g1_local.h"
#include "pose_internal.h"
#include "worker_pool.h"

namespace quintess {

using namespace pose;

namespace {

// Items per chunk below which a pass runs on one thread (thread wake-up costs a few us).
constexpr uint32_t kGrain = 2048;

struct LocalPass {
    const g1::LocalPlan* plan;
    g1::PoseScratch* scratch;
    const glm::dvec3* positions;
    const glm::dvec3* normals;
    PatchTable* table;
    std::atomic<uint32_t> folds{0};
    std::atomic<uint32_t> firstFoldSector{UINT32_MAX};
};

void sectorsKernel(void* c, uint32_t b, uint32_t e) {
    LocalPass& p = *static_cast<LocalPass*>(c);
    g1::poseSectors(*p.plan, p.positions, p.normals, *p.scratch, b, e);
    const g1::PoseFolds folds = g1::poseFolds(*p.plan, p.positions, *p.scratch, b, e);
    if (folds.count == 0) return;
    p.folds.fetch_add(folds.count, std::memory_order_relaxed);
    uint32_t seen = p.firstFoldSector.load(std::memory_order_relaxed);
    while (b < seen && !p.firstFoldSector.compare_exchange_weak(seen, b, std::memory_order_relaxed)) {
    }
}
void vertexKernel(void* c, uint32_t b, uint32_t e) {
    LocalPass& p = *static_cast<LocalPass*>(c);
    if (p.plan->fitted) g1::poseVertexFit(*p.plan, p.positions, *p.scratch, b, e);
    for (uint32_t v = b; v < e; ++v) {
        p.table->controlPoints[v] = glm::dvec4(p.positions[v], 1.0);
        p.table->source.points[v] = p.positions[v];
    }
}
void endsKernel(void* c, uint32_t b, uint32_t e) {
    LocalPass& p = *static_cast<LocalPass*>(c);
    g1::poseEnds(*p.plan, p.positions, *p.scratch, b, e);
}
void curvesKernel(void* c, uint32_t b, uint32_t e) {
    LocalPass& p = *static_cast<LocalPass*>(c);
    g1::poseCurves(*p.plan, p.positions, *p.scratch, p.table->controlPoints.data(), b, e);
}
void rowsKernel(void* c, uint32_t b, uint32_t e) {
    LocalPass& p = *static_cast<LocalPass*>(c);
    g1::poseRows(*p.plan, p.positions, *p.scratch, p.table->controlPoints.data(), b, e);
    for (uint32_t h = b; h < e; ++h)
        p.table->source.cornerNormals[h] = p.scratch->sectorNormal[p.plan->cornerSector[h]];
}

} // namespace

Status PosePlan::Impl::loopPoseNormals(std::span<const glm::dvec3> positions) {
    std::copy(positions.begin(), positions.end(), loopMesh.positions.begin());
    Result<std::vector<glm::dvec3>> normals =
        computeCornerNormals(loopMesh, loopTopology, NormalMode::Loop, local.crease);
    if (!normals) return normals.error();
    loopScratch = std::move(*normals);
    return {};
}

PosePlan::PosePlan(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PosePlan::PosePlan(PosePlan&&) noexcept = default;
PosePlan& PosePlan::operator=(PosePlan&&) noexcept = default;
PosePlan::~PosePlan() = default;

Result<PosePlan> PosePlan::create(const TriangleMesh& rest, const G1Options& options,
                                  const PoseOptions& poseOptions, G1BuildReport* report) {
    auto impl = std::make_unique<Impl>();
    impl->construction = options.construction;
    impl->vertexCount = uint32_t(rest.positions.size());
    impl->triangles = rest.triangles;
    if (options.construction == G1Construction::Global) {
        Result<std::unique_ptr<GlobalPose>> global = planGlobal(rest, options, poseOptions, report);
        if (!global) return global.error();
        impl->global = std::move(*global);
        impl->rest = impl->global->restTable();
        impl->needsNormals = impl->global->needsNormals();
        return PosePlan(std::move(impl));
    }
    Result<g1::LocalBuild> build = g1::buildLocal(rest, options);
    if (!build) return build.error();
    if (report) *report = build->report;
    impl->local = std::move(build->plan);
    impl->rest = std::move(build->table);
    impl->loopNormals = options.normals == NormalMode::Loop;
    impl->needsNormals = impl->local.normals == g1::PoseNormals::Given && !impl->loopNormals;
    if (impl->loopNormals) {
        impl->loopMesh = rest;
        impl->loopTopology = std::move(build->topology);
    }
    g1::makeScratch(impl->local, impl->scratch);
    impl->pool = std::make_unique<WorkerPool>(poseOptions.threads);
    return PosePlan(std::move(impl));
}

G1Construction PosePlan::construction() const { return impl_->construction; }
uint32_t PosePlan::vertexCount() const { return impl_->vertexCount; }
uint32_t PosePlan::triangleCount() const { return uint32_t(impl_->triangles.size()); }
bool PosePlan::needsNormals() const { return impl_->needsNormals; }
const PatchTable& PosePlan::restTable() const { return impl_->rest; }

Status PosePlan::matches(const TriangleMesh& pose) const {
    const std::string name = pose.sourceName.empty() ? std::string("pose") : pose.sourceName;
    if (pose.positions.size() != impl_->vertexCount)
        return Error{name + ": " + std::to_string(pose.positions.size()) + " vertices, the rest mesh has " +
                     std::to_string(impl_->vertexCount)};
    if (pose.triangles.size() != impl_->triangles.size())
        return Error{name + ": " + std::to_string(pose.triangles.size()) + " triangles, the rest mesh has " +
                     std::to_string(impl_->triangles.size())};
    for (size_t t = 0; t < pose.triangles.size(); ++t)
        if (pose.triangles[t] != impl_->triangles[t]) {
            const auto& a = pose.triangles[t];
            const auto& b = impl_->triangles[t];
            return Error{name + ": triangle " + std::to_string(t) + " is (" + std::to_string(a[0]) + ", " +
                         std::to_string(a[1]) + ", " + std::to_string(a[2]) + "), in the rest mesh (" +
                         std::to_string(b[0]) + ", " + std::to_string(b[1]) + ", " + std::to_string(b[2]) + ")"};
        }
    return {};
}

Status PosePlan::update(std::span<const glm::dvec3> positions, PatchTable& table, PoseReport* report) {
    return update(positions, {}, table, report);
}

Status PosePlan::update(std::span<const glm::dvec3> positions, std::span<const glm::dvec3> cornerNormals,
                        PatchTable& table, PoseReport* report) {
    Impl& m = *impl_;
    Status inputs = checkPoseInputs(m.vertexCount, m.triangles, m.needsNormals, positions, cornerNormals);
    if (!inputs) return inputs;
    const PatchTable& rest = m.rest;
    if (table.type != rest.type || table.controlPoints.size() != rest.controlPoints.size() ||
        table.controlIndices.size() != rest.controlIndices.size() ||
        table.source.points.size() != rest.source.points.size() ||
        table.source.cornerNormals.size() != rest.source.cornerNormals.size())
        return Error{"pose: the patch table does not come from this plan (use a copy of restTable())"};
    if (report) *report = PoseReport{};
    if (m.global) return m.global->update(positions, cornerNormals, table, report);

    // Loop normals are a property of the whole limit surface: computed per pose on the CPU
    const glm::dvec3* normals = m.needsNormals ? cornerNormals.data() : nullptr;
    if (m.loopNormals) {
        Status loop = m.loopPoseNormals(positions);
        if (!loop) return loop;
        normals = m.loopScratch.data();
    }
    LocalPass pass;
    pass.plan = &m.local;
    pass.scratch = &m.scratch;
    pass.positions = positions.data();
    pass.normals = normals;
    pass.table = &table;
    const g1::LocalPlan& plan = m.local;
    m.pool->run(plan.sectorCount, kGrain, sectorsKernel, &pass);
    m.pool->run(plan.vertexCount, kGrain, vertexKernel, &pass);
    m.pool->run(2 * plan.edgeCount, kGrain, endsKernel, &pass);
    m.pool->run(plan.edgeCount, kGrain, curvesKernel, &pass);
    m.pool->run(3 * plan.faceCount, kGrain, rowsKernel, &pass);
    if (report && pass.folds.load() > 0) {
        report->foldedCorners = pass.folds.load();
        // the first folded corner of the first chunk that had one
        const g1::PoseFolds first = g1::poseFolds(plan, positions.data(), m.scratch,
                                                            pass.firstFoldSector.load(), plan.sectorCount);
        report->firstFoldedVertex = first.firstVertex;
    }
    return {};
}

} // namespace quintess
