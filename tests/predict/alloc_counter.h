// Counts heap allocations in a stretch of code, for "allocates nothing" tests. Eigen
// allocates through malloc, not operator new, so malloc itself is interposed: on
// glibc a definition in the executable wins over libc's, and __libc_malloc is the
// real one. Elsewhere, and under AddressSanitizer (which owns malloc itself), the
// count is unavailable and the test skips. Include this from one test file of a binary
// only (it defines the functions); another file of the same binary defines
// ALLOC_COUNTER_DECLARATIONS_ONLY before including it.
#pragma once

#include <cstddef>

// gcc says __SANITIZE_ADDRESS__, clang answers __has_feature
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define HEAVESIM_MALLOC_IS_TAKEN 1
#endif
#endif
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(HEAVESIM_MALLOC_IS_TAKEN)
#define HEAVESIM_COUNT_MALLOC 1
#endif

namespace alloc_counter {

inline bool g_counting = false;
inline long g_count = 0;
inline void Start() { g_count = 0, g_counting = true; }
inline long Stop() { return g_counting = false, g_count; }

#if defined(HEAVESIM_COUNT_MALLOC)
inline constexpr bool kAvailable = true;
#else
inline constexpr bool kAvailable = false;
#endif

}  // namespace alloc_counter

#if defined(HEAVESIM_COUNT_MALLOC) && !defined(ALLOC_COUNTER_DECLARATIONS_ONLY)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  if (alloc_counter::g_counting) ++alloc_counter::g_count;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  if (alloc_counter::g_counting) ++alloc_counter::g_count;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  if (alloc_counter::g_counting) ++alloc_counter::g_count;
  return __libc_realloc(p, n);
}
}
#endif
