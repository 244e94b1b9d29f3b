#pragma once
/// CONGA_KINEMATICS_ALWAYS_INLINE: forces inlining of the small per-joint helpers of the forward
/// kinematics loop. Out of line, each would return its motor or vector through memory, which
/// measured 30–50 % slower on the Panda benchmark.
#if !defined(CONGA_KINEMATICS_ALWAYS_INLINE)
#if defined(__GNUC__) || defined(__clang__)
#define CONGA_KINEMATICS_ALWAYS_INLINE [[gnu::always_inline]] inline
#elif defined(_MSC_VER)
#define CONGA_KINEMATICS_ALWAYS_INLINE __forceinline
#else
#define CONGA_KINEMATICS_ALWAYS_INLINE inline
#endif
#endif

/// CONGA_KINEMATICS_FLATTEN: inline every call made by the function, recursively (g++, clang),
/// for the batch loops (kinematics/batch.hpp).
#if !defined(CONGA_KINEMATICS_FLATTEN)
#if defined(__GNUC__) || defined(__clang__)
#define CONGA_KINEMATICS_FLATTEN [[gnu::flatten]]
#else
#define CONGA_KINEMATICS_FLATTEN
#endif
#endif
