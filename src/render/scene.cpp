#include "conga/render/scene.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace conga::render {

namespace {

bool finite(double v) {
  return std::isfinite(v);
}
bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}
bool finite(const Eigen::Isometry3d& pose) {
  return pose.matrix().allFinite();
}

std::string str(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return out.str();
}

// A rotation taking +z to the unit vector `direction` (any one of them; the unit shapes we rotate
// are symmetric about z).
Eigen::Matrix3d rotation_z_to(const Eigen::Vector3d& direction) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), direction).toRotationMatrix();
}

Eigen::Matrix4d placement(const Eigen::Matrix3d& rotation,
                          const Eigen::Vector3d& translation,
                          const Eigen::Vector3d& scale) {
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  model.topLeftCorner<3, 3>() = rotation * scale.asDiagonal();
  model.topRightCorner<3, 1>() = translation;
  return model;
}

}  // namespace

void Scene::clear() {
  shapes_.clear();
  warnings_.clear();
  next_object_ = 0;
}

void Scene::warn(std::string message) {
  warnings_.push_back(std::move(message));
}

bool Scene::accept_color(const Color& color, const char* what) {
  for (float component : {color.r, color.g, color.b, color.a}) {
    if (!(component >= 0.0f && component <= 1.0f)) {  // also false for NaN
      std::ostringstream out;
      out << what << ": colour (" << color.r << ", " << color.g << ", " << color.b << ", "
          << color.a << ") has a component outside [0, 1]; object skipped";
      warn(out.str());
      return false;
    }
  }
  return true;
}

void Scene::push_sphere(std::size_t object,
                        const Eigen::Vector3d& center,
                        double radius,
                        Color color) {
  shapes_.push_back(
      {ShapeKind::sphere,
       placement(Eigen::Matrix3d::Identity(), center, Eigen::Vector3d::Constant(radius)), color,
       0.0, 0.0, object});
}

void Scene::push_capsule(std::size_t object,
                         const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& p2,
                         double radius,
                         Color color) {
  const Eigen::Vector3d axis = p2 - p1;
  const double length = axis.norm();
  const Eigen::Matrix3d rotation =
      length > 0.0 ? rotation_z_to(axis / length) : Eigen::Matrix3d::Identity();
  shapes_.push_back({ShapeKind::capsule, placement(rotation, p1, Eigen::Vector3d::Constant(radius)),
                     color, 0.0, length / radius, object});
}

void Scene::push_cylinder(std::size_t object,
                          const Eigen::Vector3d& from,
                          const Eigen::Vector3d& to,
                          double radius,
                          Color color) {
  const Eigen::Vector3d axis = to - from;
  const double length = axis.norm();
  if (length <= 0.0) return;  // a zero-length segment draws nothing; its end spheres remain
  shapes_.push_back(
      {ShapeKind::cylinder,
       placement(rotation_z_to(axis / length), from, Eigen::Vector3d(radius, radius, length)),
       color, 0.0, 0.0, object});
}

void Scene::add_box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size, Color color) {
  if (!accept_color(color, "add_box")) return;
  if (!finite(pose) || !finite(size) || (size.array() <= 0.0).any()) {
    warn("add_box: pose or size " + str(size) + " is not finite and positive; box skipped");
    return;
  }
  const std::size_t object = begin_object();
  shapes_.push_back({ShapeKind::box, placement(pose.linear(), pose.translation(), size), color, 0.0,
                     0.0, object});
}

void Scene::add_table(const Eigen::Vector3d& center, const Eigen::Vector3d& size, Color color) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = center;
  if (!finite(center)) {
    warn("add_table: centre " + str(center) + " is not finite; table skipped");
    return;
  }
  add_box(pose, size, color);
}

void Scene::add_capsule(const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2,
                        double radius,
                        Color color) {
  if (!accept_color(color, "add_capsule")) return;
  if (!finite(p1) || !finite(p2) || !finite(radius) || radius <= 0.0) {
    warn("add_capsule: end points " + str(p1) + ", " + str(p2) + " or radius " +
         std::to_string(radius) + " not finite and positive; capsule skipped");
    return;
  }
  push_capsule(begin_object(), p1, p2, radius, color);
}

void Scene::add_robot(const std::vector<RobotLink>& links, const RobotStyle& style) {
  if (!accept_color(style.color, ("add_robot: robot '" + style.name + "'").c_str())) return;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!finite(links[i].pose)) {
      warn("add_robot: robot '" + style.name + "': link " + std::to_string(i) +
           " has a non-finite pose; robot skipped");
      return;
    }
    for (std::size_t k = 0; k < links[i].capsules.size(); ++k) {
      const Capsule& c = links[i].capsules[k];
      if (!finite(c.p1) || !finite(c.p2) || !finite(c.radius) || c.radius <= 0.0) {
        warn("add_robot: robot '" + style.name + "': link " + std::to_string(i) + " capsule " +
             std::to_string(k) + " is not finite with a positive radius; robot skipped");
        return;
      }
    }
  }
  const std::size_t object = begin_object();
  for (const RobotLink& link : links) {
    for (const Capsule& c : link.capsules) {
      push_capsule(object, link.pose * c.p1, link.pose * c.p2, c.radius, style.color);
    }
  }
}

void Scene::add_point(const Eigen::Vector3d& position, Color color) {
  if (!accept_color(color, "add_point")) return;
  if (!finite(position)) {
    warn("add_point: position " + str(position) + " is not finite; point skipped");
    return;
  }
  push_sphere(begin_object(), position, sizes_.point_radius, color);
}

void Scene::add_point_pair(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Color color) {
  if (!accept_color(color, "add_point_pair")) return;
  if (!finite(a) || !finite(b)) {
    warn("add_point_pair: points " + str(a) + ", " + str(b) + " not finite; point pair skipped");
    return;
  }
  const std::size_t object = begin_object();
  push_sphere(object, a, sizes_.point_radius, color);
  push_sphere(object, b, sizes_.point_radius, color);
  push_cylinder(object, a, b, sizes_.segment_radius, color);
}

void Scene::add_line(const Eigen::Vector3d& point, const Eigen::Vector3d& direction, Color color) {
  if (!accept_color(color, "add_line")) return;
  if (!finite(point) || !finite(direction) || direction.norm() < 1e-12) {
    warn("add_line: point " + str(point) + " or direction " + str(direction) +
         " not finite and non-zero; line skipped");
    return;
  }
  const Eigen::Vector3d d = direction.normalized() * sizes_.line_half_length;
  push_cylinder(begin_object(), point - d, point + d, sizes_.segment_radius, color);
}

void Scene::add_circle(const Eigen::Vector3d& center,
                       const Eigen::Vector3d& normal,
                       double radius,
                       Color color) {
  if (!accept_color(color, "add_circle")) return;
  if (!finite(center) || !finite(normal) || normal.norm() < 1e-12 || !finite(radius) ||
      radius <= 0.0) {
    warn("add_circle: centre " + str(center) + ", normal " + str(normal) + " or radius " +
         std::to_string(radius) + " not finite, non-zero and positive; circle skipped");
    return;
  }
  // The tube keeps its width in metres; a ring smaller than the tube becomes a fat torus, capped
  // so that the hole never closes.
  const double ratio = std::min(sizes_.circle_tube_radius / radius, 0.5);
  shapes_.push_back(
      {ShapeKind::torus,
       placement(rotation_z_to(normal.normalized()), center, Eigen::Vector3d::Constant(radius)),
       color, ratio, 0.0, begin_object()});
}

void Scene::add_plane(const Eigen::Vector3d& normal,
                      double distance,
                      const Eigen::Vector3d& anchor,
                      Color color) {
  if (!accept_color(color, "add_plane")) return;
  if (!finite(normal) || normal.norm() < 1e-12 || !finite(distance) || !finite(anchor)) {
    warn("add_plane: normal " + str(normal) + ", distance " + std::to_string(distance) +
         " or anchor not finite and non-zero; plane skipped");
    return;
  }
  const double length = normal.norm();
  const Eigen::Vector3d n = normal / length;
  const double d = distance / length;
  const Eigen::Vector3d center = anchor - (n.dot(anchor) - d) * n;
  const Eigen::Matrix3d rotation = rotation_z_to(n);
  const double h = sizes_.plane_half_size;
  const std::size_t object = begin_object();
  shapes_.push_back({ShapeKind::square, placement(rotation, center, Eigen::Vector3d(h, h, 1.0)),
                     color, 0.0, 0.0, object});
  // Opaque edges so the plane reads as a plane even where the fill is faint.
  const Color edge = color.with_alpha(1.0f);
  const Eigen::Vector3d u = rotation.col(0) * h;
  const Eigen::Vector3d v = rotation.col(1) * h;
  const Eigen::Vector3d corners[4] = {center - u - v, center + u - v, center + u + v,
                                      center - u + v};
  const std::size_t edge_object = begin_object();
  for (int i = 0; i < 4; ++i) {
    push_capsule(edge_object, corners[i], corners[(i + 1) % 4], sizes_.plane_edge_radius, edge);
  }
}

void Scene::add_sphere(const Eigen::Vector3d& center, double radius, Color color) {
  if (!accept_color(color, "add_sphere")) return;
  if (!finite(center) || !finite(radius) || radius <= 0.0) {
    warn("add_sphere: centre " + str(center) + " or radius " + std::to_string(radius) +
         " not finite and positive; sphere skipped");
    return;
  }
  push_sphere(begin_object(), center, radius, color);
}

void Scene::add_frame(const Eigen::Isometry3d& pose, double length) {
  if (length == 0.0) length = sizes_.frame_axis_length;
  if (!finite(pose) || !finite(length) || length < 0.0) {
    warn("add_frame: pose or axis length " + std::to_string(length) +
         " not finite and positive; frame skipped");
    return;
  }
  const std::size_t object = begin_object();
  const Eigen::Vector3d origin = pose.translation();
  const Color axis_colors[3] = {colors::axis_x, colors::axis_y, colors::axis_z};
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d tip = origin + length * pose.linear().col(axis);
    push_capsule(object, origin, tip, sizes_.frame_axis_radius, axis_colors[axis]);
  }
  push_sphere(object, origin, 1.5 * sizes_.frame_axis_radius, Color{0.9f, 0.9f, 0.9f, 1.0f});
}

}  // namespace conga::render
