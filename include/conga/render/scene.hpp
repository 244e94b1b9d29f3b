#pragma once
/// \file
/// What to draw: the table, robots and geometric primitives, broken down at insertion into a flat
/// list of unit shapes (sphere, cylinder, box, torus, square) with a model matrix and a colour.
/// Building a scene needs no GL context; the Renderer draws it.
///
/// Bad input never reaches the renderer: an object with a non-finite pose or parameter, a
/// non-positive size, a zero direction or a colour component outside [0, 1] (or NaN) is skipped,
/// and a message saying which object and why is appended to warnings().

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "conga/algebra/types.hpp"
#include "conga/render/color.hpp"
#include "conga/render/robot.hpp"

namespace conga::render {

enum class ShapeKind {
  sphere,    ///< radius 1 about the origin
  cylinder,  ///< radius 1 about the z axis, z in [0, 1], open ends
  box,       ///< the cube [−½, ½]³
  torus,     ///< ring radius 1 in the xy plane about z, tube radius Shape::tube_ratio
  square,    ///< [−1, 1]² in the xy plane, normal +z, two-sided
  capsule,   ///< radius 1 about the segment from the origin to (0, 0, Shape::length_ratio)
};

/// One unit shape placed in the world. `object` numbers the add_*() call that produced it:
/// translucent shapes of one object are blended as a single layer and objects are sorted far to
/// near.
struct Shape {
  ShapeKind kind = ShapeKind::sphere;
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();  ///< unit shape → world (may scale)
  Color color;
  double tube_ratio = 0.0;    ///< torus only: tube radius / ring radius, in (0, 1)
  double length_ratio = 0.0;  ///< capsule only: segment length / radius, ≥ 0 (the model scales
                              ///< uniformly by the radius)
  std::size_t object = 0;
};

/// Default sizes of the primitives, metres.
struct PrimitiveSizes {
  double point_radius = 0.025;
  double segment_radius = 0.004;  ///< point-pair segments and lines
  double line_half_length = 1.5;  ///< lines are drawn ± this from their anchor point
  double circle_tube_radius = 0.007;
  double plane_half_size = 0.6;  ///< planes are squares of side 2 × this
  double plane_edge_radius = 0.003;
  double frame_axis_length = 0.12;
  double frame_axis_radius = 0.006;
};

class Scene {
 public:
  Scene() = default;
  explicit Scene(const PrimitiveSizes& sizes) : sizes_(sizes) {}

  /// An axis-aligned box; default the dual-arm table of franka_panda.md §6 (1 × 2 × 1 m, centre
  /// (0, 0, 0.5), top face at z = 1).
  void add_table(const Eigen::Vector3d& center = Eigen::Vector3d(0.0, 0.0, 0.5),
                 const Eigen::Vector3d& size = Eigen::Vector3d(1.0, 2.0, 1.0),
                 Color color = colors::table);
  /// A box of the given size (metres) posed by `pose` (box centre → world).
  void add_box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size, Color color);

  /// A robot: every capsule of every link, in the robot's colour. A link with a non-finite pose
  /// or capsule skips the whole robot (a half-drawn arm would mislead) with a warning.
  void add_robot(const std::vector<RobotLink>& links, const RobotStyle& style);
  /// One capsule in world coordinates.
  void add_capsule(const Eigen::Vector3d& p1,
                   const Eigen::Vector3d& p2,
                   double radius,
                   Color color = colors::robot_final);

  /// A point as a small sphere.
  void add_point(const Eigen::Vector3d& position, Color color = colors::point);
  /// A point pair: its two points and a thin segment between them.
  void add_point_pair(const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b,
                      Color color = colors::point_pair);
  /// A line through `point` along `direction` (any non-zero length), drawn as a thin cylinder
  /// `line_half_length` to either side of `point`.
  void add_line(const Eigen::Vector3d& point,
                const Eigen::Vector3d& direction,
                Color color = colors::line);
  /// A circle as a thin ring (torus).
  void add_circle(const Eigen::Vector3d& center,
                  const Eigen::Vector3d& normal,
                  double radius,
                  Color color = colors::circle);
  /// The plane n·x = distance (n normalised here), drawn as a translucent square with thin edges,
  /// centred at the foot of `anchor` on the plane.
  void add_plane(const Eigen::Vector3d& normal,
                 double distance,
                 const Eigen::Vector3d& anchor = Eigen::Vector3d::Zero(),
                 Color color = colors::plane);
  void add_sphere(const Eigen::Vector3d& center, double radius, Color color = colors::sphere);
  /// A coordinate frame: x, y, z axes in red, green, blue, `length` long (default from sizes()).
  void add_frame(const Eigen::Isometry3d& pose, double length = 0.0);

  // ---- straight from the algebra (outer-product forms, read with the algebra's readers) ----
  // Imaginary primitives (a point pair with P² < 0, a circle or sphere of imaginary radius) have
  // no real points to draw: they are skipped with a warning, as are zero or non-finite ones.
  // Point<double> and DualSphere<double> are one type (same blades): add(X) draws a point; draw a
  // dual sphere with add(undual(σ)) or add_sphere().

  /// The point X at position(X).
  void add(const Point<double>& X, Color color = colors::point);
  /// The point pair P = A ∧ B by its two points.
  void add(const PointPair<double>& P, Color color = colors::point_pair);
  /// The line L, drawn ± line_half_length from the foot of `anchor` on it.
  void add(const Line<double>& L,
           Color color = colors::line,
           const Eigen::Vector3d& anchor = Eigen::Vector3d::Zero());
  /// The circle C by circle_center, circle_normal and circle_radius.
  void add(const Circle<double>& C, Color color = colors::circle);
  /// The plane Π by plane_equation, centred at the foot of `anchor`.
  void add(const Plane<double>& plane,
           Color color = colors::plane,
           const Eigen::Vector3d& anchor = Eigen::Vector3d::Zero());
  /// The sphere S by sphere_parameters.
  void add(const Sphere<double>& S, Color color = colors::sphere);
  /// A frame at the pose of motor M (world ← frame).
  void add_frame(const Motor<double>& M, double length = 0.0);

  /// Appends a message to warnings(), for drawing helpers built on Scene (e.g. add_robot of
  /// conga/render/chain_robot.hpp).
  void add_warning(std::string message) { warn(std::move(message)); }

  [[nodiscard]] const std::vector<Shape>& shapes() const noexcept { return shapes_; }
  /// One message per skipped object, in insertion order.
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  [[nodiscard]] const PrimitiveSizes& sizes() const noexcept { return sizes_; }
  [[nodiscard]] std::size_t object_count() const noexcept { return next_object_; }
  void clear();

 private:
  std::size_t begin_object() { return next_object_++; }
  void push_sphere(std::size_t object, const Eigen::Vector3d& center, double radius, Color color);
  void push_capsule(std::size_t object,
                    const Eigen::Vector3d& p1,
                    const Eigen::Vector3d& p2,
                    double radius,
                    Color color);
  void push_cylinder(std::size_t object,
                     const Eigen::Vector3d& from,
                     const Eigen::Vector3d& to,
                     double radius,
                     Color color);
  void warn(std::string message);
  /// False (with a warning naming `what`) unless every component is in [0, 1].
  bool accept_color(const Color& color, const char* what);

  PrimitiveSizes sizes_;
  std::vector<Shape> shapes_;
  std::vector<std::string> warnings_;
  std::size_t next_object_ = 0;
};

}  // namespace conga::render
