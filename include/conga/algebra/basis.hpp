#pragma once
/// The 32 basis blades of CGA G(4,1) in the null basis e1 e2 e3 e0 e∞, and the compile-time
/// product of two of them.
///
/// A blade is named by the ordered list of its vectors (e31 = e3∧e1). Internally it is stored as a
/// 5-bit mask over (e1, e2, e3, e0, e∞) with a sign relative to the wedge in increasing bit order.
/// The null basis is not orthogonal (e0·e∞ = −1), so the product of two basis blades is computed by
/// expanding both in the orthogonal basis e1 e2 e3 e+ e− (e+² = 1, e−² = −1) with
///   e0 = ½(e− − e+),  e∞ = e+ + e−,
/// multiplying there with the usual bit-mask rule, and mapping the result back. The product of two
/// null-basis blades can have up to four terms (e0 e∞ = −1 + e0∧e∞).
#include <array>
#include <bit>
#include <cstdint>

namespace conga {

/// A set of basis blades: bit i set <=> blade i (in the order of `blade` below) is present.
/// A scoped enumeration rather than a plain integer so that compiler messages name the common
/// types (`Multivector<double, conga::Mask::motor>`); the sets are built with |, & and ~.
enum class Mask : std::uint32_t;

/// Basis blade indices. Storage inside every multivector follows this order.
namespace blade {
// clang-format off
inline constexpr int scalar = 0;
inline constexpr int e1 = 1, e2 = 2, e3 = 3, e0 = 4, einf = 5;
inline constexpr int e23 = 6, e31 = 7, e12 = 8, e1inf = 9, e2inf = 10, e3inf = 11,
                     e01 = 12, e02 = 13, e03 = 14, e0inf = 15;
inline constexpr int e123 = 16, e23inf = 17, e31inf = 18, e12inf = 19, e01inf = 20, e02inf = 21,
                     e03inf = 22, e023 = 23, e031 = 24, e012 = 25;
inline constexpr int e123inf = 26, e023inf = 27, e031inf = 28, e012inf = 29, e1230 = 30;
inline constexpr int e1230inf = 31;
// clang-format on
inline constexpr int count = 32;
}  // namespace blade

namespace detail {

/// Vector ids: 1 = e1, 2 = e2, 3 = e3, 4 = e0, 5 = e∞ (bit id-1 of the mask).
struct BladeName {
  int vectors[5];
  int size;
};

// clang-format off
inline constexpr BladeName blade_names[32] = {
    {{}, 0},
    {{1}, 1}, {{2}, 1}, {{3}, 1}, {{4}, 1}, {{5}, 1},
    {{2, 3}, 2}, {{3, 1}, 2}, {{1, 2}, 2}, {{1, 5}, 2}, {{2, 5}, 2}, {{3, 5}, 2},
    {{4, 1}, 2}, {{4, 2}, 2}, {{4, 3}, 2}, {{4, 5}, 2},
    {{1, 2, 3}, 3}, {{2, 3, 5}, 3}, {{3, 1, 5}, 3}, {{1, 2, 5}, 3}, {{4, 1, 5}, 3},
    {{4, 2, 5}, 3}, {{4, 3, 5}, 3}, {{4, 2, 3}, 3}, {{4, 3, 1}, 3}, {{4, 1, 2}, 3},
    {{1, 2, 3, 5}, 4}, {{4, 2, 3, 5}, 4}, {{4, 3, 1, 5}, 4}, {{4, 1, 2, 5}, 4}, {{1, 2, 3, 4}, 4},
    {{1, 2, 3, 4, 5}, 5}};
inline constexpr const char* blade_strings[32] = {
    "1", "e1", "e2", "e3", "e0", "einf",
    "e23", "e31", "e12", "e1inf", "e2inf", "e3inf", "e01", "e02", "e03", "e0inf",
    "e123", "e23inf", "e31inf", "e12inf", "e01inf", "e02inf", "e03inf", "e023", "e031", "e012",
    "e123inf", "e023inf", "e031inf", "e012inf", "e1230", "e1230inf"};
// clang-format on

struct BasisBlade {
  unsigned bits;  ///< canonical mask over (e1 e2 e3 e0 e∞)
  int sign;       ///< blade = sign · (wedge of its vectors in increasing bit order)
};

constexpr BasisBlade make_basis_blade(const BladeName& name) {
  int v[5] = {};
  unsigned bits = 0;
  for (int i = 0; i < name.size; ++i) {
    v[i] = name.vectors[i];
    bits |= 1u << (v[i] - 1);
  }
  int sign = 1;  // bubble sort; each swap flips the sign
  for (int i = 0; i < name.size; ++i)
    for (int j = 0; j + 1 < name.size - i; ++j)
      if (v[j] > v[j + 1]) {
        const int t = v[j];
        v[j] = v[j + 1];
        v[j + 1] = t;
        sign = -sign;
      }
  return {bits, sign};
}

constexpr std::array<BasisBlade, 32> make_basis() {
  std::array<BasisBlade, 32> b{};
  for (int i = 0; i < 32; ++i) b[i] = make_basis_blade(blade_names[i]);
  return b;
}
inline constexpr std::array<BasisBlade, 32> basis = make_basis();

constexpr std::array<int, 32> make_index_of_bits() {
  std::array<int, 32> idx{};
  for (int i = 0; i < 32; ++i) idx[basis[i].bits] = i;
  return idx;
}
inline constexpr std::array<int, 32> index_of_bits = make_index_of_bits();

constexpr int grade_of(int blade_index) {
  return std::popcount(basis[blade_index].bits);
}

/// Up to 8 (mask, coefficient) pairs; duplicates are merged on insertion.
struct TermList {
  int size = 0;
  unsigned bits[8] = {};
  double coef[8] = {};
  constexpr void add(unsigned b, double c) {
    for (int i = 0; i < size; ++i)
      if (bits[i] == b) {
        coef[i] += c;
        return;
      }
    bits[size] = b;
    coef[size] = c;
    ++size;
  }
};

/// Canonical null blade -> orthogonal basis (e1 e2 e3 e+ e−; bits 8 = e+, 16 = e−).
constexpr TermList null_to_orthogonal(unsigned b) {
  const unsigned euclidean = b & 7u;
  const bool has_origin = b & 8u, has_infinity = b & 16u;
  TermList r;
  if (!has_origin && !has_infinity) {
    r.add(euclidean, 1.0);
  } else if (has_origin && !has_infinity) {  // e0 = −½ e+ + ½ e−
    r.add(euclidean | 8u, -0.5);
    r.add(euclidean | 16u, 0.5);
  } else if (!has_origin && has_infinity) {  // e∞ = e+ + e−
    r.add(euclidean | 8u, 1.0);
    r.add(euclidean | 16u, 1.0);
  } else {  // e0 ∧ e∞ = −e+ ∧ e−
    r.add(euclidean | 24u, -1.0);
  }
  return r;
}

/// Canonical orthogonal blade -> null basis (e+ = ½e∞ − e0, e− = ½e∞ + e0).
constexpr TermList orthogonal_to_null(unsigned b) {
  const unsigned euclidean = b & 7u;
  const bool has_plus = b & 8u, has_minus = b & 16u;
  TermList r;
  if (!has_plus && !has_minus) {
    r.add(euclidean, 1.0);
  } else if (has_plus && !has_minus) {
    r.add(euclidean | 16u, 0.5);
    r.add(euclidean | 8u, -1.0);
  } else if (!has_plus && has_minus) {
    r.add(euclidean | 16u, 0.5);
    r.add(euclidean | 8u, 1.0);
  } else {  // e+ ∧ e− = −e0 ∧ e∞
    r.add(euclidean | 24u, -1.0);
  }
  return r;
}

/// Sign of reordering the product of canonical blades a b into canonical order.
constexpr int reordering_sign(unsigned a, unsigned b) {
  a >>= 1;
  int swaps = 0;
  while (a != 0) {
    swaps += std::popcount(a & b);
    a >>= 1;
  }
  return (swaps & 1) ? -1 : 1;
}

/// Geometric product of canonical orthogonal blades; e− (bit 16) squares to −1.
constexpr double orthogonal_product_sign(unsigned a, unsigned b) {
  int s = reordering_sign(a, b);
  if (a & b & 16u) s = -s;
  return s;
}

/// Geometric product of two of our basis blades, as coefficients on our basis blades.
constexpr TermList basis_product(int i, int j) {
  const TermList a = null_to_orthogonal(basis[i].bits);
  const TermList b = null_to_orthogonal(basis[j].bits);
  TermList canonical;
  for (int p = 0; p < a.size; ++p)
    for (int q = 0; q < b.size; ++q) {
      const unsigned ab = a.bits[p] ^ b.bits[q];
      const double c = a.coef[p] * b.coef[q] * orthogonal_product_sign(a.bits[p], b.bits[q]);
      const TermList back = orthogonal_to_null(ab);
      for (int r = 0; r < back.size; ++r) canonical.add(back.bits[r], c * back.coef[r]);
    }
  TermList out;  // re-express on our signed basis and drop cancelled terms
  for (int r = 0; r < canonical.size; ++r) {
    if (canonical.coef[r] == 0.0) continue;
    const int k = index_of_bits[canonical.bits[r]];
    out.add(static_cast<unsigned>(k),
            canonical.coef[r] * basis[i].sign * basis[j].sign * basis[k].sign);
  }
  return out;
}

}  // namespace detail

/// Mask helpers.
[[nodiscard]] constexpr std::uint32_t bits_of(Mask m) {
  return static_cast<std::uint32_t>(m);
}
[[nodiscard]] constexpr Mask operator|(Mask a, Mask b) {
  return Mask(bits_of(a) | bits_of(b));
}
[[nodiscard]] constexpr Mask operator&(Mask a, Mask b) {
  return Mask(bits_of(a) & bits_of(b));
}
[[nodiscard]] constexpr Mask operator^(Mask a, Mask b) {
  return Mask(bits_of(a) ^ bits_of(b));
}
[[nodiscard]] constexpr Mask operator~(Mask a) {
  return Mask(~bits_of(a));
}
constexpr Mask& operator|=(Mask& a, Mask b) {
  return a = a | b;
}
constexpr Mask& operator&=(Mask& a, Mask b) {
  return a = a & b;
}
/// Whether the set holds no blade.
[[nodiscard]] constexpr bool empty(Mask m) {
  return bits_of(m) == 0u;
}
constexpr Mask bit(int blade_index) {
  return Mask(std::uint32_t{1} << blade_index);
}
constexpr int mask_size(Mask m) {
  return std::popcount(bits_of(m));
}
constexpr bool contains(Mask m, int blade_index) {
  return (bits_of(m) >> blade_index) & 1u;
}
/// Position of a blade inside the storage of a multivector of mask m.
constexpr int storage_index(Mask m, int blade_index) {
  return std::popcount(bits_of(m) & (bits_of(bit(blade_index)) - 1u));
}
/// The blades of grade g.
constexpr Mask grade_mask(int g) {
  Mask m{};
  for (int i = 0; i < 32; ++i)
    if (detail::grade_of(i) == g) m |= bit(i);
  return m;
}
/// Blades that contain e∞ as a factor (a flat is spanned only by these; motors preserve that).
constexpr Mask infinity_mask() {
  Mask m{};
  for (int i = 0; i < 32; ++i)
    if (detail::basis[i].bits & 16u) m |= bit(i);
  return m;
}

}  // namespace conga
