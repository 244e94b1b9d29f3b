#pragma once
/// Packs ↔ rows: W quantities held as packs of W lanes (lane k belongs to input row k) written
/// out as W rows of consecutive doubles, by an in-register transpose.
///
/// A batch computes in packs, but its callers want rows (an (n, 8) array of motors, (n, 6, N)
/// Jacobians). Element by element, every double of the result is one extract from a vector and
/// one scalar store; a W × W block transposed by shuffles (log2 W stages of W two-source
/// shuffles) costs about half an instruction per double, and the block's rows are stored as
/// whole vectors. In a batch, which is throughput-bound, the element-by-element copy-out measured
/// about a tenth of FK + geometric Jacobian. The values are only moved, never computed, so the
/// bits are those of the packs.
#include <cstddef>
#include <utility>

#include "conga/common/lanes.hpp"

namespace conga::detail {

#if defined(__GNUC__) || defined(__clang__)
/// Transposes the W × W block whose row m is v[m] (v[m][k]: quantity m of row k), in place:
/// afterwards v[k][m] is quantity m of row k.
template <int W, class V>
CONGA_LANES_INLINE void transpose_square(V* v) {
  if constexpr (W == 2) {
    const V a = v[0], b = v[1];
    v[0] = __builtin_shufflevector(a, b, 0, 2);
    v[1] = __builtin_shufflevector(a, b, 1, 3);
  } else if constexpr (W == 4) {
    // Pairs of rows interleaved, then the halves of rows two apart combined.
    const V t0 = __builtin_shufflevector(v[0], v[1], 0, 4, 2, 6);
    const V t1 = __builtin_shufflevector(v[0], v[1], 1, 5, 3, 7);
    const V t2 = __builtin_shufflevector(v[2], v[3], 0, 4, 2, 6);
    const V t3 = __builtin_shufflevector(v[2], v[3], 1, 5, 3, 7);
    v[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    v[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    v[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    v[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  } else {
    static_assert(W == 8, "packs of 2, 4 or 8 lanes");
    // The same three times, on blocks of 1, 2 and 4 elements.
    V t[8], u[8];
    for (int j = 0; j < 8; j += 2) {
      t[j] = __builtin_shufflevector(v[j], v[j + 1], 0, 8, 2, 10, 4, 12, 6, 14);
      t[j + 1] = __builtin_shufflevector(v[j], v[j + 1], 1, 9, 3, 11, 5, 13, 7, 15);
    }
    for (int j : {0, 1, 4, 5}) {
      u[j] = __builtin_shufflevector(t[j], t[j + 2], 0, 1, 8, 9, 4, 5, 12, 13);
      u[j + 2] = __builtin_shufflevector(t[j], t[j + 2], 2, 3, 10, 11, 6, 7, 14, 15);
    }
    for (int j = 0; j < 4; ++j) {
      v[j] = __builtin_shufflevector(u[j], u[j + 4], 0, 1, 2, 3, 8, 9, 10, 11);
      v[j + 4] = __builtin_shufflevector(u[j], u[j + 4], 4, 5, 6, 7, 12, 13, 14, 15);
    }
  }
}

/// A pack into a vector. One whole-object copy per pack, as in Lanes' own operations (which the
/// compilers turn into one vector load): copying a block of consecutive packs into an array of
/// vectors in a loop became one merged block copy through the stack, in 16-byte pieces under
/// -mtune=haswell, then read back as 32-byte vectors, which stalls on store forwarding. Through a
/// reference, not a return value: no signature carries a vector type (see Lanes).
template <int W>
CONGA_LANES_INLINE void load_vector(typename Lanes<W>::Vector& v, const Lanes<W>& p) {
  __builtin_memcpy(&v, p.v, sizeof v);
}

template <int W, int Count, int M, class Pack, int... R>
CONGA_LANES_INLINE void store_block(const Pack& pack,
                                    double* out,
                                    std::integer_sequence<int, R...>) {
  using V = typename Lanes<W>::Vector;
  V v[W];
  (load_vector<W>(v[R], pack(M + R)), ...);
  transpose_square<W>(v);
  (__builtin_memcpy(out + static_cast<std::ptrdiff_t>(R) * Count + M, &v[R], sizeof(V)), ...);
}

template <int W, int Count, class Pack, int... B>
CONGA_LANES_INLINE void store_blocks([[maybe_unused]] const Pack& pack,
                                     [[maybe_unused]] double* out,
                                     std::integer_sequence<int, B...>) {
  (store_block<W, Count, B * W>(pack, out, std::make_integer_sequence<int, W>{}), ...);
}
#endif

/// Writes Count quantities of W rows: out[k · Count + m] = pack(m)[k] for k < W, m < Count.
/// `pack(m)` returns quantity m as a const Lanes<W>&. Whole W × W blocks go through
/// transpose_square when W ≤ native_lanes, the last Count mod W quantities (and every quantity of
/// a wider pack) element by element. The blocks are unrolled
/// at compile time, so that `pack`'s index arithmetic folds to constant offsets.
template <int W, int Count, class Pack>
CONGA_LANES_INLINE void store_rows(const Pack& pack, double* out) {
#if defined(__GNUC__) || defined(__clang__)
  // Only up to the registers' width: wider generic vectors are split by the compiler, partly
  // through memory, and their shuffles measured slower than the element-by-element copy.
  constexpr int blocks = (W == 2 || W == 4 || W == 8) && W <= native_lanes ? Count / W : 0;
  store_blocks<W, Count>(pack, out, std::make_integer_sequence<int, blocks>{});
#else
  constexpr int blocks = 0;
#endif
  for (int m = blocks * W; m < Count; ++m)
    for (int k = 0; k < W; ++k) out[static_cast<std::ptrdiff_t>(k) * Count + m] = pack(m)[k];
}

}  // namespace conga::detail
