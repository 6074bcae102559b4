// Shared by the G1 tests: a build, its report and the check of its result.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>

#include "quintess/g1_quintic.h"

namespace quintess::test {

struct Built {
    PatchTable table;
    G1BuildReport build;
    G1CheckReport check;
};

/// Thrown by buildOrDie: GoogleTest reports it as a failure of the test that built, with the
/// builder's message, and goes on with the next test (an empty table indexed would crash).
struct BuildFailed : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Builds (a failure ends the test, with the builder's message) and checks the result.
inline Built buildOrDie(const TriangleMesh& mesh, const G1Options& options = {}) {
    Built b;
    Result<PatchTable> r = buildG1Patches(mesh, options, &b.build);
    if (!r.ok()) throw BuildFailed("buildG1Patches failed: " + r.error().message);
    b.table = std::move(r).value();
    b.check = checkG1Table(b.table);
    return b;
}

} // namespace quintess::test
