#pragma once
/// The value part of a scalar (double, float or an autodiff type such as ceres::Jet), for checks
/// that must not depend on derivatives. Part of the common layer: every module may include it.
#include <type_traits>

namespace conga::detail {

/// The real value of a scalar: itself for arithmetic types, `.a` (recursively) for ceres::Jet
/// and other dual-number types that follow its layout, lane 0 for a pack of lanes
/// (conga::Lanes, whose checked values are constants broadcast to every lane).
template <class T>
[[nodiscard]] constexpr double value_of(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else if constexpr (requires { T::lanes; }) {
    return value_of(x[0]);
  } else {
    return value_of(x.a);
  }
}

}  // namespace conga::detail
