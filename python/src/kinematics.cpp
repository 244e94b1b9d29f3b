// Chains, the built-in Panda and dual rig, the URDF loader, FK and Jacobians (single calls).
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nanobind/stl/map.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/set.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "common.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/robots/franka_panda.hpp"
#if defined(CONGA_PYTHON_URDF)
#include "conga/urdf/load_chain.hpp"
#endif

namespace conga::python {

PyChain make_py_chain(const Chain<double, Eigen::Dynamic>& chain) {
  if (chain.dof() == 7) return PyChain{chain.cast<double, 7>()};
  if (chain.dof() == 6) return PyChain{chain.cast<double, 6>()};
  return PyChain{chain};
}

namespace {

template <class F>
decltype(auto) visit(const PyChain& c, F&& f) {
  return std::visit(std::forward<F>(f), c.chain);
}
template <class F>
decltype(auto) visit(PyChain& c, F&& f) {
  return std::visit(std::forward<F>(f), c.chain);
}

/// q as the chain's argument; ValueError for a wrong size.
template <class C>
void check_q(const C& chain, const VectorArg& q, const char* what) {
  if (q.size() != chain.dof())
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(chain.dof()) +
                                " joint values for chain '" + chain.name() + "', got " +
                                std::to_string(q.size()));
  if (!q.allFinite()) throw std::invalid_argument(std::string(what) + ": q has a non-finite entry");
}

}  // namespace

void bind_kinematics(nb::module_& m) {
  nb::enum_<JacobianFrame>(m, "JacobianFrame",
                           "Frame of a geometric Jacobian (rows [linear; angular]).")
      .value("world_aligned", JacobianFrame::world_aligned,
             "Velocity of the frame's origin and angular velocity in world axes (Pinocchio "
             "LOCAL_WORLD_ALIGNED).")
      .value("body", JacobianFrame::body, "The same in the frame's own axes (Pinocchio LOCAL).");
  nb::enum_<robots::PandaEndEffector>(m, "PandaEndEffector")
      .value("flange", robots::PandaEndEffector::flange)
      .value("hand", robots::PandaEndEffector::hand)
      .value("tcp", robots::PandaEndEffector::tcp);
  nb::enum_<robots::PandaVariant>(m, "PandaVariant")
      .value("arm_hand", robots::PandaVariant::arm_hand)
      .value("arm_only", robots::PandaVariant::arm_only);

  nb::class_<PyChain> chain(m, "Chain", nb::is_weak_referenceable(),
                            "A serial kinematic chain: M(q) = base * prod M_i(q_i) * tool "
                            "(docs/conventions.md section 2).");
  chain
      .def_prop_ro("dof",
                   [](const PyChain& c) { return visit(c, [](auto& x) { return x.dof(); }); })
      .def_prop_ro(
          "name",
          [](const PyChain& c) { return visit(c, [](auto& x) { return std::string(x.name()); }); })
      .def_prop_ro("base_link",
                   [](const PyChain& c) {
                     return visit(c, [](auto& x) { return std::string(x.base_link()); });
                   })
      .def_prop_ro("tool_name",
                   [](const PyChain& c) {
                     return visit(c, [](auto& x) { return std::string(x.tool_name()); });
                   })
      .def_prop_ro(
          "joint_names",
          [](const PyChain& c) { return visit(c, [](auto& x) { return x.joint_names(); }); })
      .def_prop_ro(
          "link_names",
          [](const PyChain& c) { return visit(c, [](auto& x) { return x.link_names(); }); })
      .def_prop_ro(
          "frame_names",
          [](const PyChain& c) {
            return visit(c, [](auto& x) {
              std::vector<std::string> names;
              for (const auto& f : x.frames()) names.push_back(f.name);
              return names;
            });
          },
          "Names of the fixed frames (links reached through fixed joints).")
      .def_prop_ro(
          "base",
          [](const PyChain& c) {
            return visit(c, [](auto& x) { return Motor<double>(x.base()); });
          },
          "World <- base link motor (a copy).")
      .def_prop_ro(
          "tool",
          [](const PyChain& c) {
            return visit(c, [](auto& x) { return Motor<double>(x.tool()); });
          },
          "Last moving link <- end effector motor (a copy).")
      .def(
          "set_base",
          [](PyChain& c, const Motor<double>& M) { visit(c, [&](auto& x) { x.set_base(M); }); },
          nb::arg("base"), "Mounts the chain: replaces the world <- base link motor.")
      .def(
          "set_tool",
          [](PyChain& c, const Motor<double>& M, const std::string& name) {
            visit(c, [&](auto& x) { x.set_tool(M, name); });
          },
          nb::arg("tool"), nb::arg("name") = "")
      .def("lower_limits",
           [](const PyChain& c) {
             return visit(c, [](auto& x) { return Eigen::VectorXd(x.lower_limits()); });
           })
      .def("upper_limits",
           [](const PyChain& c) {
             return visit(c, [](auto& x) { return Eigen::VectorXd(x.upper_limits()); });
           })
      .def("velocity_limits",
           [](const PyChain& c) {
             return visit(c, [](auto& x) { return Eigen::VectorXd(x.velocity_limits()); });
           })
      .def("acceleration_limits",
           [](const PyChain& c) {
             return visit(c, [](auto& x) { return Eigen::VectorXd(x.acceleration_limits()); });
           })
      .def("effort_limits",
           [](const PyChain& c) {
             return visit(c, [](auto& x) { return Eigen::VectorXd(x.effort_limits()); });
           })
      .def(
          "clamp",
          [](const PyChain& c, const VectorArg& q) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.clamp");
              return Eigen::VectorXd(x.clamp(q));
            });
          },
          nb::arg("q"), "q moved into the position limits.")
      .def(
          "within",
          [](const PyChain& c, const VectorArg& q, double tolerance) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.within");
              return x.within(q, tolerance);
            });
          },
          nb::arg("q"), nb::arg("tolerance") = 0.0)
      .def(
          "validate",
          [](const PyChain& c, const VectorArg& q) { visit(c, [&](auto& x) { x.validate(q); }); },
          nb::arg("q"), "ValueError naming the joint for a wrong size or a non-finite entry.")
      .def(
          "fk",
          [](const PyChain& c, const VectorArg& q) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.fk");
              return x.end_effector(q);
            });
          },
          nb::arg("q"), "The end-effector motor M(q) in the world frame.")
      .def(
          "fk_jacobian",
          [](const PyChain& c, const VectorArg& q) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.fk_jacobian");
              typename std::decay_t<decltype(x)>::MotorJacobian J(8, x.dof());
              const Motor<double> M = x.end_effector(q, &J);
              return std::make_pair(M, numpy_of(J));
            });
          },
          nb::arg("q"), "(M, dM/dq): the motor and its analytic Jacobian, 8 x dof, in one pass.")
      .def(
          "fk_geometric",
          [](const PyChain& c, const VectorArg& q, JacobianFrame frame) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.fk_geometric");
              typename std::decay_t<decltype(x)>::GeometricJacobian J(6, x.dof());
              const Motor<double> M = x.end_effector(q, &J, frame);
              return std::make_pair(M, numpy_of(J));
            });
          },
          nb::arg("q"), nb::arg("frame") = JacobianFrame::world_aligned,
          "(M, J): the motor and the 6 x dof geometric Jacobian [linear; angular] in `frame`.")
      .def(
          "motor_jacobian",
          [](const PyChain& c, const VectorArg& q) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.motor_jacobian");
              return numpy_of(x.motor_jacobian(q));
            });
          },
          nb::arg("q"), "dM/dq, 8 x dof.")
      .def(
          "geometric_jacobian",
          [](const PyChain& c, const VectorArg& q, JacobianFrame frame) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.geometric_jacobian");
              return numpy_of(x.geometric_jacobian(q, frame));
            });
          },
          nb::arg("q"), nb::arg("frame") = JacobianFrame::world_aligned)
      .def(
          "link_motors",
          [](const PyChain& c, const VectorArg& q) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.link_motors");
              const auto motors = x.link_motors(q);
              return std::vector<Motor<double>>(motors.begin(), motors.end());
            });
          },
          nb::arg("q"), "World motor of every moving link.")
      .def(
          "frame_motor",
          [](const PyChain& c, const VectorArg& q, const std::string& name) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.frame_motor");
              return x.frame_motor(q, name);
            });
          },
          nb::arg("q"), nb::arg("frame"),
          "World motor of a named frame (base link, moving link, fixed frame or tool).")
      .def(
          "frame_jacobian",
          [](const PyChain& c, const VectorArg& q, const std::string& name, JacobianFrame f) {
            return visit(c, [&](auto& x) {
              check_q(x, q, "Chain.frame_jacobian");
              typename std::decay_t<decltype(x)>::GeometricJacobian J(6, x.dof());
              const Motor<double> M = x.frame_motor(q, name, &J, f);
              return std::make_pair(M, numpy_of(J));
            });
          },
          nb::arg("q"), nb::arg("frame"), nb::arg("jacobian_frame") = JacobianFrame::world_aligned,
          "(M, J) of a named frame; columns of joints that do not move it are zero.")
      .def("__copy__", [](const PyChain& c) { return c; })
      .def(
          "__deepcopy__", [](const PyChain& c, nb::handle) { return c; }, nb::arg("memo"))
      .def("__repr__", [](const PyChain& c) {
        return visit(c, [](auto& x) {
          return "conga.Chain('" + x.name() + "', dof=" + std::to_string(x.dof()) + ")";
        });
      });

  m.def(
      "franka_panda",
      [](robots::PandaEndEffector ee, robots::PandaVariant variant) {
        return PyChain{robots::franka_panda<double>(ee, variant)};
      },
      nb::arg("end_effector") = robots::PandaEndEffector::tcp,
      nb::arg("variant") = robots::PandaVariant::arm_hand,
      "The built-in Franka Emika Panda (7 joints), base at the world origin.");
  m.def(
      "franka_panda_home", [] { return Eigen::VectorXd(robots::franka_panda_home<double>()); },
      "The Panda's home configuration.");

  nb::class_<PyRig>(m, "DualArmRig", nb::is_weak_referenceable(),
                    "Two chains with their base motors set, and their table.")
      .def_ro("name", &PyRig::name)
      .def_prop_ro(
          "arm1", [](const PyRig& r) { return r.arm1; }, "A copy of arm 1.")
      .def_prop_ro(
          "arm2", [](const PyRig& r) { return r.arm2; }, "A copy of arm 2.")
      .def_ro("table_center", &PyRig::table_center)
      .def_ro("table_size", &PyRig::table_size);
  m.def(
      "dual_panda_rig",
      [](robots::PandaEndEffector ee, robots::PandaVariant variant) {
        auto rig = robots::dual_panda_rig<double>(ee, variant);
        return PyRig{rig.name, PyChain{rig.arm1}, PyChain{rig.arm2}, rig.table.center,
                     rig.table.size};
      },
      nb::arg("end_effector") = robots::PandaEndEffector::tcp,
      nb::arg("variant") = robots::PandaVariant::arm_hand,
      "Two Pandas on a table: arm 1 at y = -0.5, arm 2 at y = +0.5, bases at z = 1.");

#if defined(CONGA_PYTHON_URDF)
  nb::exception<urdf::LoadError>(m, "UrdfError", PyExc_ValueError);
  const auto options = [](const std::string& root, const std::string& tip,
                          const std::map<std::string, double>& lock,
                          const std::set<std::string>& exclude) {
    urdf::LoadOptions o;
    o.root_link = root;
    o.tip_link = tip;
    for (const auto& [k, v] : lock) o.lock_joints.emplace(k, v);
    for (const auto& k : exclude) o.exclude_links.insert(k);
    return o;
  };
  m.def(
      "load_urdf",
      [options](const std::string& path, const std::string& root, const std::string& tip,
                const std::map<std::string, double>& lock, const std::set<std::string>& exclude) {
        return make_py_chain(urdf::load_chain<double>(path, options(root, tip, lock, exclude)));
      },
      nb::arg("path"), nb::arg("root_link") = "", nb::arg("tip_link") = "",
      nb::arg("lock_joints") = std::map<std::string, double>{},
      nb::arg("exclude_links") = std::set<std::string>{},
      "Loads the chain root_link -> tip_link of a URDF file (conga.UrdfError on bad content).");
  m.def(
      "load_urdf_string",
      [options](const std::string& xml, const std::string& root, const std::string& tip,
                const std::map<std::string, double>& lock, const std::set<std::string>& exclude) {
        return make_py_chain(
            urdf::load_chain_from_string<double>(xml, options(root, tip, lock, exclude)));
      },
      nb::arg("xml"), nb::arg("root_link") = "", nb::arg("tip_link") = "",
      nb::arg("lock_joints") = std::map<std::string, double>{},
      nb::arg("exclude_links") = std::set<std::string>{}, "The same from URDF text.");
  m.attr("has_urdf") = true;
#else
  m.attr("has_urdf") = false;
#endif
}

}  // namespace conga::python
