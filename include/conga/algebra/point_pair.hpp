#pragma once
/// Point pairs P = X1 ∧ X2 (outer-product form).
#include <cmath>
#include <utility>

#include "conga/algebra/point.hpp"
#include "conga/algebra/products.hpp"

namespace conga {

template <class T>
[[nodiscard]] constexpr PointPair<T> point_pair(const Point<T>& a, const Point<T>& b) {
  return a ^ b;
}

/// The two points of P = A ∧ B, in that order, normalised.
///
/// For normalised A, B: P² = (A·B)² ≥ 0 and e∞⌋P = A − B, and (P ∓ √P²)(e∞⌋P) = 2(A·B)·{A, B}.
/// A point pair with P² < 0 (an imaginary pair, e.g. a circle meeting a line it misses) has no real
/// points; √P² is then taken as 0 and both results are the pair's centre (documented fallback).
/// A zero pair (A = B) gives non-finite points.
template <class T>
[[nodiscard]] std::pair<Point<T>, Point<T>> points(const PointPair<T>& P) {
  using std::sqrt;
  const T square = scalar_product(P, P);
  const T root = square > T(0) ? sqrt(square) : T(0);
  const Point<T> direction = left_contraction(infinity<T>(), P);
  const Multivector<T, masks::scalar> s{{root}};
  const Point<T> first = grade<1>((P - s) * direction);
  const Point<T> second = grade<1>((P + s) * direction);
  return {normalized_point(first), normalized_point(second)};
}

}  // namespace conga
