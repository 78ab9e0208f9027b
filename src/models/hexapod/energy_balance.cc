// The servo joints' energy balance (see energy_balance.h).
#include "models/hexapod/energy_balance.h"

#include <algorithm>
#include <cmath>

#include "common/text_format.h"
#include "models/hexapod/hexapod_signals.h"

namespace aquasim::hexapod {

void EnergyBalance::Declare(sim::MetricsLayout& layout, bool rotors, const std::string& window) {
  auto& run = layout.run;
  run.push_back({"copper_loss", "J", "integral of sum I_a^2 R_a " + window});
  run.push_back({"brush_loss", "J", "integral of sum (V_s - V_a) I_a " + window});
  run.push_back({"friction_loss", "J", "motor friction's share, integral of sum friction*w_h"});
  run.push_back({"joint_work", "J", "the joints' work on the body, integral of sum torque*rate"});
  run.push_back({"emf_constant_difference", "J",
                 "integral of sum (K_b - K_t) w_h I_a: the spec sheet's back-EMF and torque "
                 "constants differ"});
  if (rotors) {
    run.push_back({"rotor_work", "J",
                   "the motors' work on the rotors, integral of sum I*theta_ddot*rate " + window});
  }
  run.push_back({"energy_residual", "J",
                 "electrical energy less the lines it went to " + window +
                     " (rounding, unless the drivers are sampled less often than the updates)"});
  for (int n = 0; n < kLegs; ++n) {
    for (int j = 1; j <= 3; ++j) {
      for (const char* what : {"current", "voltage", "torque", "rate"}) {
        layout.signals.push_back(LegSignalName(n, what + std::to_string(j)));
      }
      if (rotors) layout.signals.push_back(LegSignalName(n, "inertial_torque" + std::to_string(j)));
    }
  }
}

EnergyBalance::EnergyBalance(const std::vector<sim::Channel>& channels,
                             const ServoDriveParams& joints, const char* user)
    : joints_(joints), rotors_(joints.rotor_inertia.has_value()) {
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    for (int j = 0; j < 3; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const std::string joint = std::to_string(j + 1);
      const auto find = [&](const char* what) {
        return sim::RequireSignal(channels, LegSignalName(n, what + joint), user);
      };
      current_[leg][k] = find("current");
      voltage_[leg][k] = find("voltage");
      torque_[leg][k] = find("torque");
      rate_[leg][k] = find("rate");
      if (rotors_) inertial_[leg][k] = find("inertial_torque");
    }
  }
}

void EnergyBalance::Add(const double* y, double dt) {
  for (std::size_t n = 0; n < kLegs; ++n) {
    for (std::size_t j = 0; j < 3; ++j) {
      const double current = y[current_[n][j]];
      const double voltage = y[voltage_[n][j]];
      const double rate = y[rate_[n][j]];
      const ServoJointParams& p = joints_.Joint(static_cast<int>(j));
      const ServoMotorParams& m = p.motor;
      const double speed = p.bevel_ratio * rate;  // harmonic output [rad/s]
      // The armature's voltage from its circuit, V_a = R·I_a + K_b·ω (the
      // current is the one the circuit gave at this rate): the brushes took
      // the rest of V_s.
      const double applied = m.armature_resistance * current + m.BackEmf() * speed;
      const double friction =
          m.ViscousFriction() * speed +
          m.CoulombFriction() * std::clamp(speed / joints_.friction_smoothing, -1.0, 1.0);
      copper_ += current * current * m.armature_resistance * dt;
      brush_ += (voltage - applied) * current * dt;
      friction_ += friction * speed * dt;
      work_ += y[torque_[n][j]] * rate * dt;
      emf_difference_ += (m.BackEmf() - m.torque_constant) * speed * current * dt;
      if (rotors_) rotor_work_ += y[inertial_[n][j]] * rate * dt;
      electrical_ += voltage * current * dt;
    }
  }
}

double EnergyBalance::Residual() const {
  return electrical_ -
         (copper_ + brush_ + friction_ + work_ + emf_difference_ + (rotors_ ? rotor_work_ : 0.0));
}

void EnergyBalance::AppendLines(std::vector<double>& run) const {
  run.insert(run.end(), {copper_, brush_, friction_, work_, emf_difference_});
  if (rotors_) run.push_back(rotor_work_);
  run.push_back(Residual());
}

void EnergyBalance::AppendWarnings(std::vector<std::string>& warnings,
                                   const std::string& window) const {
  const double residual = Residual();
  if (std::abs(residual) <= 1e-6 * std::abs(electrical_) + 1e-9) return;
  warnings.push_back(FormatText("energy balance: %.4g J of the %.4g J the drivers delivered ",
                                residual, electrical_) +
                     window + " went to none of its lines");
}

}  // namespace aquasim::hexapod
