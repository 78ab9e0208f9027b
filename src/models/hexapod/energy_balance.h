// The servo joints' energy balance (docs/model.md "Hexapod, the servos'
// energy"), measured over a window of updates from the outputs: the
// electrical energy the 18 drivers delivered, E = ∫ Σ V_s·I_a dt, and the
// lines it went to —
//   copper ∫ I_a²·R_a, brushes ∫ (V_s − V_a)·I_a (V_a = R_a·I_a + K_b·ω_h),
//   friction ∫ (Fv·ω_h + Fc·sat(ω_h/ω_ε))·ω_h, the spec sheet's K_b ≠ K_t
//   ∫ (K_b − K_t)·ω_h·I_a, the joints' work on the body ∫ τ·θ̇ and, with
//   rotor inertia, on the rotors ∫ I·θ̈·θ̇ (ω_h = bevel·θ̇, the harmonic
//   gear's output) —
// each sampled at the updates (the value at an update for the interval
// before it). Per joint and update the lines add up to V_s·I_a exactly when
// the joint's torque on the body plus its rotor's I·θ̈ is the motor's
// bevel·(K_t·I_a − friction) at the recorded rate, which every part of the
// model keeps (a free leg's massless joints carry nothing: its motor's
// torque goes to its friction, or to its rotor) and the drivers sample at
// every update; `energy_residual`, E less the lines, says whether it held.
// The rotors' line is the motors' work on the rotors; their kinetic energy
// also changes in the touchdowns' plastic impacts (impact_energy), which no
// motor does.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/servo_params.h"
#include "sim/metrics.h"
#include "sim/signal_layout.h"

namespace aquasim::hexapod {

class EnergyBalance {
 public:
  // What declaring it got: the columns E, the lines, the residual, and the
  // signals it reads.
  struct Declared {
    sim::MetricSlot electrical, copper, brush, friction, work, emf_difference, rotor_work, residual;
    bool rotors = false;
    std::array<std::array<int, 3>, kLegs> current{}, voltage{}, torque{}, rate{}, inertial{};
  };
  // Its columns (E, the lines, then the residual; `window` says over which
  // time, "in the walk") and the signals it reads, resolved in `channels`.
  static Declared Declare(const std::vector<sim::Channel>& channels, sim::MetricsLayout& layout,
                          bool rotors, const std::string& window);
  EnergyBalance(const Declared& declared, const ServoDriveParams& joints);
  // The update's outputs y, for the interval dt before it.
  void Add(const double* y, double dt);
  // E, the lines and the residual into their slots.
  void WriteLines(std::vector<double>& run) const;
  double electrical_energy() const { return electrical_; }
  // E less the lines [J], and a warning when it exceeds 1e-6 of |E| (or
  // 1e-9 J): the balance did not close.
  double Residual() const;
  void AppendWarnings(std::vector<std::string>& warnings, const std::string& window) const;

 private:
  Declared at_;
  const ServoDriveParams& joints_;
  double electrical_ = 0.0;
  double copper_ = 0.0, brush_ = 0.0, friction_ = 0.0, work_ = 0.0, emf_difference_ = 0.0;
  double rotor_work_ = 0.0;
};

}  // namespace aquasim::hexapod
