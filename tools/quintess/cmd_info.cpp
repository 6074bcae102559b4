// Placeholder until the info area lands (replaced by its owner).
#include "commands.h"
namespace quintess::cli {
void addInfoCommand(CLI::App&, int&) {}
}
