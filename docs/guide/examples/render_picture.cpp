// Guide: render a picture (docs/guide/render.md). Component conga::render (OSMesa or EGL).
#include <Eigen/Core>
#include <conga/render.hpp>
#include <conga/robots.hpp>
#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  using namespace conga;
  const std::filesystem::path out =
      argc > 1 ? argv[1] : std::filesystem::temp_directory_path() / "conga_guide_rig.png";
  const auto rig = robots::dual_panda_rig<double>();
  Eigen::Matrix<double, 7, 1> ready;
  ready << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;

  render::Scene scene;
  render::add_rig(scene, rig, ready, ready);  // table and both arms
  scene.add(point(0.5, 0.0, 1.4));            // any CGA primitive: point, line, circle, sphere…
  try {
    render::Renderer renderer;  // off-screen context: no window, no display needed
    const render::Camera camera =
        render::Camera::look_at(Eigen::Vector3d(2.5, 1.5, 2.0), Eigen::Vector3d(0.3, 0.0, 1.1));
    const render::Image image = renderer.render(scene, camera, 320, 240);
    render::write_png(image, out);
    std::printf("%s: %dx%d via %s\n", out.string().c_str(), image.width, image.height,
                renderer.renderer_string().c_str());
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "render: %s\n", error.what());
    return 1;
  }
}
