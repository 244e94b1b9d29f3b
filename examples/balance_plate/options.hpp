#pragma once
// Command line of balance_plate (see balance_plate.cpp for what each option does).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include <conga/sim/plant.hpp>

namespace balance_plate {

struct Options {
  double duration = 6.0;
  std::optional<conga::sim::Disturbance> push;
  std::uint64_t seed = 1;
  double noise = 0.0;       // σ of the measured q [rad]; q̇ gets 10σ [rad/s]
  double plate_mass = 1.0;  // [kg], the plant's and the controller's
  std::string json, csv, plots, video;
  bool realtime_check = false;
  std::string plant = "own";  // "own" (conga's RigidPlatePlant) or "mujoco" (conga::mujoco)
};

inline const char* usage() {
  return "usage: balance_plate [--duration S] [--push HAND FX FY FZ START LENGTH | --no-push]\n"
         "                     [--seed N] [--noise STD] [--plate-mass KG] [--json PATH] [--csv "
         "PATH]\n"
         "                     [--plots DIR] [--video PATH] [--realtime-check] [--plant "
         "own|mujoco]\n"
         "  HAND is 1, 2 or plate; forces in N (world axes), START and LENGTH in s.\n"
         "  Default push: hand 1, (20, 0, 0) N at t = 3 s for 0.5 s.\n"
         "  --plant mujoco runs on MuJoCo, the plate held by the fingers' friction (needs a build\n"
         "  with the conga::mujoco component).\n";
}

inline double number(const std::string& text, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw std::invalid_argument(std::string(what) + ": '" + text + "' is not a finite number");
  return v;
}

/// Parses argv; throws std::invalid_argument with a message on anything it cannot use.
inline Options parse(int argc, char** argv) {
  Options o;
  conga::sim::Disturbance push;
  push.target = conga::sim::DisturbanceTarget::hand1;
  push.start = 3.0;
  push.duration = 0.5;
  push.force = Eigen::Vector3d(20.0, 0.0, 0.0);
  o.push = push;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(opt + " needs a value");
      return argv[++i];
    };
    const auto path = [&]() {
      std::string p = next();
      if (p.empty()) throw std::invalid_argument(opt + " needs a non-empty path");
      return p;
    };
    if (opt == "--help" || opt == "-h") {
      std::fputs(usage(), stdout);
      std::exit(0);
    } else if (opt == "--duration") {
      o.duration = number(next(), "--duration");
      if (!(o.duration > 0.0) || o.duration > 3600.0)
        throw std::invalid_argument("--duration must be in (0, 3600] s");
    } else if (opt == "--push") {
      const std::string hand = next();
      if (hand == "1")
        push.target = conga::sim::DisturbanceTarget::hand1;
      else if (hand == "2")
        push.target = conga::sim::DisturbanceTarget::hand2;
      else if (hand == "plate")
        push.target = conga::sim::DisturbanceTarget::plate;
      else
        throw std::invalid_argument("--push: HAND is 1, 2 or plate, not '" + hand + "'");
      for (int k = 0; k < 3; ++k) push.force[k] = number(next(), "--push force");
      push.start = number(next(), "--push START");
      push.duration = number(next(), "--push LENGTH");
      if (push.start < 0.0 || push.duration < 0.0)
        throw std::invalid_argument("--push: START and LENGTH must not be negative");
      o.push = push;
    } else if (opt == "--no-push") {
      o.push.reset();
    } else if (opt == "--seed") {
      o.seed = static_cast<std::uint64_t>(number(next(), "--seed"));
    } else if (opt == "--noise") {
      o.noise = number(next(), "--noise");
      if (o.noise < 0.0) throw std::invalid_argument("--noise must not be negative");
    } else if (opt == "--plate-mass") {
      o.plate_mass = number(next(), "--plate-mass");
      if (!(o.plate_mass > 0.0)) throw std::invalid_argument("--plate-mass must be positive");
    } else if (opt == "--json") {
      o.json = path();
    } else if (opt == "--csv") {
      o.csv = path();
    } else if (opt == "--plots") {
      o.plots = path();
    } else if (opt == "--video") {
      o.video = path();
    } else if (opt == "--plant") {
      o.plant = next();
      if (o.plant != "own" && o.plant != "mujoco")
        throw std::invalid_argument("--plant is own or mujoco, not '" + o.plant + "'");
    } else if (opt == "--realtime-check") {
      o.realtime_check = true;
    } else {
      throw std::invalid_argument("unknown option '" + opt + "'");
    }
  }
  if (!o.json.empty() && o.json == o.csv)
    throw std::invalid_argument("--json and --csv name the same file");
  if (!o.video.empty() && (o.video == o.json || o.video == o.csv))
    throw std::invalid_argument("--video names the same file as --json or --csv");
  return o;
}

}  // namespace balance_plate
