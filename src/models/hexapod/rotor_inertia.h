// The rotors' reflected inertia in the hexapod: Chapter VII.B's "added
// mass" (docs/model.md "Rotor inertia"). Each joint's rotor, seen at the
// joint through the gears, has inertia I_j (n² times the motor's). The
// massless legs pass it to the body:
//   - a pinned leg's joint rates follow the body, θ̇ = A·ν with
//     A = J⁻¹·[−I, [r]×] (eq 5.22) and ν = (v, ω); its joint accelerations
//     θ̈ = A·ν̇ + b, b = J⁻¹·(−ω×ṙ − J̇·θ̇) with ṙ = −v − ω×r. The rotors'
//     inertial torques I·θ̈ are taken from the motors' torques before they
//     reach the leg, which gives the body's equations
//       (M + Σ Aᵀ I A)·ν̇ = M·a₀ − Σ Aᵀ I b,
//     a₀ the accelerations under the motors' torques alone: the added-mass
//     matrix Σ AᵀIA (symmetric positive semi-definite) and the velocity
//     ("equilibrium torque") term Σ AᵀIb;
//   - a free leg's joints are the rotors' states, I·θ̈ = τ_motor(θ̇) (no load
//     on a massless leg);
//   - a touchdown is a plastic impact: the body's velocity and the rotors'
//     rates jump to the pinned motion keeping the generalised momentum,
//       (M + Σ_pinned AᵀIA)·ν⁺ = M·ν⁻ + Σ_pinned Aᵀ I θ̇⁻,
//     and the kinetic energy lost is recorded.
// Left out: the rotors' own mass and their inertia about the other axes
// (1/n² of the reflected one) and gyroscopic terms of the body's rotation
// on the spinning rotors.
// State: after the body's 18, the 18 joints' rotor rates [rad/s], then the
// rotor angles [rad], joint 3·leg + j (the rates next to the body's
// velocities, for the semi-implicit step).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "integrators/continuous_system.h"
#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/pinned_leg.h"
#include "models/hexapod/rigid_body.h"

namespace aquasim::hexapod {

// A pinned leg's joint motion in terms of the body's: θ̇ = A·ν, θ̈ = A·ν̇ + b.
struct PinnedMotion {
  Eigen::Matrix<double, 3, 6> map;  // A
  Eigen::Vector3d bias;             // b [rad/s²]
};

class RotorInertia {
 public:
  static constexpr int kRates = RigidBody::kStateSize;  // 18
  static constexpr int kAngles = kRates + kJoints;      // 36
  static constexpr int kStateSize = kAngles + kJoints;  // 54

  // `inertia`: I_j at the joints of types shoulder, knee1, knee2 [kg·m²].
  RotorInertia(const Eigen::Vector3d& inertia, const RigidBody& body);

  const Eigen::Vector3d& inertia() const { return inertia_; }
  // The rotor states of leg n in x.
  static Eigen::Vector3d Rates(const Eigen::VectorXd& x, int leg) {
    return x.segment<3>(kRates + 3 * leg);
  }
  static Eigen::Vector3d Angles(const Eigen::VectorXd& x, int leg) {
    return x.segment<3>(kAngles + 3 * leg);
  }
  static void SetRotors(Eigen::VectorXd& x, int leg, const Eigen::Vector3d& angles,
                        const Eigen::Vector3d& rates) {
    x.segment<3>(kAngles + 3 * leg) = angles;
    x.segment<3>(kRates + 3 * leg) = rates;
  }
  // The rotors' 36 states' names and quantities (after the body's).
  static std::vector<integrators::StateComponent> StateComponents();

  // The body's mass matrix diag(m, m, m, Ixx, Iyy, Izz).
  Vector6d BodyMass() const { return body_mass_; }
  // A pinned leg's A and b with the body at x (omega_cross_r kinematics).
  static PinnedMotion Motion(const LegGeometry& leg, const PinnedLeg& pinned,
                             const Eigen::VectorXd& x);
  // Σ AᵀIA over the legs given.
  Matrix6d AddedMass(const std::vector<const PinnedMotion*>& motions) const;

  // The body's accelerations ν̇ with the pinned legs' rotors (pinned[n]
  // non-null for a pinned leg, its torques the motors'): each such leg's
  // torques become the motors' less the rotors' I·θ̈, its forces follow
  // (ApplyTorques), and its θ̈ goes to `acceleration[n]`. `force`,
  // `moment` (body frame) come back as the sums over the legs, with which
  // the rigid body alone has these accelerations. `mass` (if given): the
  // body's mass matrix plus the added mass.
  Vector6d Couple(const RigidBody& body, const Eigen::VectorXd& x,
                  const std::array<PinnedLeg*, kLegs>& pinned,
                  const std::array<PinnedMotion, kLegs>& motions,
                  std::array<Eigen::Vector3d, kLegs>& acceleration, Eigen::Vector3d& force,
                  Eigen::Vector3d& moment, Matrix6d* mass = nullptr) const;

  // The plastic impact of the legs in `touching` (newly pinned; their
  // rotor rates in x) with those in `pinned` (pinned before and after,
  // motions at x): the body's velocities in x jump, every pinned rotor's
  // rates become A·ν⁺ and its angles the pinned leg's. Returns the kinetic
  // energy absorbed [J] (≥ 0).
  double Impact(Eigen::VectorXd& x, const std::array<const PinnedLeg*, kLegs>& pinned,
                const std::array<PinnedMotion, kLegs>& motions,
                const std::array<bool, kLegs>& touching) const;

  // The rotors' kinetic energy [J] of joint rates `rates` of leg n.
  double KineticEnergy(const Eigen::Vector3d& rates) const {
    return 0.5 * (inertia_.array() * rates.array().square()).sum();
  }

 private:
  Eigen::Vector3d inertia_;
  Vector6d body_mass_;
};

}  // namespace aquasim::hexapod
