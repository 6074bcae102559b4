// Shared by the G1 tests: a build, its report and the check of its result.
#pragma once

#include <gtest/gtest.h>

#include "quintess/g1_quintic.h"

namespace quintess::test {

struct Built {
    PatchTable table;
    G1BuildReport build;
    G1CheckReport check;
};

/// Builds (a failure is a test failure, with the builder's message) and checks the result.
inline Built buildOrDie(const TriangleMesh& mesh, const G1Options& options = {}) {
    Built b;
    Result<PatchTable> r = buildG1Patches(mesh, options, &b.build);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    if (!r.ok()) return b;
    b.table = std::move(r).value();
    b.check = checkG1Table(b.table);
    return b;
}

} // namespace quintess::test
