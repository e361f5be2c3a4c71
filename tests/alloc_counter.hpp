// Test-only: count heap allocations (malloc, so Eigen and operator new are both seen) made
// while a scope is active. Include in exactly one file per test program. glibc only; under
// AddressSanitizer the counter is unavailable (ASan owns malloc) and tests should skip.
#pragma once

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define THROWKIT_ALLOC_COUNTER 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define THROWKIT_ALLOC_COUNTER 0
#endif
#endif
#ifndef THROWKIT_ALLOC_COUNTER
#define THROWKIT_ALLOC_COUNTER 1
#endif

namespace lp_test {
inline bool g_counting = false;
inline long g_allocations = 0;

//! Counts allocations from construction to destruction.
struct AllocScope {
  AllocScope() { g_allocations = 0; g_counting = true; }
  ~AllocScope() { g_counting = false; }
  long count() const { return g_allocations; }
};
}  // namespace lp_test

#if THROWKIT_ALLOC_COUNTER
// Interpose malloc for the whole process and forward to glibc's own implementation.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) noexcept {
  if (lp_test::g_counting) ++lp_test::g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) noexcept {
  if (lp_test::g_counting) ++lp_test::g_allocations;
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) noexcept {
  if (lp_test::g_counting) ++lp_test::g_allocations;
  return __libc_realloc(p, n);
}
}
#endif
