#include "inertia.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace conga::urdf::detail {
namespace {

// m (|d|² 1 − d dᵀ): the inertia of a point mass m at offset d, about the origin.
Eigen::Matrix3d point_mass_inertia(double mass, const Eigen::Vector3d& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

Eigen::Matrix3d symmetrised(const Eigen::Matrix3d& m) {
  return 0.5 * (m + m.transpose());
}

}  // namespace

MassProperties transformed(const MassProperties& body, const Eigen::Isometry3d& frame_pose) {
  const Eigen::Matrix3d rotation = frame_pose.linear();
  MassProperties out;
  out.mass = body.mass;
  out.com = frame_pose * body.com;
  out.inertia = symmetrised(rotation * body.inertia * rotation.transpose());
  return out;
}

MassProperties merged(const MassProperties& a, const MassProperties& b) {
  MassProperties out;
  out.mass = a.mass + b.mass;
  if (out.mass > 0.0) {
    out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  }
  out.inertia = symmetrised(a.inertia + point_mass_inertia(a.mass, a.com - out.com) + b.inertia +
                            point_mass_inertia(b.mass, b.com - out.com));
  return out;
}

std::optional<std::string> physical_inconsistency(const MassProperties& body) {
  std::ostringstream why;
  why.precision(6);
  if (!std::isfinite(body.mass)) return std::string("mass is not a finite number");
  if (body.mass < 0.0) {
    why << "negative mass " << body.mass << " kg";
    return why.str();
  }
  if (!body.com.allFinite()) return std::string("centre of mass is not finite");
  if (!body.inertia.allFinite()) return std::string("inertia tensor is not finite");

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetrised(body.inertia),
                                                              Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) return std::string("inertia tensor eigen-solve failed");
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  const double scale = std::max({std::abs(moments[0]), std::abs(moments[2]), 0.0});
  // Rounding of the six decimal values in a file: allow a relative 1e-9 of the largest moment.
  const double tolerance = 1e-9 * scale;
  if (moments[0] < -tolerance) {
    why << "inertia tensor is not positive semi-definite (principal moments " << moments[0] << ", "
        << moments[1] << ", " << moments[2] << " kg m^2)";
    return why.str();
  }
  if (moments[0] + moments[1] < moments[2] - tolerance) {
    why << "principal moments of inertia " << moments[0] << ", " << moments[1] << ", " << moments[2]
        << " kg m^2 violate the triangle inequality (" << moments[0] << " + " << moments[1] << " < "
        << moments[2] << "): no rigid body has them";
    return why.str();
  }
  return std::nullopt;
}

}  // namespace conga::urdf::detail
