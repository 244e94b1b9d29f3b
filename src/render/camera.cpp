#include "conga/render/camera.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace conga::render {

namespace {
void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("conga::render::Camera: " + what);
}
}  // namespace

Camera Camera::look_at(const Eigen::Vector3d& eye,
                       const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up,
                       double vertical_fov_deg) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.up = up;
  camera.vertical_fov_deg = vertical_fov_deg;
  camera.validate();
  return camera;
}

// The presets frame the rig: table x ∈ [−0.5, 0.5], y ∈ [−1, 1], top at z = 1; the arms stand at
// y = ∓0.5 and reach up to ≈ 1.2 m above the table. "three_quarter" is the view of the paper's
// figures: from the front of the table, a little to the side and above, both arms visible.
Camera Camera::preset(CameraPreset which) {
  const Eigen::Vector3d target(0.15, 0.0, 1.3);
  switch (which) {
    case CameraPreset::front:
      return look_at({2.7, 0.0, 1.75}, target);
    case CameraPreset::side:
      return look_at({0.15, -2.9, 1.7}, target);
    case CameraPreset::top:
      // Looking straight down with the image's up along −x, so the front of the table is at the
      // bottom of the picture.
      return look_at({0.15, 0.0, 4.1}, {0.15, 0.0, 1.0}, {-1.0, 0.0, 0.0});
    case CameraPreset::three_quarter:
      return look_at({2.1, -1.3, 1.95}, {0.05, 0.0, 1.42}, Eigen::Vector3d::UnitZ(), 36.0);
  }
  throw std::invalid_argument("conga::render::Camera::preset: unknown preset");
}

void Camera::validate() const {
  require(eye.allFinite(), "eye is not finite");
  require(target.allFinite(), "target is not finite");
  require(up.allFinite(), "up is not finite");
  const Eigen::Vector3d view = target - eye;
  require(view.norm() > 1e-9, "eye and target coincide");
  require(up.norm() > 1e-12, "up is zero");
  require(view.normalized().cross(up.normalized()).norm() > 1e-6,
          "up is parallel to the viewing direction");
  require(std::isfinite(vertical_fov_deg) && vertical_fov_deg > 0.0 && vertical_fov_deg < 180.0,
          "vertical_fov_deg must be in (0, 180), got " + std::to_string(vertical_fov_deg));
  require(std::isfinite(near_plane) && std::isfinite(far_plane) && near_plane > 0.0 &&
              far_plane > near_plane,
          "need 0 < near_plane < far_plane, got " + std::to_string(near_plane) + ", " +
              std::to_string(far_plane));
}

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d true_up = right.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -true_up.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  const double f = 1.0 / std::tan(0.5 * vertical_fov_deg * std::numbers::pi / 180.0);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  projection(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  projection(3, 2) = -1.0;
  return projection;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world,
                                               int width,
                                               int height) const {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("conga::render::Camera::project: image size must be positive");
  }
  const Eigen::Vector4d eye_point = view_matrix() * world.homogeneous();
  if (-eye_point.z() < near_plane) return std::nullopt;
  const Eigen::Vector4d clip =
      projection_matrix(static_cast<double>(width) / static_cast<double>(height)) * eye_point;
  const double ndc_x = clip.x() / clip.w();
  const double ndc_y = clip.y() / clip.w();
  // GL's window origin is the bottom-left corner; our images store the top row first.
  return Eigen::Vector2d(0.5 * (ndc_x + 1.0) * width, (1.0 - 0.5 * (ndc_y + 1.0)) * height);
}

}  // namespace conga::render
