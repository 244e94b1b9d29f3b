#pragma once
/// Storage with one entry per moving joint of a chain: the container every chain, kinematics
/// result and dynamics model uses (the dynamics call it `PerBody`: body i is the link that
/// joint i moves, so there are as many bodies as moving joints).
#include <Eigen/Core>
#include <array>
#include <type_traits>
#include <vector>

namespace conga {

/// `std::array<X, N>` for a compile-time joint count N > 0, `std::vector<X>` for
/// N = Eigen::Dynamic (sized by the owner at construction).
template <class X, int N>
using PerJoint =
    std::conditional_t<N == Eigen::Dynamic, std::vector<X>, std::array<X, (N > 0 ? N : 1)>>;

}  // namespace conga
