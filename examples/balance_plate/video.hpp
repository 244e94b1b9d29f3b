#pragma once
// The run as a video: table, two Pandas, the plate and the push as a red arrow, drawn off-screen
// by conga::render at 30 frames per second of simulated time and encoded by ffmpeg (Debian's
// ffmpeg, H.264 in MP4) through a pipe. Without ffmpeg the frames are written as a PNG sequence
// into PATH.frames/. The video is encoded to a temporary name beside PATH and renamed into place.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <conga/render.hpp>
#include <conga/sim/plant.hpp>

namespace balance_plate {

struct Frame {
  conga::sim::DualVector q;
  conga::sim::Pose plate;
  bool pushing = false;
  Eigen::Vector3d push_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d push_force = Eigen::Vector3d::Zero();
};

inline constexpr double frames_per_second = 30.0;

inline conga::render::Scene frame_scene(const conga::robots::DualArmRig<double, 7, 7>& rig,
                                        const Frame& f,
                                        const Eigen::Vector3d& plate_size) {
  conga::render::Scene scene;
  conga::render::add_rig(scene, rig, f.q.head<7>(), f.q.tail<7>());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = f.plate.orientation.toRotationMatrix();
  pose.translation() = f.plate.position;
  scene.add_box(pose, plate_size, conga::render::Color{0.85f, 0.75f, 0.35f, 1.0f});
  if (f.pushing && f.push_force.norm() > 0.0) {
    // Arrow ending at the pushed point, 1 cm per newton (at most 40 cm).
    const Eigen::Vector3d d = f.push_force.normalized();
    const double length = std::min(0.5, 0.015 * f.push_force.norm());
    const conga::render::Color red{0.9f, 0.1f, 0.1f, 1.0f};
    scene.add_capsule(f.push_point - length * d, f.push_point - 0.04 * d, 0.015, red);
    scene.add_sphere(f.push_point - 0.04 * d, 0.03, red);
  }
  return scene;
}

/// Renders the frames and writes the video (or PNG frames). Returns where the output went.
inline std::string write_video(const std::string& path,
                               const conga::robots::DualArmRig<double, 7, 7>& rig,
                               const std::vector<Frame>& frames,
                               const Eigen::Vector3d& plate_size) {
  namespace fs = std::filesystem;
  constexpr int width = 640, height = 360;
  conga::render::RendererOptions ro;
  ro.log_renderer = false;
  conga::render::Renderer renderer(ro);
  const conga::render::Camera camera = conga::render::Camera::look_at(
      Eigen::Vector3d(2.2, -1.4, 1.9), Eigen::Vector3d(0.3, 0.0, 1.2));
  const bool have_ffmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
  if (!have_ffmpeg) {
    const fs::path dir = path + ".frames";
    fs::create_directories(dir);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", i);
      conga::render::write_png(
          renderer.render(frame_scene(rig, frames[i], plate_size), camera, width, height),
          dir / name);
    }
    return dir.string() + " (ffmpeg not found: PNG frames)";
  }
  const fs::path target(path);
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp.mp4");
  const std::string command = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                              std::to_string(width) + "x" + std::to_string(height) +
                              " -r 30 -i - " + "-pix_fmt yuv420p -c:v libx264 -preset veryfast '" +
                              temporary.string() + "'";
  FILE* pipe = popen(command.c_str(), "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start ffmpeg: " + command);
  bool ok = true;
  for (const Frame& f : frames) {
    const conga::render::Image image =
        renderer.render(frame_scene(rig, f, plate_size), camera, width, height);
    if (std::fwrite(image.rgba.data(), 1, image.rgba.size(), pipe) != image.rgba.size()) {
      ok = false;
      break;
    }
  }
  if (pclose(pipe) != 0 || !ok) {
    fs::remove(temporary);
    throw std::runtime_error("ffmpeg failed to encode " + path);
  }
  fs::rename(temporary, target);
  return target.string();
}

}  // namespace balance_plate
