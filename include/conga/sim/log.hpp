#pragma once
/// The closed loop's sample log: one row per 1 ms step in storage reserved before the run, written
/// as CSV (atomically) afterwards. The run summary is written with json_writer.hpp.
///
/// Columns (this order; `sample_log_columns()` lists them):
///   t                                       time [s]
///   q1_1 … q1_7, q2_1 … q2_7                joint positions, arm 1 then arm 2 [rad]
///   qd1_1 … qd1_7, qd2_1 … qd2_7            joint velocities [rad/s]
///   tau1_1 … tau1_7, tau2_1 … tau2_7        torques applied (commanded, after saturation) [N·m]
///   plate_x plate_y plate_z                 plate centre, world [m]
///   plate_qw plate_qx plate_qy plate_qz     plate orientation, unit quaternion (plate → world)
///   tilt_deg                                angle between the plate's normal and world z [deg]
///   grasp1_err_m grasp1_err_rad             hand 1 ↔ its grasp frame: translation [m], angle [rad]
///   grasp2_err_m grasp2_err_rad             the same for hand 2
///   mpc_solve_ms                            the controller's solve time in this step [ms] (nan if
///                                           none was solved)
///   status                                  the plant's status after the step (to_string name)
/// Numbers are written with std::to_chars' shortest round-trip form: the same run gives the same
/// bytes, and every value parses back exactly.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "conga/sim/atomic_file.hpp"
#include "conga/sim/json_writer.hpp"
#include "conga/sim/plant.hpp"

namespace conga::sim {

/// The CSV header's column names, in order.
[[nodiscard]] inline std::vector<std::string> sample_log_columns() {
  std::vector<std::string> c{"t"};
  for (const char* group : {"q", "qd", "tau"})
    for (int arm = 1; arm <= 2; ++arm)
      for (int j = 1; j <= 7; ++j)
        c.push_back(std::string(group) + std::to_string(arm) + "_" + std::to_string(j));
  for (const char* n : {"plate_x", "plate_y", "plate_z", "plate_qw", "plate_qx", "plate_qy",
                        "plate_qz", "tilt_deg", "grasp1_err_m", "grasp1_err_rad", "grasp2_err_m",
                        "grasp2_err_rad", "mpc_solve_ms", "status"})
    c.emplace_back(n);
  return c;
}

/// Angle between the normal (z axis) of a body with orientation `q` and world z [deg].
[[nodiscard]] inline double tilt_degrees(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d n = q * Eigen::Vector3d::UnitZ();
  return std::atan2(n.head<2>().norm(), n.z()) * (180.0 / std::numbers::pi);
}

/// Rows of samples in preallocated storage. `record` never allocates: once `capacity()` rows are
/// stored, further samples are dropped and counted (`dropped()`).
class SampleLog {
 public:
  /// Numeric columns per row (all but `status`).
  static constexpr std::size_t numeric_columns = 1 + 3 * dual_arm_dof + 7 + 1 + 4 + 1;

  SampleLog() = default;
  /// Room for `capacity` rows.
  explicit SampleLog(std::size_t capacity) { reserve(capacity); }
  /// Room for a run of `duration` seconds sampled every `time_step` (plus the initial sample).
  SampleLog(double duration, double time_step)
      : SampleLog(static_cast<std::size_t>(std::ceil(duration / time_step)) + 1) {}

  /// Clears the log and makes room for `capacity` rows (this allocates).
  void reserve(std::size_t capacity) {
    values_.assign(capacity * numeric_columns, 0.0);
    status_.assign(capacity, PlantStatus::ok);
    capacity_ = capacity;
    size_ = 0;
    dropped_ = 0;
  }
  void clear() noexcept {
    size_ = 0;
    dropped_ = 0;
  }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t dropped() const noexcept { return dropped_; }

  /// Records the plant's current state (through the Plant interface only, so any plant will do)
  /// and the controller's solve time of this step. Returns false if the log was full.
  bool record(const Plant& plant,
              double mpc_solve_ms = std::numeric_limits<double>::quiet_NaN()) noexcept {
    if (size_ == capacity_) {
      ++dropped_;
      return false;
    }
    double* row = values_.data() + size_ * numeric_columns;
    *row++ = plant.time();
    for (const DualVector* v : {&plant.q(), &plant.qd(), &plant.applied_torque()})
      for (int j = 0; j < dual_arm_dof; ++j) *row++ = (*v)[j];
    const Pose plate = plant.plate_pose();
    for (int k = 0; k < 3; ++k) *row++ = plate.position[k];
    *row++ = plate.orientation.w();
    *row++ = plate.orientation.x();
    *row++ = plate.orientation.y();
    *row++ = plate.orientation.z();
    *row++ = tilt_degrees(plate.orientation);
    for (int i = 0; i < 2; ++i) {
      const GraspError e = plant.grasp_error(i);
      *row++ = e.translation;
      *row++ = e.rotation;
    }
    *row++ = mpc_solve_ms;
    status_[size_] = plant.status();
    ++size_;
    return true;
  }

  /// Numeric value of row `r`, column `c` (column order as in the header; `status` excluded).
  [[nodiscard]] double value(std::size_t r, std::size_t c) const {
    if (r >= size_ || c >= numeric_columns)
      throw std::out_of_range("conga::sim::SampleLog::value: row or column out of range");
    return values_[r * numeric_columns + c];
  }
  [[nodiscard]] PlantStatus status(std::size_t r) const { return status_.at(r); }

  /// The whole log as CSV text: the header row, then one line per sample.
  [[nodiscard]] std::string csv() const {
    std::string out;
    out.reserve(64 + size_ * numeric_columns * 12);
    const std::vector<std::string> names = sample_log_columns();
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (c > 0) out += ',';
      out += names[c];
    }
    out += '\n';
    for (std::size_t r = 0; r < size_; ++r) {
      const double* row = values_.data() + r * numeric_columns;
      for (std::size_t c = 0; c < numeric_columns; ++c) {
        append_number(out, row[c]);
        out += ',';
      }
      out += to_string(status_[r]);
      out += '\n';
    }
    return out;
  }

  /// Writes csv() to `path` atomically (FileWriteError on failure; the old file is then intact).
  void write_csv(const std::string& path) const { write_file_atomically(path, csv()); }

 private:
  std::vector<double> values_;
  std::vector<PlantStatus> status_;
  std::size_t capacity_ = 0;
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace conga::sim
