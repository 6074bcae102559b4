// Evaluates a flat quintic triangle through the installed library and checks the result.
#include <cstdio>
#include <quintess/evaluate.h>

int main() {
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
    return good ? 0 : 1;
}
