#pragma once
/// A slow, independent CGA: dense 32-coefficient multivectors multiplied in the orthogonal basis
/// e1 e2 e3 e+ e− with the textbook bit-mask rule, and a change of basis to conga's signed null
/// blades built at run time by wedging the vectors of each blade (e0 = ½(e− − e+), e∞ = e+ + e−).
/// It shares no code with include/conga/algebra: its only input is the list of blade names.
#include <Eigen/Dense>
#include <array>
#include <bit>
#include <vector>

namespace conga::test {

using Dense32 = Eigen::Matrix<double, 32, 1>;

inline double orthogonal_blade_sign(unsigned a, unsigned b) {
  int swaps = 0;
  for (unsigned x = a >> 1; x != 0; x >>= 1) swaps += std::popcount(x & b);
  double s = (swaps % 2) ? -1.0 : 1.0;
  if (a & b & 16u) s = -s;  // e−² = −1
  return s;
}

/// Geometric product in the orthogonal basis, indexed by bit mask.
inline Dense32 orthogonal_product(const Dense32& a, const Dense32& b) {
  Dense32 r = Dense32::Zero();
  for (unsigned i = 0; i < 32; ++i)
    for (unsigned j = 0; j < 32; ++j)
      if (a[i] != 0.0 && b[j] != 0.0) r[i ^ j] += orthogonal_blade_sign(i, j) * a[i] * b[j];
  return r;
}

inline Dense32 orthogonal_outer(const Dense32& a, const Dense32& b) {
  Dense32 r = Dense32::Zero();
  for (unsigned i = 0; i < 32; ++i)
    for (unsigned j = 0; j < 32; ++j)
      if ((i & j) == 0) r[i ^ j] += orthogonal_blade_sign(i, j) * a[i] * b[j];
  return r;
}

/// Our blade order, written as vector lists (1..3 = e1..e3, 4 = e0, 5 = e∞).
inline const std::vector<std::vector<int>>& blade_vectors() {
  static const std::vector<std::vector<int>> names = {
      {},           {1},          {2},          {3},
      {4},          {5},          {2, 3},       {3, 1},
      {1, 2},       {1, 5},       {2, 5},       {3, 5},
      {4, 1},       {4, 2},       {4, 3},       {4, 5},
      {1, 2, 3},    {2, 3, 5},    {3, 1, 5},    {1, 2, 5},
      {4, 1, 5},    {4, 2, 5},    {4, 3, 5},    {4, 2, 3},
      {4, 3, 1},    {4, 1, 2},    {1, 2, 3, 5}, {4, 2, 3, 5},
      {4, 3, 1, 5}, {4, 1, 2, 5}, {1, 2, 3, 4}, {1, 2, 3, 4, 5}};
  return names;
}

inline Dense32 orthogonal_vector(int v) {
  Dense32 r = Dense32::Zero();
  switch (v) {
    case 1:
      r[1] = 1;
      break;
    case 2:
      r[2] = 1;
      break;
    case 3:
      r[4] = 1;
      break;
    case 4:
      r[8] = -0.5;
      r[16] = 0.5;
      break;  // e0 = ½(e− − e+)
    case 5:
      r[8] = 1;
      r[16] = 1;
      break;  // e∞ = e+ + e−
  }
  return r;
}

/// Column i: our blade i in the orthogonal basis.
inline const Eigen::Matrix<double, 32, 32>& null_to_orthogonal_matrix() {
  static const Eigen::Matrix<double, 32, 32> m = [] {
    Eigen::Matrix<double, 32, 32> out;
    for (int i = 0; i < 32; ++i) {
      Dense32 b = Dense32::Zero();
      b[0] = 1.0;
      for (int v : blade_vectors()[static_cast<std::size_t>(i)])
        b = orthogonal_outer(b, orthogonal_vector(v));
      out.col(i) = b;
    }
    return out;
  }();
  return m;
}
inline const Eigen::Matrix<double, 32, 32>& orthogonal_to_null_matrix() {
  static const Eigen::Matrix<double, 32, 32> m = null_to_orthogonal_matrix().inverse();
  return m;
}

inline int blade_grade(int i) {
  return static_cast<int>(blade_vectors()[static_cast<std::size_t>(i)].size());
}

/// Reference geometric product on our (null, signed) blade coefficients.
inline Dense32 reference_product(const Dense32& a, const Dense32& b) {
  const auto& to = null_to_orthogonal_matrix();
  return orthogonal_to_null_matrix() * orthogonal_product(to * a, to * b);
}

inline Dense32 grade_part(const Dense32& x, int g) {
  Dense32 r = Dense32::Zero();
  for (int i = 0; i < 32; ++i)
    if (blade_grade(i) == g) r[i] = x[i];
  return r;
}

enum class RefKind { geometric, outer, left_contraction, right_contraction, scalar, commutator };

/// Products defined from the geometric product by grade selection on homogeneous parts.
inline Dense32 reference(RefKind kind, const Dense32& a, const Dense32& b) {
  if (kind == RefKind::geometric) return reference_product(a, b);
  if (kind == RefKind::commutator) return 0.5 * (reference_product(a, b) - reference_product(b, a));
  Dense32 r = Dense32::Zero();
  for (int ga = 0; ga <= 5; ++ga)
    for (int gb = 0; gb <= 5; ++gb) {
      const Dense32 a_part = grade_part(a, ga), b_part = grade_part(b, gb);
      // A zero part contributes exact zeros: skipping it changes no bit of r, and makes the
      // blade-pair tests (one grade each) 36 times cheaper, which matters at -O0 under ASan.
      if (a_part.isZero(0) || b_part.isZero(0)) continue;
      const Dense32 ab = reference_product(a_part, b_part);
      int want = -1;
      if (kind == RefKind::outer) want = ga + gb;
      if (kind == RefKind::left_contraction) want = gb - ga;
      if (kind == RefKind::right_contraction) want = ga - gb;
      if (kind == RefKind::scalar) want = 0;
      if (want >= 0 && want <= 5) r += grade_part(ab, want);
    }
  return r;
}

}  // namespace conga::test
