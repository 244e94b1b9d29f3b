#pragma once
/// conga's kinematics: joints, serial chains, forward kinematics motors, analytic (motor) and
/// geometric (twist) Jacobians, joint limits and link inertial data.
#include "conga/kinematics/chain.hpp"
#include "conga/kinematics/jacobian_frame.hpp"
#include "conga/kinematics/joint.hpp"
#include "conga/kinematics/link_inertial.hpp"
#include "conga/kinematics/twist.hpp"
