#pragma once
/// Translators T = 1 − ½ t e∞ = exp(−½ t e∞), t e∞ = t1 e1∞ + t2 e2∞ + t3 e3∞.
#include "conga/algebra/types.hpp"

namespace conga {

template <class T>
[[nodiscard]] constexpr Translator<T> translator(const T& x, const T& y, const T& z) {
  return Translator<T>{{T(1), T(-0.5) * x, T(-0.5) * y, T(-0.5) * z}};
}

}  // namespace conga
