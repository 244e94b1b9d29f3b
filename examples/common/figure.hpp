#pragma once
// Pictures of the experiments (--png PATH, and the demo's folder of figures), drawn off-screen
// with conga::render. The renderer is a compiled component that exists only where OSMesa and
// libpng were found; CMake then defines CONGA_EXAMPLES_HAVE_RENDER for the example programs.
// Without it every figure function reports that instead of drawing, and the numbers are still
// computed and printed.
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
#include <conga/render.hpp>
#endif

#include "experiment.hpp"

namespace conga::examples {

/// Size of every committed figure (docs/images/), pixels.
inline constexpr int figure_width = 640;
inline constexpr int figure_height = 480;

/// True when this build can draw pictures.
[[nodiscard]] constexpr bool have_renderer() {
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
  return true;
#else
  return false;
#endif
}

/// What to say when a picture was asked for but this build cannot draw.
inline const char* no_renderer_message() {
  return "this build of conga has no renderer (component conga::render needs OSMesa and libpng; "
         "Debian: libosmesa6-dev libpng-dev, then re-run CMake), so no picture is written";
}

#if defined(CONGA_EXAMPLES_HAVE_RENDER)

/// One view of a figure: a scene and the camera that looks at it.
struct Panel {
  render::Scene scene{figure_sizes()};
  render::Camera camera;

  static render::PrimitiveSizes figure_sizes() {
    render::PrimitiveSizes sizes;
    sizes.point_radius = 0.03;  // a target must peek out between the fingers that reach it
    return sizes;
  }
};

// The paper's colour code (white initial, grey final, green individual, blue cooperative, red
// targets), tuned for legibility: a more opaque white and a darker grey than the renderer's
// palette, on a darker background, so that the white ghosts stand out against both.
namespace figure_colors {
inline constexpr render::Color background{0.66f, 0.70f, 0.76f, 1.0f};
inline constexpr render::Color initial = render::colors::robot_initial.with_alpha(0.6f);
inline constexpr render::Color final_arm{0.42f, 0.43f, 0.45f, 1.0f};
inline constexpr render::Color individual = render::colors::robot_individual;
inline constexpr render::Color cooperative = render::colors::robot_cooperative;
}  // namespace figure_colors

/// The Panda's capsules 4 mm fatter, for the translucent initial arms: where a link did not move
/// (or turned about its own axis) the ghost would otherwise coincide with the final arm's
/// surface and z-fight into speckles; slightly fatter, it wraps the final arm cleanly.
inline const std::vector<render::NamedLinkCapsules>& ghost_capsules() {
  static const std::vector<render::NamedLinkCapsules> capsules = [] {
    std::vector<render::NamedLinkCapsules> inflated = render::panda_capsules();
    for (render::NamedLinkCapsules& body : inflated)
      for (render::Capsule& capsule : body.capsules) capsule.radius += 0.004;
    return inflated;
  }();
  return capsules;
}

/// Both arms of the rig at q = [q1; q2] in one colour; translucent colours use ghost_capsules().
template <class Derived>
void add_arms(render::Scene& scene,
              const Rig& rig,
              const Eigen::MatrixBase<Derived>& q,
              render::Color color,
              const std::string& name) {
  const auto& capsules = color.is_translucent() ? ghost_capsules() : render::panda_capsules();
  render::add_robot(scene, rig.arm1, q.template head<7>(), {color, "arm1 " + name}, capsules);
  render::add_robot(scene, rig.arm2, q.template tail<7>(), {color, "arm2 " + name}, capsules);
}

/// Renders the panels side by side (equal widths, left to right) into one width × height image.
inline render::Image render_panels(render::Renderer& renderer,
                                   const std::vector<Panel>& panels,
                                   int width = figure_width,
                                   int height = figure_height) {
  if (panels.size() == 1) return renderer.render(panels[0].scene, panels[0].camera, width, height);
  render::Image image(width, height);
  const int count = static_cast<int>(panels.size());
  for (int k = 0; k < count; ++k) {
    const int x0 = width * k / count;
    const int w = width * (k + 1) / count - x0;
    const render::Image part =
        renderer.render(panels[static_cast<std::size_t>(k)].scene,
                        panels[static_cast<std::size_t>(k)].camera, w, height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < w; ++x) image.set_pixel(x0 + x, y, part.pixel(x, y));
    if (k > 0)  // a thin white separator between panels
      for (int y = 0; y < height; ++y) image.set_pixel(x0, y, {255, 255, 255, 255});
  }
  return image;
}

/// Prints the scene's warnings (objects the renderer skipped, e.g. for a non-finite pose).
inline void report_scene_warnings(const std::vector<Panel>& panels, const char* figure) {
  for (const Panel& panel : panels)
    for (const std::string& warning : panel.scene.warnings())
      std::fprintf(stderr, "%s: %s\n", figure, warning.c_str());
}

/// Width of a figure of `panels` panels: 640 for one, 480 per panel for more (height 480).
[[nodiscard]] inline int figure_width_for(std::size_t panels) {
  return panels <= 1 ? figure_width : 480 * static_cast<int>(panels);
}

/// Renders and writes `panels` as PNG, figure_width_for(panels) × figure_height pixels.
inline void write_figure(render::Renderer& renderer,
                         const std::vector<Panel>& panels,
                         const std::string& path,
                         const char* figure) {
  report_scene_warnings(panels, figure);
  render::write_png(render_panels(renderer, panels, figure_width_for(panels.size()), figure_height),
                    path);
}

/// An off-screen renderer with the figures' background. Throws render::ContextError (naming every
/// back-end tried) when no GL context can be created.
inline render::Renderer make_figure_renderer(bool log_renderer = false) {
  render::RendererOptions options;
  options.log_renderer = log_renderer;
  options.background = figure_colors::background;
  return render::Renderer(options);
}

/// For the example programs: `make_panels()` builds the figure's panels; they are rendered with
/// a fresh off-screen renderer into `path`. Returns true when the PNG was written; otherwise
/// prints why (no GL context, unwritable path) and returns false.
template <class MakePanels>
bool save_figure(const std::string& path, const char* figure, MakePanels&& make_panels) {
  try {
    render::Renderer renderer = make_figure_renderer();
    write_figure(renderer, std::forward<MakePanels>(make_panels)(), path, figure);
    std::printf("wrote %s\n", path.c_str());
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: could not draw %s: %s\n", figure, path.c_str(), e.what());
    return false;
  }
}

#endif

/// What a program does with --png PATH in a build without the renderer: says so, returns false.
inline bool report_no_renderer(const std::string& path, const char* figure) {
  std::fprintf(stderr, "%s: --png %s: %s\n", figure, path.c_str(), no_renderer_message());
  return false;
}

}  // namespace conga::examples
