// quintess-bench's counting allocator (bench_memory.cpp): live heap bytes of the whole process.
#pragma once

#include <cstdint>

namespace quintess::bench {
/// Heap bytes currently allocated through malloc / new (every library of the process).
int64_t liveBytes();
/// Largest liveBytes() since the last resetPeak().
int64_t peakBytes();
/// Starts a new peak measurement at the current live size.
void resetPeak();
} // namespace quintess::bench
