// conga's algebra in Python: the typed Motor (the robotics workhorse: FK results, targets) and a
// general Multivector holding all 32 blades of G(4,1) for primitives and their products.
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include <nanobind/stl/array.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "common.hpp"
#include "conga/algebra/eigen.hpp"
#include "conga/kinematics/motor_parts.hpp"
#include "multivector.hpp"

namespace conga::python {

namespace {

using Vec3 = std::array<double, 3>;

std::string blade_name(int i) {
  if (i == 0) return "1";
  const auto& b = detail::blade_names[i];
  std::string s = "e";
  for (int k = 0; k < b.size; ++k) {
    const int v = b.vectors[k];
    s += v == 4 ? "0" : v == 5 ? "inf" : std::to_string(v);
  }
  return s;
}

Vec3 vec3(const VectorArg& v, const char* what) {
  check_size(v, 3, what);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d to_vector(const Vec3& a) {
  return {a[0], a[1], a[2]};
}

template <int R, int C>
Eigen::Matrix<double, R, C> jacobian_matrix(const Jacobian<double, R, C>& J) {
  return to_eigen(J);
}

MotorBivector<double> bivector_from(const VectorArg& b, const char* what) {
  check_size(b, 6, what);
  MotorBivector<double> B;
  for (int i = 0; i < 6; ++i) B[i] = b[i];
  return B;
}

Eigen::Matrix<double, 6, 1> bivector_array(const MotorBivector<double>& B) {
  Eigen::Matrix<double, 6, 1> v;
  for (int i = 0; i < 6; ++i) v[i] = B[i];
  return v;
}

std::string motor_repr(const Motor<double>& M) {
  std::ostringstream s;
  s.precision(17);
  s << "conga.Motor([";
  for (int i = 0; i < 8; ++i) s << (i ? ", " : "") << M[i];
  s << "])";
  return s.str();
}

std::string multivector_repr(const Dense<double>& X) {
  std::ostringstream s;
  s.precision(17);
  s << "conga.Multivector(";
  bool any = false;
  for (int i = 0; i < 32; ++i) {
    if (X[i] == 0.0) continue;
    s << (any ? " + " : "") << X[i];
    if (i != 0) s << '*' << blade_name(i);
    any = true;
  }
  s << (any ? ")" : "0)");
  return s.str();
}

/// M X M~ with the typed product of the first blade set X fits.
template <Mask... Ms>
Dense<double> apply_typed(const Motor<double>& M, const Dense<double>& X) {
  Dense<double> out;
  bool done = false;
  (
      [&] {
        if (done) return;
        for (int i = 0; i < 32; ++i)
          if (!contains(Ms, i) && X[i] != 0.0) return;
        out = to_dense(eval(apply(M, X.template eval<Ms>())));
        done = true;
      }(),
      ...);
  if (!done) out = apply(M, X);
  return out;
}

Dense<double> apply_motor(const Motor<double>& M, const Dense<double>& X) {
  return apply_typed<masks::point, masks::point_pair, masks::line, masks::flat_point, masks::circle,
                     masks::plane, masks::sphere, masks::dual_plane>(M, X);
}

}  // namespace

void bind_algebra(nb::module_& m) {
  // ---- Motor --------------------------------------------------------------------------------
  nb::class_<Motor<double>>(m, "Motor", nb::is_weak_referenceable(),
                            "A rigid motion M = T R (rotate first, then translate), coefficients "
                            "{1, e23, e31, e12, e1inf, e2inf, e3inf, e123inf}.")
      .def(
          "__init__",
          [](Motor<double>* self) { new (self) Motor<double>(identity_motor<double>()); },
          "The identity motor.")
      .def(
          "__init__",
          [](Motor<double>* self, const VectorArg& c) {
            new (self) Motor<double>(motor_from(c, "Motor: coefficients"));
          },
          nb::arg("coefficients"), "A motor from its 8 coefficients (taken as given).")
      .def_static("identity", &identity_motor<double>)
      .def_static(
          "from_translation",
          [](const VectorArg& t) {
            const Vec3 v = vec3(t, "Motor.from_translation: t");
            return Motor<double>(translator(v[0], v[1], v[2]) * identity_motor<double>());
          },
          nb::arg("t"), "The pure translation by t [m].")
      .def_static(
          "from_axis_angle",
          [](const VectorArg& axis, double angle, const VectorArg& t) {
            const Vec3 n = vec3(axis, "Motor.from_axis_angle: axis");
            if (!(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] > 0.0))
              throw std::invalid_argument("Motor.from_axis_angle: the axis is zero or not finite");
            return motor(n, angle, vec3(t, "Motor.from_axis_angle: t"));
          },
          nb::arg("axis"), nb::arg("angle"),
          nb::arg("t") = Eigen::Vector3d(Eigen::Vector3d::Zero()),
          "Rotation by `angle` [rad] about `axis` through the origin, then translation by t.")
      .def_static(
          "from_dual_quaternion",
          [](const VectorArg& x) {
            check_size(x, 8, "Motor.from_dual_quaternion: x");
            std::array<double, 8> a;
            for (int i = 0; i < 8; ++i) a[static_cast<std::size_t>(i)] = x[i];
            return motor_from_dual_quaternion(a);
          },
          nb::arg("x"),
          "From the unit dual quaternion r + eps d given as [r.w, r.x, r.y, r.z, d.w, d.x, d.y, "
          "d.z] (docs/conventions.md section 1).")
      .def_static(
          "from_matrix",
          [](const Eigen::Matrix4d& H) {
            const Eigen::Matrix3d R = H.topLeftCorner<3, 3>();
            if (!R.allFinite() ||
                (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
                R.determinant() < 0.0)
              throw std::invalid_argument(
                  "Motor.from_matrix: the upper-left 3x3 block is not a rotation matrix");
            const Eigen::Quaterniond qr(R);
            const Rotor<double> rot = rotor_from_quaternion(qr.w(), qr.x(), qr.y(), qr.z());
            return motor(rot, H(0, 3), H(1, 3), H(2, 3));
          },
          nb::arg("H"), "From a 4x4 homogeneous transform.")
      .def_prop_ro(
          "coefficients",
          [](nb::handle self) {
            Motor<double>& M = nb::cast<Motor<double>&>(self);
            return NumpyArray{numpy_view(M.c.data(), 8, self)};
          },
          "The 8 coefficients as a writable NumPy view (no copy) of this motor.")
      .def(
          "__mul__",
          [](const Motor<double>& a, const Motor<double>& b) -> Motor<double> { return a * b; },
          "Composition (geometric product): (A * B) applies B first.")
      .def("reverse", [](const Motor<double>& a) -> Motor<double> { return reverse(a); })
      .def("__invert__", [](const Motor<double>& a) -> Motor<double> { return reverse(a); })
      .def("normalized", [](const Motor<double>& a) { return normalized(a); })
      .def(
          "apply",
          [](const Motor<double>& M, const VectorArg& x) {
            const Vec3 p = vec3(x, "Motor.apply: x");
            const Point<double> X = apply(M, point(p[0], p[1], p[2]));
            return to_vector(position(X));
          },
          nb::arg("x"), "The point x [m] moved by M (sandwich M X M~), as a 3-vector.")
      .def("translation", [](const Motor<double>& M) { return to_vector(translation(M)); })
      .def("rotation_matrix", [](const Motor<double>& M) { return detail::rotation_of(M); })
      .def(
          "matrix",
          [](const Motor<double>& M) {
            Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
            H.topLeftCorner<3, 3>() = detail::rotation_of(M);
            H.topRightCorner<3, 1>() = detail::translation_of(M);
            return H;
          },
          "The 4x4 homogeneous transform.")
      .def("to_dual_quaternion",
           [](const Motor<double>& M) {
             const auto x = to_dual_quaternion(M);
             return Eigen::Matrix<double, 8, 1>(x.data());
           })
      .def(
          "log", [](const Motor<double>& M) { return bivector_array(log(M)); },
          "Screw logarithm: the half-angle motor bivector {e23, e31, e12, e1inf, e2inf, e3inf}.")
      .def("log_decoupled", [](const Motor<double>& M) { return bivector_array(log_decoupled(M)); })
      .def("to_multivector", [](const Motor<double>& M) { return to_dense(M); })
      .def("__repr__", &motor_repr)
      .def("__eq__", [](const Motor<double>& a, const Motor<double>& b) { return a.c == b.c; })
      .def("__copy__", [](const Motor<double>& a) { return a; })
      .def(
          "__deepcopy__", [](const Motor<double>& a, nb::handle) { return a; }, nb::arg("memo"));

  m.def(
      "exp", [](const VectorArg& B) { return exp(bivector_from(B, "exp: B")); }, nb::arg("B"),
      "Screw exponential of a motor bivector {e23, e31, e12, e1inf, e2inf, e3inf}.");
  m.def(
      "exp_decoupled",
      [](const VectorArg& B) { return exp_decoupled(bivector_from(B, "exp_decoupled: B")); },
      nb::arg("B"), "Decoupled exponential exp(B_t) exp(B_r).");
  m.def(
      "log", [](const Motor<double>& M) { return bivector_array(log(M)); }, nb::arg("M"),
      "Screw logarithm (half-angle bivector).");
  m.def(
      "log_decoupled", [](const Motor<double>& M) { return bivector_array(log_decoupled(M)); },
      nb::arg("M"));
  m.def(
      "jacobian_exp",
      [](const VectorArg& B) {
        return jacobian_matrix(jacobian_exp(bivector_from(B, "jacobian_exp: B")));
      },
      nb::arg("B"), "dM/dB, 8x6.");
  m.def(
      "jacobian_log", [](const Motor<double>& M) { return jacobian_matrix(jacobian_log(M)); },
      nb::arg("M"), "dB/dM, 6x8.");
  m.def(
      "interpolate",
      [](const Motor<double>& a, const Motor<double>& b, double t) { return interpolate(a, b, t); },
      nb::arg("M1"), nb::arg("M2"), nb::arg("t"), "Screw interpolation M1 (M1~ M2)^t.");

  // ---- Multivector ----------------------------------------------------------------------------
  nb::class_<Dense<double>>(m, "Multivector", nb::is_weak_referenceable(),
                            "A general multivector of G(4,1): 32 coefficients in conga's blade "
                            "order (Multivector.blade_names()).")
      .def(nb::init<>(), "Zero.")
      .def(
          "__init__",
          [](Dense<double>* self, const VectorArg& c) {
            check_size(c, 32, "Multivector: coefficients");
            new (self) Dense<double>();
            for (int i = 0; i < 32; ++i) (*self)[i] = c[i];
          },
          nb::arg("coefficients"))
      .def_static("blade_names",
                  [] {
                    std::vector<std::string> names;
                    for (int i = 0; i < 32; ++i) names.push_back(blade_name(i));
                    return names;
                  })
      .def_prop_ro(
          "coefficients",
          [](nb::handle self) {
            Dense<double>& X = nb::cast<Dense<double>&>(self);
            return NumpyArray{numpy_view(X.c.data(), 32, self)};
          },
          "The 32 coefficients as a writable NumPy view.")
      .def("__add__",
           [](const Dense<double>& a, const Dense<double>& b) -> Dense<double> { return a + b; })
      .def("__sub__",
           [](const Dense<double>& a, const Dense<double>& b) -> Dense<double> { return a - b; })
      .def("__neg__", [](const Dense<double>& a) -> Dense<double> { return -a; })
      .def("__mul__", [](const Dense<double>& a, double s) -> Dense<double> { return a * s; })
      .def("__rmul__", [](const Dense<double>& a, double s) -> Dense<double> { return s * a; })
      .def("__truediv__", [](const Dense<double>& a, double s) -> Dense<double> { return a / s; })
      .def("__mul__", &dense_geometric, "Geometric product.")
      .def("__xor__", &dense_outer, "Outer product.")
      .def("__or__", &dense_inner, "Inner product (conga's `|`).")
      .def("left_contraction", &dense_left_contraction)
      .def("right_contraction", &dense_right_contraction)
      .def("reverse", [](const Dense<double>& a) -> Dense<double> { return reverse(a); })
      .def("__invert__", [](const Dense<double>& a) -> Dense<double> { return reverse(a); })
      .def("involute", [](const Dense<double>& a) -> Dense<double> { return involute(a); })
      .def("conjugate", [](const Dense<double>& a) -> Dense<double> { return conjugate(a); })
      .def("dual", &dense_dual)
      .def("undual", &dense_undual)
      .def("grade", &dense_grade, nb::arg("k"), "The grade-k part (0 <= k <= 5).")
      .def("squared_norm", [](const Dense<double>& a) { return squared_norm(a); })
      .def("norm", [](const Dense<double>& a) { return norm(a); })
      .def(
          "as_motor",
          [](const Dense<double>& a) { return typed<masks::motor>(a, "Multivector.as_motor"); },
          "The motor with these coefficients (ValueError if other blades are non-zero).")
      .def("__repr__", &multivector_repr)
      .def("__eq__", [](const Dense<double>& a, const Dense<double>& b) { return a.c == b.c; })
      .def("__copy__", [](const Dense<double>& a) { return a; })
      .def(
          "__deepcopy__", [](const Dense<double>& a, nb::handle) { return a; }, nb::arg("memo"));

  m.def("apply", &apply_motor, nb::arg("M"), nb::arg("X"),
        "The sandwich M X M~. A point, point pair, line, circle, plane, sphere, flat point or "
        "dual plane is moved with its own typed product (the result has exactly its blades); "
        "any other multivector with the full 32-blade product.");

  // ---- primitives (OPNS) and their readers ---------------------------------------------------
  m.def(
      "point",
      [](const VectorArg& x) {
        const Vec3 p = vec3(x, "point: x");
        return to_dense(point(p[0], p[1], p[2]));
      },
      nb::arg("x"), "The conformal point x + 1/2|x|^2 einf + e0.");
  m.def(
      "origin", [] { return to_dense(origin<double>()); }, "e0.");
  m.def(
      "infinity", [] { return to_dense(infinity<double>()); }, "einf.");
  m.def(
      "point_pair",
      [](const Dense<double>& a, const Dense<double>& b) {
        return to_dense(point_pair(typed<masks::point>(a, "point_pair: a"),
                                   typed<masks::point>(b, "point_pair: b")));
      },
      nb::arg("a"), nb::arg("b"), "a ^ b of two points.");
  m.def(
      "line",
      [](const Dense<double>& a, const Dense<double>& b) {
        return to_dense(line(typed<masks::point>(a, "line: a"), typed<masks::point>(b, "line: b")));
      },
      nb::arg("a"), nb::arg("b"), "The line through two points, a ^ b ^ einf.");
  m.def(
      "line_through",
      [](const VectorArg& p, const VectorArg& d) {
        return to_dense(line(vec3(p, "line_through: p"), vec3(d, "line_through: d")));
      },
      nb::arg("p"), nb::arg("d"), "The line through p [m] with direction d.");
  m.def(
      "plane",
      [](const Dense<double>& a, const Dense<double>& b, const Dense<double>& c) {
        return to_dense(plane(typed<masks::point>(a, "plane: a"),
                              typed<masks::point>(b, "plane: b"),
                              typed<masks::point>(c, "plane: c")));
      },
      nb::arg("a"), nb::arg("b"), nb::arg("c"), "The plane through three points.");
  m.def(
      "plane_from_normal",
      [](const VectorArg& n, double d) {
        return to_dense(plane(vec3(n, "plane_from_normal: n"), d));
      },
      nb::arg("n"), nb::arg("d"), "The plane n.x = d.");
  m.def(
      "sphere",
      [](const VectorArg& center, double radius) {
        return to_dense(sphere(vec3(center, "sphere: center"), radius));
      },
      nb::arg("center"), nb::arg("radius"), "The sphere of given centre [m] and radius [m].");
  m.def(
      "circle",
      [](const VectorArg& center, const VectorArg& normal, double radius) {
        return to_dense(
            circle(vec3(center, "circle: center"), vec3(normal, "circle: normal"), radius));
      },
      nb::arg("center"), nb::arg("normal"), nb::arg("radius"));

  m.def(
      "position",
      [](const Dense<double>& X) {
        return to_vector(position(typed<masks::point>(X, "position: X")));
      },
      nb::arg("X"), "Euclidean position of a conformal point (divided by its weight).");
  m.def(
      "points",
      [](const Dense<double>& P) {
        const auto ab = points(typed<masks::point_pair>(P, "points: P"));
        return std::make_pair(to_dense(ab.first), to_dense(ab.second));
      },
      nb::arg("P"), "The two points of a (real) point pair.");
  m.def(
      "direction",
      [](const Dense<double>& L) {
        return to_vector(direction(typed<masks::line>(L, "direction: L")));
      },
      nb::arg("L"), "Unit direction of a line.");
  m.def(
      "closest_point_to_origin",
      [](const Dense<double>& L) {
        return to_vector(closest_point_to_origin(typed<masks::line>(L, "closest_point: L")));
      },
      nb::arg("L"));
  m.def(
      "plane_equation",
      [](const Dense<double>& P) {
        const auto e = plane_equation(typed<masks::plane>(P, "plane_equation: P"));
        return std::make_pair(to_vector(e.normal), e.distance);
      },
      nb::arg("P"), "(n, d) with n.x = d, n a unit vector.");
  m.def(
      "sphere_parameters",
      [](const Dense<double>& S) {
        const auto s = sphere_parameters(typed<masks::sphere>(S, "sphere_parameters: S"));
        return std::make_pair(to_vector(s.center), s.radius);
      },
      nb::arg("S"), "(center, radius) of a sphere.");
  m.def(
      "circle_center",
      [](const Dense<double>& C) {
        return to_vector(circle_center(typed<masks::circle>(C, "circle_center: C")));
      },
      nb::arg("C"));
  m.def(
      "circle_radius",
      [](const Dense<double>& C) {
        return circle_radius(typed<masks::circle>(C, "circle_radius: C"));
      },
      nb::arg("C"));
  m.def(
      "circle_normal",
      [](const Dense<double>& C) {
        return to_vector(circle_normal(typed<masks::circle>(C, "circle_normal: C")));
      },
      nb::arg("C"));
}

}  // namespace conga::python
