// Placeholder until the bb area lands (replaced by its owner).
#include "commands.h"
namespace quintess::cli {
void addBBCommand(CLI::App&, int&) {}
int checkBBPatches(const PatchTable&, bool) { return fail("check", "BB check not built yet"); }
}
