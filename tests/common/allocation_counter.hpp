#pragma once
// Heap-allocation counters for allocation tests. Include in exactly one translation unit of a test
// program (it replaces the global allocation functions), before any other header:
//  1. a replacement of the global operator new family (standard C++; counts std:: containers,
//     std::function and anything else that uses new);
//  2. on glibc outside sanitizer builds, interposed malloc/calloc/realloc/aligned allocation that
//     forward to glibc's __libc_* entry points (counts Eigen's own aligned_malloc too);
//  3. Eigen's run-time check (EIGEN_RUNTIME_NO_MALLOC), with eigen_assert redefined to count
//     instead of abort so that it also works in release builds.
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

namespace allocation_test {
inline std::atomic<bool> counting{false};
inline std::atomic<long> new_calls{0};
inline std::atomic<long> malloc_calls{0};
inline std::atomic<long> eigen_refusals{0};
}  // namespace allocation_test

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                                     \
  do {                                                      \
    if (!(x)) allocation_test::eigen_refusals.fetch_add(1); \
  } while (false)

#include <gtest/gtest.h>

#include <Eigen/Core>

// ---- 1. operator new ---------------------------------------------------------------------------
namespace {
void* counted_new(std::size_t n) {
  if (allocation_test::counting.load()) allocation_test::new_calls.fetch_add(1);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_new(std::size_t n, std::align_val_t alignment) {
  if (allocation_test::counting.load()) allocation_test::new_calls.fetch_add(1);
  const std::size_t a = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(a, ((n == 0 ? 1 : n) + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) {
  return counted_new(n);
}
void* operator new[](std::size_t n) {
  return counted_new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return counted_aligned_new(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_aligned_new(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

// ---- 2. malloc (glibc, not under sanitizers, which own malloc themselves) ----------------------
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(__SANITIZE_MEMORY__)
#define CONGA_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define CONGA_TEST_SANITIZED 1
#endif
#endif
#if defined(__GLIBC__) && !defined(CONGA_TEST_SANITIZED)
#define CONGA_TEST_COUNTS_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
static void count_malloc() {
  if (allocation_test::counting.load()) allocation_test::malloc_calls.fetch_add(1);
}
void* malloc(std::size_t n) noexcept {
  count_malloc();
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) noexcept {
  count_malloc();
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  count_malloc();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  count_malloc();
  return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  count_malloc();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** p, std::size_t alignment, std::size_t n) noexcept {
  count_malloc();
  *p = __libc_memalign(alignment, n);
  return *p != nullptr ? 0 : ENOMEM;
}
}
#endif

namespace conga::test {

/// Heap traffic of `f()`, as seen by the three counters.
struct Traffic {
  long new_calls = 0, malloc_calls = 0, eigen_refusals = 0;
  [[nodiscard]] long total() const { return new_calls + malloc_calls + eigen_refusals; }
};
template <class F>
Traffic traffic_of(F&& f) {
  allocation_test::new_calls = allocation_test::malloc_calls = allocation_test::eigen_refusals = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  allocation_test::counting = true;
  f();
  allocation_test::counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return {allocation_test::new_calls.load(), allocation_test::malloc_calls.load(),
          allocation_test::eigen_refusals.load()};
}

inline ::testing::AssertionResult no_traffic(const Traffic& t) {
  if (t.total() == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "operator new " << t.new_calls << ", malloc "
                                       << t.malloc_calls << ", Eigen " << t.eigen_refusals;
}

}  // namespace conga::test
