// Guide: Eigen in and out (docs/guide/eigen.md).
#include <Eigen/Geometry>
#include <cmath>
#include <conga/algebra.hpp>
#include <conga/algebra/eigen.hpp>
#include <conga/kinematics.hpp>
#include <conga/robots.hpp>
#include <cstdio>
#include <vector>

int main() {
  using namespace conga;
  // Poses in: an Eigen isometry (or a 4×4 matrix, or a quaternion and a translation) → motor.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  X.pretranslate(Eigen::Vector3d(0.1, 0.2, 0.3));
  const Motor<double> M = motor_from_isometry(X);
  const Motor<double> from_matrix = motor_from_matrix(Eigen::Matrix4d(X.matrix()));

  // Poses out: matrix, isometry, quaternion, translation.
  const Eigen::Matrix4d H = to_matrix(M);
  const Eigen::Quaterniond r = to_quaternion(M);
  const Eigen::Vector3d t = translation_vector(M);
  std::printf("t = (%.2f, %.2f, %.2f), rotation angle %.3f rad\n", t.x(), t.y(), t.z(),
              2 * std::acos(r.w()));

  // Points: Eigen vector → conformal point → Eigen vector.
  const Point<double> P = point(Eigen::Vector3d(1.0, 0.0, 0.0));
  const Eigen::Vector3d moved = position_vector(apply(M, P));

  // Coefficients as an Eigen map (no copy), in the order of docs/conventions.md §1.
  const auto coefficients = as_eigen(M);  // Eigen::Map of the 8 motor coefficients

  // Joint vectors: any Eigen expression of the right size, e.g. a Map over your own buffer.
  const Chain<double, 7> panda = robots::franka_panda<double>();
  std::vector<double> buffer = {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};
  const Eigen::Map<const Eigen::Matrix<double, 7, 1>> q(buffer.data());
  const Motor<double> tcp = panda.end_effector(q);

  // Jacobians of exp/log come as conga::Jacobian (row-major std::array): to_eigen converts.
  Jacobian<double, 6, 8> J_b_m;
  const MotorBivector<double> B = log(M, &J_b_m);
  const Eigen::Matrix<double, 6, 8> J = to_eigen(J_b_m);

  const double error = (H - X.matrix()).cwiseAbs().maxCoeff() +
                       (moved - X * Eigen::Vector3d(1.0, 0.0, 0.0)).norm() +
                       (to_matrix(from_matrix) - H).cwiseAbs().maxCoeff();
  // log M is the half-angle bivector: its e12 coefficient is −0.3/2 for the 0.3 rad turn about z.
  std::printf("round trip error %.1e, log(M) e12 = %.3f, M[0] = %.3f, TCP z = %.3f\n", error, B[2],
              coefficients[0], translation_vector(tcp).z());
  return error < 1e-12 && std::abs(B[2] + 0.15) < 1e-12 && J.allFinite() ? 0 : 1;
}
