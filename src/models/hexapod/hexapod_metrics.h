// Metrics of a drop test, measured at every update: first touchdown time,
// peak total and per-leg vertical ground force, lowest and final height, sag
// below the drop-free stance, settling time (height within ±tolerance of its
// final value), final roll and pitch, roll decay (largest |roll| in the last
// quarter of the run over the largest after the first touchdown), contact
// changes and energy dissipated; per leg: peak vertical force, touchdowns.
// Its warnings: a foot chattering (kChatterChanges contact changes within
// kChatterWindow), and the robot without a foot on the ground after its
// first touchdown; the parts add theirs.
// The joint drive adds its own (part_metrics.h: the springs' stored energy
// in the energy balance; the servos' currents, voltages, clip, overflows and
// tracking as further run metrics), and so does the commander (a gait's
// walking metrics: gait_metrics.h).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "models/hexapod/commander.h"
#include "models/hexapod/hexapod_params.h"
#include "models/hexapod/joint_drive.h"
#include "models/hexapod/leg_dynamics.h"
#include "models/hexapod/part_metrics.h"
#include "sim/hybrid_model.h"
#include "sim/metrics.h"

namespace aquasim::hexapod {

class HexapodMetrics final : public sim::MetricsObserver {
 public:
  static constexpr int kChatterChanges = 5;
  static constexpr double kChatterWindow = 0.1;  // [s]

  // What declaring the drop test's own metrics got: their slots, and the
  // signals they read.
  struct Declared {
    sim::MetricSlot first_touchdown_time, peak_vertical_force, lowest_height, final_height, sag,
        settling_time, final_roll, final_pitch, roll_decay_ratio, contact_changes,
        energy_dissipated, energy_rise;
    sim::MetricSlot leg_peak_vertical_force, leg_touchdowns, leg_final_contact;
    int height = -1, roll = -1, pitch = -1;
    std::array<int, 3> velocity{}, rates{};
    std::array<int, kLegs> contact{}, force_z{};
    // The joints' rates (the drive's `legN_rateJ`, where it records them:
    // the legs' kinetic energy), joint 3·leg + j; empty without them.
    std::vector<int> joint_rates;
  };
  // The drop test's columns (the run's and the legs' table), the first of
  // the layout, and the signals they read, resolved in `channels`.
  static Declared Declare(const std::vector<sim::Channel>& channels, sim::MetricsLayout& layout);

  // One run's: `layout` the whole model's, `declared` the drop test's part
  // of it, `drive_declared` and `commander_declared` the parts'
  // (JointDrive::DeclareMetrics, CommanderDeclarations); `stance_height`
  // is the height of the drop-free stance.
  HexapodMetrics(const sim::MetricsLayout& layout, const Declared& declared,
                 const sim::PartState& drive_declared, const sim::PartState& commander_declared,
                 const HexapodParams& params, const JointDrive& drive, const Commander& commander,
                 const LegDynamics& legs, double stance_height, double height_tolerance);
  void OnTick(double t, const double* outputs, const sim::Event* events,
              std::size_t event_count) override;
  sim::RunMetrics Finish() override;

 private:
  double Energy(const double* y) const;
  // A contact change of leg n at t, for the chatter warning.
  void CountChange(int leg, double t);
  std::vector<std::string> Warnings() const;

  const sim::MetricsLayout& layout_;
  Declared at_;  // its slots and signals
  const LegDynamics& legs_;

  HexapodParams params_;
  double stance_height_;
  double tolerance_;
  double first_touchdown_ = -1.0;
  double peak_force_ = 0.0;
  double lowest_height_ = 1e300;
  int contact_changes_ = 0;
  double initial_energy_ = 0.0;
  double last_energy_ = 0.0;
  double lowest_energy_since_touchdown_ = 0.0;
  double energy_rise_ = -1.0;  // < 0: no touchdown yet
  bool first_ = true;
  std::vector<double> times_, heights_, rolls_;  // per update, for the final-value metrics
  double final_pitch_ = 0.0;
  std::vector<double> leg_peak_;
  std::vector<int> leg_touchdowns_;
  std::vector<double> leg_contact_;
  // Each leg's last contact changes' times (a ring of kChatterChanges − 1:
  // a change and the four before it), the moments one chattered, and the
  // time without support after landing.
  std::array<std::array<double, kChatterChanges - 1>, kLegs> change_times_{};
  std::array<int, kLegs> changes_{};
  int chatter_moments_ = 0, chatter_leg_ = 0;
  double chatter_time_ = 0.0;
  double last_t_ = 0.0, unsupported_time_ = 0.0;
  std::unique_ptr<PartMetrics> drive_, commander_;
};

}  // namespace aquasim::hexapod
