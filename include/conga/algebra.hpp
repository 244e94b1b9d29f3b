#pragma once
/// conga's algebra: CGA G(4,1) multivectors, products, primitives, versors, exp and log.
/// Free of Eigen; `conga/algebra/eigen.hpp` (interop) and `conga/algebra/product_matrix.hpp`
/// (products as matrices) use it and are included on their own.
#include "conga/algebra/basis.hpp"
#include "conga/algebra/circle.hpp"
#include "conga/algebra/exp_log.hpp"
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
