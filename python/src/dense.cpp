// The general multivector products, in a translation unit of their own (each is a 32 x 32
// expression the compiler unrolls).
#include "multivector.hpp"

namespace conga::python {

Dense<double> dense_geometric(const Dense<double>& a, const Dense<double>& b) {
  return a * b;
}
Dense<double> dense_outer(const Dense<double>& a, const Dense<double>& b) {
  return a ^ b;
}
Dense<double> dense_inner(const Dense<double>& a, const Dense<double>& b) {
  return a | b;
}
Dense<double> dense_left_contraction(const Dense<double>& a, const Dense<double>& b) {
  return left_contraction(a, b);
}
Dense<double> dense_right_contraction(const Dense<double>& a, const Dense<double>& b) {
  return right_contraction(a, b);
}
Dense<double> dense_dual(const Dense<double>& a) {
  return dual(a);
}
Dense<double> dense_undual(const Dense<double>& a) {
  return undual(a);
}

Dense<double> dense_grade(const Dense<double>& a, int k) {
  switch (k) {
    case 0:
      return to_dense(eval(grade<0>(a)));
    case 1:
      return to_dense(eval(grade<1>(a)));
    case 2:
      return to_dense(eval(grade<2>(a)));
    case 3:
      return to_dense(eval(grade<3>(a)));
    case 4:
      return to_dense(eval(grade<4>(a)));
    case 5:
      return to_dense(eval(grade<5>(a)));
    default:
      throw std::invalid_argument("Multivector.grade: k must be in 0..5, got " + std::to_string(k));
  }
}

}  // namespace conga::python
