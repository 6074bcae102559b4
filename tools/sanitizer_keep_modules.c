/* Sanitizer test runs only (QUINTESS_SANITIZE=ON: tests/CMakeLists.txt puts this library in
 * LD_PRELOAD of every test). Never linked into quintess, never installed.
 *
 * The Vulkan loader dlclose()s the ICD (lavapipe, with LLVM) and the validation layer in
 * vkDestroyInstance. What those libraries keep allocated for the life of the process is then
 * reported by LeakSanitizer at exit with frames in "<unknown module>" (the code is unmapped), so
 * no library-name suppression in tools/lsan.supp can match it. This dlclose() keeps every module
 * mapped; LeakSanitizer then names the library that allocated, and the suppressions match only
 * those external libraries. Leaks from quintess code are still reported.
 *
 * Preloaded ahead of the ASan runtime, hence ASAN_OPTIONS=verify_asan_link_order=0 (this library
 * defines no allocation function, so ASan's interposition is unaffected). */
#include <stddef.h>

int dlclose(void* handle) {
    (void)handle;
    return 0;
}
