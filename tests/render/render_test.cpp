// Renderer behaviour: determinism, no cracks, options, modes.
#include "render_test_util.h"

namespace quintess {
namespace {

class Render : public test::VulkanTest {};

TEST_F(Render, IdenticalInputGivesIdenticalImage) {
    const PatchTable table = test::g1Table(test::loadMesh("loop_toroidal_tet.obj"));
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::Zebra;
    Result<Image> a = renderPatchesToImage(*ctx, table, o);
    Result<Image> b = renderPatchesToImage(*ctx, table, o);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->rgba, b->rgba);
}

} // namespace
} // namespace quintess
