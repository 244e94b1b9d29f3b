// conga::render in Python (built when the render component is): scenes of robots and primitives,
// cameras, the off-screen renderer (OSMesa or EGL; Mesa's llvmpipe with GALLIUM_DRIVER=llvmpipe)
// returning an (H, W, 4) or (H, W, 3) uint8 NumPy image, and PNG writing and reading.
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "common.hpp"
#include "conga/render.hpp"
#include "conga/render/rig.hpp"
#include "multivector.hpp"

namespace conga::python {

namespace {

namespace r = conga::render;

using ImageArray = nb::ndarray<nb::numpy, std::uint8_t>;

/// A colour from (r, g, b) or (r, g, b, a) in [0, 1], or the default for None. Out-of-range
/// colours are left to the scene, which skips the object with a warning.
r::Color color_of(const std::optional<VectorArg>& c, r::Color fallback, const char* who) {
  if (!c.has_value()) return fallback;
  if (c->size() != 3 && c->size() != 4)
    throw std::invalid_argument(std::string(who) + ": a colour is (r, g, b) or (r, g, b, a)");
  const auto& v = *c;
  return r::Color{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                  v.size() == 4 ? static_cast<float>(v[3]) : 1.0f};
}

Eigen::Vector3d vec3(const VectorArg& v, const char* who) {
  check_size(v, 3, who);
  return v;
}

Eigen::Isometry3d isometry_of(const Motor<double>& M) {
  return conga::to_isometry(M);
}

template <Mask M>
bool fits(const Dense<double>& X) {
  for (int i = 0; i < 32; ++i)
    if (!contains(M, i) && X[i] != 0.0) return false;
  return true;
}

/// Draws a multivector by its type: point, point pair, line, circle, plane or sphere (the first
/// whose blades hold all of X's).
void add_primitive(r::Scene& s, const Dense<double>& X, const std::optional<VectorArg>& color) {
  const char* who = "Scene.add";
  if (fits<masks::point>(X))
    return s.add(X.eval<masks::point>(), color_of(color, r::colors::point, who));
  if (fits<masks::point_pair>(X))
    return s.add(X.eval<masks::point_pair>(), color_of(color, r::colors::point_pair, who));
  if (fits<masks::line>(X))
    return s.add(X.eval<masks::line>(), color_of(color, r::colors::line, who));
  if (fits<masks::circle>(X))
    return s.add(X.eval<masks::circle>(), color_of(color, r::colors::circle, who));
  if (fits<masks::plane>(X))
    return s.add(X.eval<masks::plane>(), color_of(color, r::colors::plane, who));
  if (fits<masks::sphere>(X))
    return s.add(X.eval<masks::sphere>(), color_of(color, r::colors::sphere, who));
  throw std::invalid_argument(
      "Scene.add: expected a point, point pair, line, circle, plane or sphere (a multivector "
      "with only those blades)");
}

template <class F>
void with_chain(const PyChain& c, F&& f) {
  std::visit(std::forward<F>(f), c.chain);
}

/// The image as an (H, W, 4) uint8 array owning the pixels (moved, not copied), or (H, W, 3).
nb::object to_numpy(r::Image&& image, int channels) {
  const std::size_t h = static_cast<std::size_t>(image.height);
  const std::size_t w = static_cast<std::size_t>(image.width);
  if (channels == 4) {
    auto* owned = new std::vector<std::uint8_t>(std::move(image.rgba));
    nb::capsule owner(owned,
                      [](void* p) noexcept { delete static_cast<std::vector<std::uint8_t>*>(p); });
    return nb::cast(ImageArray(owned->data(), {h, w, 4}, owner));
  }
  auto* rgb = new std::vector<std::uint8_t>(h * w * 3);
  for (std::size_t i = 0; i < h * w; ++i)
    std::memcpy(rgb->data() + 3 * i, image.rgba.data() + 4 * i, 3);
  nb::capsule owner(rgb,
                    [](void* p) noexcept { delete static_cast<std::vector<std::uint8_t>*>(p); });
  return nb::cast(ImageArray(rgb->data(), {h, w, 3}, owner));
}

using InImage = nb::ndarray<const std::uint8_t, nb::ndim<3>, nb::c_contig, nb::device::cpu>;

r::Image from_numpy(const InImage& a) {
  if (a.shape(2) != 3 && a.shape(2) != 4)
    throw std::invalid_argument("write_png: expected an (H, W, 3) or (H, W, 4) uint8 array");
  if (a.shape(0) < 1 || a.shape(1) < 1 || a.shape(0) > r::max_image_size ||
      a.shape(1) > r::max_image_size)
    throw std::invalid_argument("write_png: each side must be in [1, " +
                                std::to_string(r::max_image_size) + "]");
  r::Image image(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  const std::size_t n = a.shape(0) * a.shape(1), c = a.shape(2);
  const std::uint8_t* p = a.data();
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(image.rgba.data() + 4 * i, p + c * i, c);
    if (c == 3) image.rgba[4 * i + 3] = 255;
  }
  return image;
}

}  // namespace

void bind_render(nb::module_& m) {
  nb::exception<r::RenderError>(m, "RenderError", PyExc_RuntimeError);
  nb::exception<r::ContextError>(m, "RenderContextError", PyExc_RuntimeError);

  nb::enum_<r::Backend>(m, "RenderBackend")
      .value("automatic", r::Backend::automatic)
      .value("osmesa", r::Backend::osmesa)
      .value("egl", r::Backend::egl);
  nb::enum_<r::CameraPreset>(m, "CameraPreset")
      .value("front", r::CameraPreset::front)
      .value("side", r::CameraPreset::side)
      .value("top", r::CameraPreset::top)
      .value("three_quarter", r::CameraPreset::three_quarter);

  nb::class_<r::Camera>(m, "Camera", "A perspective camera (metres, degrees).")
      .def(nb::init<>())
      .def_static(
          "look_at",
          [](const VectorArg& eye, const VectorArg& target, const VectorArg& up, double fov) {
            return r::Camera::look_at(vec3(eye, "Camera.look_at: eye"),
                                      vec3(target, "Camera.look_at: target"),
                                      vec3(up, "Camera.look_at: up"), fov);
          },
          nb::arg("eye"), nb::arg("target"), nb::arg("up") = Eigen::Vector3d::UnitZ().eval(),
          nb::arg("vertical_fov_deg") = 40.0)
      .def_static("preset", &r::Camera::preset, nb::arg("which"))
      .def_prop_rw(
          "eye", [](const r::Camera& c) { return c.eye; },
          [](r::Camera& c, const VectorArg& v) { c.eye = vec3(v, "Camera.eye"); })
      .def_prop_rw(
          "target", [](const r::Camera& c) { return c.target; },
          [](r::Camera& c, const VectorArg& v) { c.target = vec3(v, "Camera.target"); })
      .def_prop_rw(
          "up", [](const r::Camera& c) { return c.up; },
          [](r::Camera& c, const VectorArg& v) { c.up = vec3(v, "Camera.up"); })
      .def_rw("vertical_fov_deg", &r::Camera::vertical_fov_deg)
      .def_rw("near_plane", &r::Camera::near_plane)
      .def_rw("far_plane", &r::Camera::far_plane)
      .def("validate", &r::Camera::validate, "ValueError for an unusable camera.");

  using Opt = std::optional<VectorArg>;
  nb::class_<r::Scene>(m, "Scene",
                       "What to draw. Objects with bad input are skipped with a message in "
                       "warnings (never drawn, never an error).")
      .def(nb::init<>())
      .def(
          "add_table",
          [](r::Scene& s, const VectorArg& center, const VectorArg& size, const Opt& color) {
            s.add_table(vec3(center, "Scene.add_table: center"),
                        vec3(size, "Scene.add_table: size"),
                        color_of(color, r::colors::table, "Scene.add_table"));
          },
          nb::arg("center") = Eigen::Vector3d(0.0, 0.0, 0.5),
          nb::arg("size") = Eigen::Vector3d(1.0, 2.0, 1.0), nb::arg("color") = nb::none())
      .def(
          "add_box",
          [](r::Scene& s, const Motor<double>& pose, const VectorArg& size, const Opt& color) {
            s.add_box(isometry_of(pose), vec3(size, "Scene.add_box: size"),
                      color_of(color, r::colors::table, "Scene.add_box"));
          },
          nb::arg("pose"), nb::arg("size"), nb::arg("color") = nb::none(),
          "A box of `size` (full edges) posed by the motor `pose` (box centre -> world).")
      .def(
          "add_robot",
          [](r::Scene& s, const PyChain& chain, const VectorArg& q, const Opt& color,
             const std::string& name) {
            const r::RobotStyle style{color_of(color, r::colors::robot_final, "Scene.add_robot"),
                                      name};
            with_chain(chain, [&](const auto& c) {
              check_size(q, c.dof(), "Scene.add_robot: q");
              using Q = typename std::decay_t<decltype(c)>::Configuration;
              r::add_robot(s, c, Q(q), style);
            });
          },
          nb::arg("chain"), nb::arg("q"), nb::arg("color") = nb::none(), nb::arg("name") = "robot",
          "The chain's capsules (the Panda's) at configuration q.")
      .def(
          "add_rig",
          [](r::Scene& s, const PyRig& rig, const VectorArg& q) {
            s.add_table(rig.table_center, rig.table_size);
            const r::RobotStyle styles[2] = {{r::colors::robot_orange, "arm1"},
                                             {r::colors::robot_cooperative, "arm2"}};
            Eigen::Index offset = 0;
            int arm = 0;
            for (const PyChain* chain : {&rig.arm1, &rig.arm2}) {
              with_chain(*chain, [&](const auto& c) {
                if (arm == 0) {
                  const Eigen::Index total =
                      c.dof() + std::visit([](const auto& c2) { return Eigen::Index(c2.dof()); },
                                           rig.arm2.chain);
                  check_size(q, total, "Scene.add_rig: q");
                }
                using Q = typename std::decay_t<decltype(c)>::Configuration;
                r::add_robot(s, c, Q(q.segment(offset, c.dof())), styles[arm]);
                offset += c.dof();
              });
              ++arm;
            }
          },
          nb::arg("rig"), nb::arg("q"), "The rig's table and both arms at q = [q1; q2].")
      .def(
          "add_point",
          [](r::Scene& s, const VectorArg& p, const Opt& color) {
            s.add_point(vec3(p, "Scene.add_point"),
                        color_of(color, r::colors::point, "Scene.add_point"));
          },
          nb::arg("position"), nb::arg("color") = nb::none())
      .def(
          "add_point_pair",
          [](r::Scene& s, const VectorArg& a, const VectorArg& b, const Opt& color) {
            s.add_point_pair(vec3(a, "Scene.add_point_pair: a"), vec3(b, "Scene.add_point_pair: b"),
                             color_of(color, r::colors::point_pair, "Scene.add_point_pair"));
          },
          nb::arg("a"), nb::arg("b"), nb::arg("color") = nb::none())
      .def(
          "add_capsule",
          [](r::Scene& s, const VectorArg& a, const VectorArg& b, double radius, const Opt& color) {
            s.add_capsule(vec3(a, "Scene.add_capsule: p1"), vec3(b, "Scene.add_capsule: p2"),
                          radius, color_of(color, r::colors::robot_final, "Scene.add_capsule"));
          },
          nb::arg("p1"), nb::arg("p2"), nb::arg("radius"), nb::arg("color") = nb::none())
      .def(
          "add_line",
          [](r::Scene& s, const VectorArg& p, const VectorArg& d, const Opt& color) {
            s.add_line(vec3(p, "Scene.add_line: point"), vec3(d, "Scene.add_line: direction"),
                       color_of(color, r::colors::line, "Scene.add_line"));
          },
          nb::arg("point"), nb::arg("direction"), nb::arg("color") = nb::none())
      .def(
          "add_circle",
          [](r::Scene& s, const VectorArg& c, const VectorArg& n, double radius, const Opt& color) {
            s.add_circle(vec3(c, "Scene.add_circle: center"), vec3(n, "Scene.add_circle: normal"),
                         radius, color_of(color, r::colors::circle, "Scene.add_circle"));
          },
          nb::arg("center"), nb::arg("normal"), nb::arg("radius"), nb::arg("color") = nb::none())
      .def(
          "add_plane",
          [](r::Scene& s, const VectorArg& n, double distance, const VectorArg& anchor,
             const Opt& color) {
            s.add_plane(vec3(n, "Scene.add_plane: normal"), distance,
                        vec3(anchor, "Scene.add_plane: anchor"),
                        color_of(color, r::colors::plane, "Scene.add_plane"));
          },
          nb::arg("normal"), nb::arg("distance"),
          nb::arg("anchor") = Eigen::Vector3d::Zero().eval(), nb::arg("color") = nb::none(),
          "The plane n.x = distance, a translucent square.")
      .def(
          "add_sphere",
          [](r::Scene& s, const VectorArg& c, double radius, const Opt& color) {
            s.add_sphere(vec3(c, "Scene.add_sphere: center"), radius,
                         color_of(color, r::colors::sphere, "Scene.add_sphere"));
          },
          nb::arg("center"), nb::arg("radius"), nb::arg("color") = nb::none())
      .def(
          "add_frame",
          [](r::Scene& s, const Motor<double>& M, double length) { s.add_frame(M, length); },
          nb::arg("motor"), nb::arg("length") = 0.0, "Axes x, y, z (red, green, blue) at M.")
      .def("add", &add_primitive, nb::arg("primitive"), nb::arg("color") = nb::none(),
           "A Multivector drawn by its type: point, point pair, line, circle, plane or sphere "
           "(ValueError for anything else; imaginary ones are skipped with a warning).")
      .def_prop_ro("warnings", &r::Scene::warnings)
      .def_prop_ro("object_count", &r::Scene::object_count)
      .def_prop_ro("shape_count", [](const r::Scene& s) { return s.shapes().size(); })
      .def("clear", &r::Scene::clear);

  nb::class_<r::Renderer>(m, "Renderer",
                          "An off-screen OpenGL 3.3 renderer (OSMesa or EGL). Use it from the "
                          "thread that created it.")
      .def(
          "__init__",
          [](r::Renderer* self, r::Backend backend, int samples, const Opt& background,
             bool log_renderer) {
            r::RendererOptions o;
            o.backend = backend;
            o.samples = samples;
            o.background = color_of(background, r::colors::background, "Renderer");
            o.log_renderer = log_renderer;
            new (self) r::Renderer(o);
          },
          nb::arg("backend") = r::Backend::automatic, nb::arg("samples") = 4,
          nb::arg("background") = nb::none(), nb::arg("log_renderer") = false,
          "RenderContextError when no back-end works.")
      .def(
          "render",
          [](r::Renderer& self, const r::Scene& scene, const r::Camera& camera, int width,
             int height, int channels) {
            if (channels != 3 && channels != 4)
              throw std::invalid_argument("Renderer.render: channels is 3 (RGB) or 4 (RGBA)");
            return to_numpy(self.render(scene, camera, width, height), channels);
          },
          nb::arg("scene"), nb::arg("camera"), nb::arg("width"), nb::arg("height"),
          nb::arg("channels") = 4,
          "The image as a (height, width, channels) uint8 array, top row first.")
      .def_prop_ro("renderer_string", &r::Renderer::renderer_string)
      .def_prop_ro("version_string", &r::Renderer::version_string)
      .def_prop_ro("backend", &r::Renderer::backend)
      .def_prop_ro("samples", &r::Renderer::samples);

  m.def(
      "write_png",
      [](const InImage& image, const std::filesystem::path& path) {
        r::write_png(from_numpy(image), path);
      },
      nb::arg("image").noconvert(), nb::arg("path"),
      "Writes an (H, W, 3) or (H, W, 4) uint8 C-contiguous array as a PNG (atomically: a "
      "failed write leaves an existing file untouched). RenderError on failure.");
  m.def(
      "read_png", [](const std::filesystem::path& path) { return to_numpy(r::read_png(path), 4); },
      nb::arg("path"), "Any PNG as an (H, W, 4) uint8 array. RenderError on failure.");
  m.def(
      "render_backend_available", [](r::Backend b) { return r::backend_compiled_in(b); },
      nb::arg("backend"), "True when this build has the back-end compiled in.");
}

}  // namespace conga::python
