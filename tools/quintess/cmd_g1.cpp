// Placeholder until the g1 area lands (replaced by its owner).
#include "commands.h"
namespace quintess::cli {
void addG1Command(CLI::App&, int&) {}
int checkG1Patches(const PatchTable&, bool) { return fail("check", "G1 check not built yet"); }
}
