// Internal: whole-file reads, and writes that leave either the whole new file or none.
#pragma once

#include <string>
#include <string_view>

#include "quintess/status.h"

namespace quintess::io {

/// Writes `bytes` to a temporary file next to `path`, flushes it, and renames it over `path`.
/// On any failure the temporary is removed and the error names `path` and the reason.
Status writeFileAtomically(const std::string& path, std::string_view bytes);

/// Reads a whole file; the error names the path and the reason (missing, unreadable, directory).
/// Files larger than `maxBytes` are rejected rather than loaded.
Result<std::string> readWholeFile(const std::string& path, size_t maxBytes = size_t(1) << 34);

} // namespace quintess::io
