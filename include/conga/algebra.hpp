#pragma once
/// conga's algebra: CGA G(4,1) multivectors, products, primitives, versors, exp and log.
/// Everything but `conga/algebra/eigen.hpp` is free of Eigen.
#include "conga/algebra/basis.hpp"
#include "conga/algebra/circle.hpp"
#include "conga/algebra/expression.hpp"
#include "conga/algebra/jacobian.hpp"
#include "conga/algebra/line.hpp"
#include "conga/algebra/motor.hpp"
#include "conga/algebra/multivector.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/plane.hpp"
#include "conga/algebra/point.hpp"
#include "conga/algebra/point_pair.hpp"
#include "conga/algebra/products.hpp"
#include "conga/algebra/rotor.hpp"
#include "conga/algebra/sphere.hpp"
#include "conga/algebra/translator.hpp"
#include "conga/algebra/types.hpp"
#include "conga/algebra/versor.hpp"
#if __has_include("conga/algebra/exp_log.hpp")
#include "conga/algebra/exp_log.hpp"
#endif
