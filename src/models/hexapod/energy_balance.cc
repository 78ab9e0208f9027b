// The servo joints' energy balance (see energy_balance.h).
#include "models/hexapod/energy_balance.h"

#include <algorithm>
#include <cmath>

#include "common/text_format.h"
#include "models/hexapod/hexapod_signals.h"

namespace aquasim::hexapod {

EnergyBalance::Declared EnergyBalance::Declare(const std::vector<sim::Channel>& channels,
                                               sim::MetricsLayout& layout, bool rotors,
                                               const std::string& window) {
  Declared d;
  d.rotors = rotors;
  d.electrical =
      layout.AddRun({"electrical_energy", "J",
                     "energy the 18 drivers delivered " + window + ", integral of sum V_s*I_a"});
  d.copper = layout.AddRun({"copper_loss", "J", "integral of sum I_a^2 R_a " + window});
  d.brush = layout.AddRun({"brush_loss", "J", "integral of sum (V_s - V_a) I_a " + window});
  d.friction =
      layout.AddRun({"friction_loss", "J", "motor friction's share, integral of sum friction*w_h"});
  d.work = layout.AddRun(
      {"joint_work", "J", "the joints' work on the body, integral of sum torque*rate"});
  d.emf_difference =
      layout.AddRun({"emf_constant_difference", "J",
                     "integral of sum (K_b - K_t) w_h I_a: the spec sheet's back-EMF and torque "
                     "constants differ"});
  if (rotors) {
    d.rotor_work = layout.AddRun(
        {"rotor_work", "J",
         "the motors' work on the rotors, integral of sum I*theta_ddot*rate " + window});
  }
  d.residual = layout.AddRun(
      {"energy_residual", "J",
       "electrical energy less the lines it went to " + window +
           " (rounding, unless the drivers are sampled less often than the updates)"});
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    for (int j = 0; j < 3; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const std::string joint = std::to_string(j + 1);
      const auto read = [&](const char* what) {
        return sim::ReadSignal(channels, layout, LegSignalName(n, what + joint),
                               "the servos' energy balance");
      };
      d.current[leg][k] = read("current");
      d.voltage[leg][k] = read("voltage");
      d.torque[leg][k] = read("torque");
      d.rate[leg][k] = read("rate");
      if (rotors) d.inertial[leg][k] = read("inertial_torque");
    }
  }
  return d;
}

EnergyBalance::EnergyBalance(const Declared& declared, const ServoDriveParams& joints)
    : at_(declared), joints_(joints) {}

void EnergyBalance::Add(const double* y, double dt) {
  for (std::size_t n = 0; n < kLegs; ++n) {
    for (std::size_t j = 0; j < 3; ++j) {
      const double current = y[at_.current[n][j]];
      const double voltage = y[at_.voltage[n][j]];
      const double rate = y[at_.rate[n][j]];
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
      work_ += y[at_.torque[n][j]] * rate * dt;
      emf_difference_ += (m.BackEmf() - m.torque_constant) * speed * current * dt;
      if (at_.rotors) rotor_work_ += y[at_.inertial[n][j]] * rate * dt;
      electrical_ += voltage * current * dt;
    }
  }
}

double EnergyBalance::Residual() const {
  return electrical_ - (copper_ + brush_ + friction_ + work_ + emf_difference_ +
                        (at_.rotors ? rotor_work_ : 0.0));
}

void EnergyBalance::WriteLines(std::vector<double>& run) const {
  const sim::SlotWriter row(run);
  row[at_.electrical] = electrical_;
  row[at_.copper] = copper_;
  row[at_.brush] = brush_;
  row[at_.friction] = friction_;
  row[at_.work] = work_;
  row[at_.emf_difference] = emf_difference_;
  if (at_.rotors) row[at_.rotor_work] = rotor_work_;
  row[at_.residual] = Residual();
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
