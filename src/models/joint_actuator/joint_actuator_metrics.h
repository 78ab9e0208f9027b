// Metrics of a joint-actuator run, measured at every controller tick:
// per move — overshoot (rev and % of the move), settling time into a band of
// ±settling_band·|move| around the target, completion time (the thesis's
// criterion, |count| < 0.05 rad and |ω_m| < 10 rad/s), error sign changes;
// per run — time to finish the sequence, peak |V_s|, fraction of ticks the
// driver is clipped, peak |I_a|, RMS position error; open loop — final
// motor speed and the times to 63 % and 95 % of it.
#pragma once

#include <vector>

#include "models/joint_actuator/joint_mechanics.h"
#include "sim/metrics.h"

namespace aquasim::joint_actuator {

class JointActuatorMetrics final : public sim::MetricsObserver {
 public:
  // `moves` in joint rad (empty for speed and open-loop commands); the
  // signals it reads are found by name in `channels`.
  JointActuatorMetrics(const std::vector<sim::Channel>& channels, std::vector<double> moves,
                       bool open_loop, double voltage_limit, double settling_band,
                       double control_period);

  // Its columns' slots, as declaring them returned them.
  struct Declared {
    sim::MetricSlot sequence_time, peak_source_voltage, clipped_fraction, peak_current, rms_error,
        final_motor_speed, time_to_63_percent, time_to_95_percent;
    sim::MetricSlot size, start_time, completion_time, overshoot, overshoot_percent, settling_time,
        error_sign_changes;
  };
  // The layout (the same for every run: a constant, made once) and its
  // slots.
  struct DeclaredLayout {
    sim::MetricsLayout layout;
    Declared slots;
  };
  static const DeclaredLayout& Layout();

  void OnTick(double t, const double* outputs, const sim::Event* events,
              std::size_t event_count) override;
  sim::RunMetrics Finish() override;

 private:
  struct Move {
    double size = 0.0;           // Δ [rad]
    double target = 0.0;         // joint position to reach [rad]
    double start = 0.0;          // [s]
    double completion = -1.0;    // duration to completion [s], -1 if not
    double overshoot = 0.0;      // [rad]
    double last_outside = -1.0;  // last tick outside the band [s]
    bool outside_at_end = true;
    int sign_changes = 0;
    int last_sign = 0;
  };
  void StartMove(std::size_t index, double t);

  // Where the signals it reads are in the outputs.
  // Where the signals the metrics read are in the outputs (by name).
  static constexpr int kJointPosition = detail::kAt<"joint_position">;
  static constexpr int kMotorSpeed = detail::kAt<"motor_speed">;
  static constexpr int kError = detail::kAt<"position_error">;
  static constexpr int kSource = detail::kAt<"source_voltage">;
  static constexpr int kDemand = detail::kAt<"driver_demand">;
  static constexpr int kCurrent = detail::kAt<"armature_current">;
  std::vector<double> move_sizes_;
  bool open_loop_;
  double voltage_limit_;
  double settling_band_;
  double period_;
  std::vector<Move> moves_;  // moves started so far
  double target_ = 0.0;
  // Run-level accumulators.
  long long ticks_ = 0;
  long long clipped_ticks_ = 0;
  double peak_voltage_ = 0.0;
  double peak_current_ = 0.0;
  double error_squares_ = 0.0;
  double sequence_time_ = -1.0;
  double last_time_ = 0.0;
  // Open loop: |ω_m| history, decimated by doubling stride to bound memory.
  std::vector<double> speed_history_;
  long long stride_ = 1;
  double final_speed_ = 0.0;
};

}  // namespace aquasim::joint_actuator
