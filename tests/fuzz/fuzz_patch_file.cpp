// Fuzz target: the patch file parser must reject every malformed input with an error value,
// never crash, read out of bounds or allocate more than the input justifies.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "quintess/evaluate.h"
#include "quintess/patch_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    quintess::Result<quintess::PatchTable> table = quintess::parsePatchFile(bytes, "fuzz");
    if (table.ok() && table->patchCount() > 0) {
        // A file that parses must also evaluate: validation guarantees in-range indices.
        (void)quintess::evaluatePatch(*table, {0, 0.25, 0.25}, 2);
    }
    return 0;
}
