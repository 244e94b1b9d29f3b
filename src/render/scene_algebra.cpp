// Scene::add overloads for the algebra's primitives: each reads the Euclidean parameters with the
// algebra's own readers and draws through the Eigen interface of scene.cpp, which does the
// finiteness checks.
#include <cmath>
#include <string>

#include "conga/algebra.hpp"
#include "conga/algebra/eigen.hpp"
#include "conga/render/scene.hpp"

namespace conga::render {

namespace {
Eigen::Vector3d vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}
}  // namespace

void Scene::add(const Point<double>& X, Color color) {
  add_point(vec(position(X)), color);
}

void Scene::add(const PointPair<double>& P, Color color) {
  if (scalar_product(P, P) < 0.0) {
    warn("add(PointPair): imaginary point pair (P² < 0) has no real points; skipped");
    return;
  }
  const auto [a, b] = points(P);
  add_point_pair(vec(position(a)), vec(position(b)), color);
}

void Scene::add(const Line<double>& L, Color color, const Eigen::Vector3d& anchor) {
  const Eigen::Vector3d direction = vec(conga::direction(L));
  const Eigen::Vector3d through = vec(closest_point_to_origin(L));
  // The foot of `anchor` on the line (a non-finite direction falls through to add_line's check).
  const Eigen::Vector3d foot = through + direction.dot(anchor - through) * direction;
  add_line(foot, direction, color);
}

void Scene::add(const Circle<double>& C, Color color) {
  const double radius = circle_radius(C);
  if (radius < 0.0) {
    warn("add(Circle): imaginary circle (r² = " + std::to_string(-radius * radius) +
         " < 0) has no real points; skipped");
    return;
  }
  add_circle(vec(circle_center(C)), vec(circle_normal(C)), radius, color);
}

void Scene::add(const Plane<double>& plane, Color color, const Eigen::Vector3d& anchor) {
  const PlaneEquation<double> equation = plane_equation(plane);
  add_plane(vec(equation.normal), equation.distance, anchor, color);
}

void Scene::add(const Sphere<double>& S, Color color) {
  const SphereParameters<double> parameters = sphere_parameters(S);
  if (parameters.radius < 0.0) {
    warn("add(Sphere): imaginary sphere (r² < 0) has no real points; skipped");
    return;
  }
  add_sphere(vec(parameters.center), parameters.radius, color);
}

void Scene::add_frame(const Motor<double>& M, double length) {
  add_frame(to_isometry(M), length);
}

}  // namespace conga::render
