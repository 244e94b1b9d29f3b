#pragma once
// The run's plots as PNG, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal): plate
// tilt, grasp error, absolute height, joint torques against their limits, MPC solve time per
// tick. Data and script go to a temporary folder; each picture is drawn to a temporary name in
// DIR and renamed into place, so a failed run leaves earlier pictures intact.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <conga/sim/log.hpp>

namespace balance_plate {

struct TickTime {
  double t, ms;
};

inline const std::vector<std::string>& plot_names() {
  static const std::vector<std::string> names{"tilt.png", "grasp_error.png", "height.png",
                                              "torques.png", "mpc_solve_time.png"};
  return names;
}

/// Draws the plots into `dir` (created if missing). Throws std::runtime_error naming what failed.
inline void write_plots(const std::string& dir,
                        const conga::sim::SampleLog& log,
                        const std::vector<TickTime>& ticks,
                        const Eigen::Matrix<double, 14, 1>& torque_limits) {
  namespace fs = std::filesystem;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw std::runtime_error(
        "gnuplot is not installed (Debian: gnuplot-nox; scripts/install-deps.sh)");
  fs::create_directories(dir);
  const fs::path work =
      fs::temp_directory_path() / ("conga-plots-" + std::to_string(static_cast<long>(::getpid())));
  fs::create_directories(work);
  const std::vector<std::string> columns = conga::sim::sample_log_columns();
  const auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return c;
    throw std::logic_error("no column " + name);
  };
  {
    std::ofstream data(work / "samples.tsv");
    const double z0 = log.size() > 0 ? log.value(0, column("plate_z")) : 0.0;
    for (std::size_t r = 0; r < log.size(); r += 5) {
      data << log.value(r, 0) << '\t' << log.value(r, column("tilt_deg")) << '\t'
           << 1e3 * log.value(r, column("grasp1_err_m")) << '\t'
           << 1e3 * log.value(r, column("grasp2_err_m")) << '\t'
           << 1e3 * log.value(r, column("grasp1_err_rad")) << '\t'
           << 1e3 * log.value(r, column("grasp2_err_rad")) << '\t'
           << 100.0 * (log.value(r, column("plate_z")) - z0);
      for (int j = 0; j < 14; ++j) {
        const std::string name =
            "tau" + std::to_string(j / 7 + 1) + "_" + std::to_string(j % 7 + 1);
        data << '\t' << log.value(r, column(name)) / torque_limits[j];
      }
      data << '\n';
    }
    std::ofstream tick_data(work / "ticks.tsv");
    for (const TickTime& t : ticks) tick_data << t.t << '\t' << t.ms << '\n';
    if (!data || !tick_data) throw std::runtime_error("cannot write plot data in " + work.string());
  }
  const auto out = [&](const std::string& name) {
    return (fs::path(dir) / ("." + name + ".tmp")).string();
  };
  std::ofstream script(work / "plots.gp");
  script << "set terminal pngcairo size 900,380 font 'sans,10'\n"
            "set grid\nset key top right\nset xlabel 'time [s]'\n"
            "set datafile separator '\\t'\n";
  script << "set output '" << out("tilt.png") << "'\nset ylabel 'plate tilt [deg]'\n"
         << "plot '" << (work / "samples.tsv").string() << "' u 1:2 w l lw 2 t 'tilt'\n";
  script << "set output '" << out("grasp_error.png") << "'\nset ylabel 'grasp error [mm, mrad]'\n"
         << "plot for [c=3:6] '" << (work / "samples.tsv").string()
         << "' u 1:c w l lw 2 t word('hand1_mm hand2_mm hand1_mrad hand2_mrad', c-2)\n";
  script << "set output '" << out("height.png") << "'\nset ylabel 'plate height above start [cm]'\n"
         << "plot '" << (work / "samples.tsv").string() << "' u 1:7 w l lw 2 t 'height'\n";
  script << "set output '" << out("torques.png") << "'\nset ylabel 'torque / limit'\n"
         << "set yrange [-1.1:1.1]\nset key outside right\n"
         << "plot for [c=8:21] '" << (work / "samples.tsv").string()
         << "' u 1:c w l t sprintf('arm%d j%d', (c-8)/7+1, (c-8)%7+1), 1 w l lc 'black' dt 2 t "
            "'limit', -1 w l lc 'black' dt 2 notitle\n"
         << "set autoscale y\nset key top right\n";
  script << "set output '" << out("mpc_solve_time.png") << "'\nset ylabel 'MPC solve [ms]'\n"
         << "plot '" << (work / "ticks.tsv").string()
         << "' u 1:2 w impulses t 'per tick', 10 w l lc 'red' dt 2 t '10 ms budget'\n";
  script.close();
  if (!script) throw std::runtime_error("cannot write the gnuplot script in " + work.string());
  const std::string command = "gnuplot '" + (work / "plots.gp").string() + "' 2>&1";
  if (std::system(command.c_str()) != 0) {
    for (const std::string& name : plot_names()) fs::remove(out(name));
    throw std::runtime_error("gnuplot failed (" + command + ")");
  }
  for (const std::string& name : plot_names()) fs::rename(out(name), fs::path(dir) / name);
  fs::remove_all(work);
}

}  // namespace balance_plate
