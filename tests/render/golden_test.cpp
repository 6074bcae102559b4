// Golden images: a few meshes, patch types and shading modes at 256x192, compared with
// tests/data/golden/<device>/ (render_test_util.h says how to regenerate them).
#include "render_test_util.h"

#include "quintess/mesh_generators.h"

namespace quintess {
namespace {

class Golden : public test::VulkanTest {
protected:
    void render(const std::string& name, const PatchTable& table, const RenderOptions& o) {
        ASSERT_GT(table.patchCount(), 0u);
        RenderStats stats;
        Result<Image> image = renderPatchesToImage(*ctx, table, o, &stats);
        ASSERT_TRUE(image.ok()) << image.error().message;
        std::printf("%s: %u patches, %.3f s setup + %.3f s draw on %s\n", name.c_str(), stats.patches,
                    stats.setupSeconds, stats.drawSeconds, stats.device.c_str());
        test::expectMatchesGolden(*ctx, name, *image);
    }
};

TEST_F(Golden, ToroidalTetG1Lit) {
    render("toroidal_tet_g1_lit", test::g1Table(test::loadMesh("loop_toroidal_tet.obj")), test::smallOptions());
}

} // namespace
} // namespace quintess
