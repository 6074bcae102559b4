// Counting allocator for quintess-bench: malloc, free, calloc, realloc and the aligned variants
// are interposed (this executable's definitions win over libc's for every shared library,
// libosdCPU and Eigen included) and forwarded to glibc's __libc_* entry points, keeping a
// running total of live bytes (malloc_usable_size, so allocator rounding counts) and its peak.
// Cheaper and more precise than getrusage (whose ru_maxrss never goes down) for per-phase peaks.
#include "bench_memory.h"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <malloc.h>

extern "C" {
void* __libc_malloc(size_t size);
void __libc_free(void* p);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
}

namespace {
std::atomic<int64_t> gLive{0};
std::atomic<int64_t> gPeak{0};

void added(void* p) {
    if (!p) return;
    const int64_t now = gLive.fetch_add(int64_t(malloc_usable_size(p)), std::memory_order_relaxed) +
                        int64_t(malloc_usable_size(p));
    int64_t peak = gPeak.load(std::memory_order_relaxed);
    while (now > peak && !gPeak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
    }
}
void removed(void* p) {
    if (p) gLive.fetch_sub(int64_t(malloc_usable_size(p)), std::memory_order_relaxed);
}
} // namespace

extern "C" {
void* malloc(size_t size) {
    void* p = __libc_malloc(size);
    added(p);
    return p;
}
void free(void* p) {
    removed(p);
    __libc_free(p);
}
void* calloc(size_t n, size_t size) {
    void* p = __libc_calloc(n, size);
    added(p);
    return p;
}
void* realloc(void* old, size_t size) {
    const int64_t before = old ? int64_t(malloc_usable_size(old)) : 0;
    void* p = __libc_realloc(old, size);
    if (p || size == 0) gLive.fetch_sub(before, std::memory_order_relaxed);
    if (p) added(p);
    return p;
}
void* memalign(size_t alignment, size_t size) {
    void* p = __libc_memalign(alignment, size);
    added(p);
    return p;
}
void* aligned_alloc(size_t alignment, size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, size_t alignment, size_t size) {
    void* p = memalign(alignment, size);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}
void* valloc(size_t size) { return memalign(4096, size); }
void* pvalloc(size_t size) { return memalign(4096, (size + 4095) & ~size_t(4095)); }
}

namespace quintess::bench {
int64_t liveBytes() { return gLive.load(std::memory_order_relaxed); }
int64_t peakBytes() { return gPeak.load(std::memory_order_relaxed); }
void resetPeak() { gPeak.store(gLive.load(std::memory_order_relaxed), std::memory_order_relaxed); }
} // namespace quintess::bench
