#pragma once
/// Whether this test program runs under a sanitizer, for the few long runs that repeat the code
/// path of a shorter test with other parameters or a longer horizon. Under AddressSanitizer +
/// UBSan (CI's clang stage, -O0) such a run costs 20 to 60 times its optimised time, and it finds
/// no memory error or undefined behaviour that the shorter test does not reach; the optimised
/// build (CI's first stage) still runs it and checks its claim.
#include <gtest/gtest.h>

namespace conga::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace conga::test

/// In a long test: skips it under a sanitizer, naming the shorter test that covers its path.
#define CONGA_SKIP_UNDER_SANITIZERS(covered_by)                               \
  if (::conga::test::kSanitized)                                              \
  GTEST_SKIP() << "a long run skipped under the sanitizers: " << (covered_by) \
               << " runs the same code; the optimised build runs this one"
