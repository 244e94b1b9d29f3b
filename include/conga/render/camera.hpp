#pragma once
/// \file
/// A perspective look-at camera and the fixed presets used for the dual-arm pictures. World units
/// are metres, z up; the presets frame the dual-arm rig of franka_panda.md §6 (table top at z = 1,
/// arms at y = ∓0.5, facing +x: "front" looks from +x back at the robots).

#include <optional>

#include <Eigen/Core>

namespace conga::render {

enum class CameraPreset { front, side, top, three_quarter };

struct Camera {
  Eigen::Vector3d eye{2.6, 0.0, 1.6};
  Eigen::Vector3d target{0.2, 0.0, 1.25};
  Eigen::Vector3d up{0.0, 0.0, 1.0};
  double vertical_fov_deg = 40.0;  ///< full vertical opening angle, in (0, 180)
  double near_plane = 0.05;        ///< metres, > 0
  double far_plane = 20.0;         ///< metres, > near_plane

  /// A camera at `eye` looking at `target`; `up` need not be orthogonal to the view direction but
  /// must not be parallel to it. Throws std::invalid_argument on degenerate or non-finite input.
  [[nodiscard]] static Camera look_at(const Eigen::Vector3d& eye,
                                      const Eigen::Vector3d& target,
                                      const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ(),
                                      double vertical_fov_deg = 40.0);
  [[nodiscard]] static Camera preset(CameraPreset which);

  /// Throws std::invalid_argument naming the bad field (non-finite, eye == target, up parallel to
  /// the view direction, fov or clip planes out of range).
  void validate() const;

  /// World → eye coordinates (OpenGL convention: camera looks along −z, y up).
  [[nodiscard]] Eigen::Matrix4d view_matrix() const;
  /// Eye → clip coordinates for an image of aspect ratio width / height.
  [[nodiscard]] Eigen::Matrix4d projection_matrix(double aspect) const;

  /// Pixel coordinates of a world point in a width × height image: x to the right, y down, pixel
  /// (i, j) covering [i, i+1) × [j, j+1). std::nullopt if the point is behind the near plane.
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world,
                                                       int width,
                                                       int height) const;
};

}  // namespace conga::render
