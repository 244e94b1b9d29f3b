#pragma once
/// Joint friction of the Franka Emika Panda identified by Gaz et al., "Dynamic Identification of
/// the Franka Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based
/// Optimization", IEEE RA-L 4(4), 2019, supplementary material: Table I (sigmoid model) and
/// Table III (linear model). Figures only; see friction.hpp for the models and the sign.
#include "conga/dynamics/friction.hpp"

namespace conga::dynamics {

/// The Panda's friction coefficients for `model` (FrictionModel::none gives the default, off).
template <class T>
inline JointFriction<T, 7> franka_panda_friction(FrictionModel model = FrictionModel::sigmoid) {
  JointFriction<T, 7> f;
  f.model = model;
  f.phi1 << T(0.54615), T(0.87224), T(0.64068), T(1.2794), T(0.83904), T(0.30301), T(0.56489);
  f.phi2 << T(5.1181), T(9.0657), T(10.136), T(5.5903), T(8.3469), T(17.133), T(10.336);
  f.phi3 << T(0.039533), T(0.025882), T(-0.04607), T(0.036194), T(0.026226), T(-0.021047),
      T(0.0035526);
  f.viscous << T(0.0665), T(0.1987), T(0.0399), T(0.2257), T(0.1023), T(-0.0132), T(0.0638);
  f.coulomb << T(0.2450), T(0.1523), T(0.1827), T(0.3591), T(0.2669), T(0.1658), T(0.2109);
  f.offset << T(-0.1073), T(-0.1566), T(-0.0686), T(-0.2522), T(0.0045), T(0.0910), T(-0.0127);
  return f;
}

}  // namespace conga::dynamics
