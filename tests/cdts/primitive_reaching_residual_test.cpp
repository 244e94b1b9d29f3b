// Primitive reaching residual (eq. 16) with relative, absolute and arm motors and plane, sphere,
// circle and line targets: Jacobians vs finite differences, zero when the point lies on X_d.
#include "conga/cdts/primitive_reaching_residual.hpp"

#include "residual_test_util.hpp"

namespace conga {
namespace {

using cdts::Motion;

TEST(PrimitiveReachingResidual, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(71);
  const auto system = test::panda_system();
  const Plane<double> table_plane = plane(std::array<double, 3>{0.1, -0.2, 1.0}, 1.2);
  const Sphere<double> ball = sphere(std::array<double, 3>{0.3, 0.1, 1.4}, 0.25);
  const Circle<double> ring =
      circle(std::array<double, 3>{0.4, 0.0, 1.3}, std::array<double, 3>{0.0, 0.3, 1.0}, 0.2);
  const Line<double> rail =
      line(std::array<double, 3>{0.5, 0.0, 1.2}, std::array<double, 3>{0, 1, 0});
  const Point<double> tip = point(0.0, 0.0, 0.05);
  for (const Motion motion : {Motion::arm1, Motion::arm2, Motion::relative, Motion::absolute}) {
    const std::string m = "motion " + std::to_string(int(motion));
    test::expect_residual_jacobians(
        rng, system,
        [&](auto ws) {
          return cdts::PrimitiveReachingResidual(ws, motion, table_plane, origin<double>());
        },
        25, m + " plane");
    test::expect_residual_jacobians(
        rng, system,
        [&](auto ws) { return cdts::PrimitiveReachingResidual(ws, motion, ball, tip); }, 25,
        m + " sphere");
    test::expect_residual_jacobians(
        rng, system,
        [&](auto ws) { return cdts::PrimitiveReachingResidual(ws, motion, ring, tip); }, 25,
        m + " circle");
    test::expect_residual_jacobians(
        rng, system,
        [&](auto ws) {
          return cdts::PrimitiveReachingResidual(ws, motion, rail, tip, cdts::Chart::screw);
        },
        25, m + " line");
  }
}

TEST(PrimitiveReachingResidual, VanishesWhenTheEndEffectorLiesOnThePrimitive) {
  std::mt19937 rng(72);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    ws->set_configuration(q);
    const Eigen::Vector3d x1 = translation_vector(ws->motor1());
    const Eigen::Vector3d n = Eigen::Vector3d::Random().normalized();
    const Plane<double> through = plane(std::array<double, 3>{n[0], n[1], n[2]}, n.dot(x1));
    const Plane<double> off = plane(std::array<double, 3>{n[0], n[1], n[2]}, n.dot(x1) + 0.1);
    const cdts::PrimitiveReachingResidual on_plane(ws, Motion::arm1, through, origin<double>());
    const cdts::PrimitiveReachingResidual off_plane(ws, Motion::arm1, off, origin<double>());
    EXPECT_EQ(on_plane.rows(), 1);
    EXPECT_LT(test::expect_residual_jacobian(on_plane, q, "on").norm(), 1e-12);
    EXPECT_GT(test::expect_residual_jacobian(off_plane, q, "off").norm(), 1e-3);
  }
}

}  // namespace
}  // namespace conga

namespace conga {
namespace {
// Issue 15: the comment promised a default for the moved point (the frame origin e0); leaving it
// out was a 30-line deduction error. It now gives the same residual as origin() written out.
TEST(PrimitiveReachingResidual, MovedPointDefaultsToTheFrameOrigin) {
  std::mt19937 rng(17);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  const Plane<double> table = plane(std::array<double, 3>{0.1, -0.2, 1.0}, 1.2);
  const cdts::PrimitiveReachingResidual implicit(ws, cdts::Motion::arm1, table);
  const cdts::PrimitiveReachingResidual explicit_origin(ws, cdts::Motion::arm1, table,
                                                        origin<double>());
  const cdts::PrimitiveReachingResidual screw(ws, cdts::Motion::absolute, table,
                                              cdts::Chart::screw);
  static_assert(std::is_same_v<decltype(implicit), decltype(explicit_origin)>);
  static_assert(std::is_same_v<decltype(screw), decltype(explicit_origin)>);
  const auto q = test::random_configuration(rng, system);
  Eigen::VectorXd a(implicit.rows()), b(implicit.rows());
  Eigen::MatrixXd Ja(implicit.rows(), 14), Jb(implicit.rows(), 14);
  ASSERT_TRUE(implicit(q, a, &Ja));
  ASSERT_TRUE(explicit_origin(q, b, &Jb));
  EXPECT_EQ(a, b);
  EXPECT_EQ(Ja, Jb);
}
}  // namespace
}  // namespace conga
