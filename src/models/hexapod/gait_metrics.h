// The walking metrics, a gait's part of the hexapod's metrics (docs/model.md
// "Hexapod, walking metrics"), measured at every update from the outputs:
// - the walk (from the gait's start time to the end): horizontal distance
//   the body centre travelled (its path, from positions every eighth of a
//   cycle) against the plan's, heading and lateral drift
//   of the final pose against the plan's, the static stability margin's
//   minimum and the time it was negative;
// - the steady state (from one cycle after the ramp to the end): mean speed
//   against the command, peak-to-peak heave (the body's height less the
//   plan's, which follows the ground), roll and pitch; each leg's
//   realised duty factor (the fraction of the time its foot was pinned,
//   over the steady state's whole cycles);
// - the drives over the walk: peak and RMS armature current and driver
//   voltage per joint type, and the cost of transport E / (m·g·d) of the
//   electrical energy the drivers delivered, E = ∫ Σ V_s·I_a dt (E itself,
//   where it went and what is left over are the drive's metrics, over the
//   walk: energy_balance.h);
// - lift-offs, and touchdowns off the plan (early, late), per leg and in all.
// A metric whose window is empty is NaN.
#pragma once

#include <array>
#include <vector>

#include "models/hexapod/gait_commander.h"
#include "models/hexapod/part_metrics.h"

namespace aquasim::hexapod {

class GaitMetrics final : public PartMetrics {
 public:
  // What declaring the walking metrics got: their slots, and the signals
  // they read.
  struct Declared {
    sim::MetricSlot walk_distance, planned_distance, mean_speed, commanded_speed, speed_error,
        heading_drift, lateral_drift, heave_pp, roll_pp, pitch_pp, min_stability_margin,
        negative_margin_time, cost_of_transport, lift_offs, unsupported_time, early_touchdowns,
        late_touchdowns;
    // Per joint type: peak and RMS current, peak and RMS voltage.
    std::array<std::array<sim::MetricSlot, 4>, 3> loads{};
    // Per leg (the item table).
    sim::MetricSlot duty_factor, leg_lift_offs, leg_early_touchdowns, leg_late_touchdowns;
    int body_x = -1, body_y = -1, yaw = -1, height = -1, roll = -1, pitch = -1, margin = -1;
    std::array<int, kLegs> contact{};
    std::array<std::array<int, 3>, kLegs> current{}, voltage{};
  };
  static Declared Declare(const std::vector<sim::Channel>& channels, sim::MetricsLayout& layout);

  GaitMetrics(const Declared& declared, const GaitPlan& plan, const GaitCommand& command);
  void OnTick(double t, const double* y, const sim::Event* events,
              std::size_t event_count) override;
  void WriteRunMetrics(std::vector<double>& run) const override;
  void WriteLegMetrics(int leg, std::vector<double>& row) const override;
  // Statically unstable moments.
  void AppendWarnings(std::vector<std::string>& warnings) const override;

 private:
  struct Range {
    double low = 1e300, high = -1e300;
    void Add(double v) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
    double Spread() const;
  };
  // A path's length, from positions taken every `interval` (so the
  // servos' fast small motions do not count as travel).
  struct PathMeter {
    double interval = 0.0;
    bool started = false;
    double first_t = 0.0, last_t = 0.0, length = 0.0;
    Eigen::Vector2d last{0.0, 0.0};
    void Add(double t, const Eigen::Vector2d& position);
    double Duration() const { return last_t - first_t; }
  };
  struct JointTypeLoad {
    double peak_current = 0.0, current_squares = 0.0;
    double peak_voltage = 0.0, voltage_squares = 0.0;
  };
  static void DeclareLoads(Declared& d, sim::MetricsLayout& layout, const char* no_walk);
  static void DeclareSignalsRead(Declared& d, const std::vector<sim::Channel>& channels,
                                 sim::MetricsLayout& layout);
  void CountEvents(const sim::Event* events, std::size_t event_count);
  void AddDrives(const double* y, double dt);

  Declared at_;  // its slots and signals
  const GaitPlan& plan_;
  GaitCommand command_;
  double walk_start_, steady_start_;
  // What it has measured.
  bool started_ = false;
  double last_t_ = 0.0, walk_time_ = 0.0, steady_time_ = 0.0;
  PathMeter walk_path_, steady_path_;
  Eigen::Vector2d last_position_{0.0, 0.0};
  double last_yaw_ = 0.0, unwrapped_yaw_ = 0.0, start_yaw_ = 0.0;
  Range heave_, roll_range_, pitch_range_;
  double min_margin_ = 1e300, min_finite_margin_ = 1e300, negative_margin_time_ = 0.0;
  double unsupported_time_ = 0.0;
  std::array<JointTypeLoad, 3> loads_{};
  double electrical_ = 0.0;  // ∫ Σ V_s·I_a dt [J]
  // Per whole cycle of the steady state: its length and each foot's time
  // pinned (the duty factor over whole cycles only).
  std::vector<double> cycle_time_;
  std::vector<std::array<double, kLegs>> cycle_pinned_;
  std::array<int, kLegs> liftoffs_{}, early_{}, late_{};
};

}  // namespace aquasim::hexapod
