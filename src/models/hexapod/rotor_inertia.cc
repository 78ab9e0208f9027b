// The rotors' reflected inertia (see rotor_inertia.h).
#include "models/hexapod/rotor_inertia.h"

#include <Eigen/Dense>

namespace aquasim::hexapod {

using Eigen::Vector3d;

RotorInertia::RotorInertia(const Vector3d& inertia, const RigidBody& body) : inertia_(inertia) {
  body_mass_ << Vector3d::Constant(body.mass()), body.inertia();
}

std::vector<integrators::StateComponent> RotorInertia::StateComponents() {
  using integrators::StateQuantity;
  std::vector<integrators::StateComponent> state;
  for (const auto& [what, quantity] : {std::pair{"rotor_rate", StateQuantity::kAngularSpeed},
                                       std::pair{"rotor_angle", StateQuantity::kAngle}}) {
    for (int n = 1; n <= kLegs; ++n) {
      for (int j = 1; j <= 3; ++j) {
        state.push_back({"leg" + std::to_string(n) + "_" + what + std::to_string(j), quantity});
      }
    }
  }
  return state;
}

PinnedMotion RotorInertia::Motion(const LegGeometry& leg, const PinnedLeg& pinned,
                                  const Eigen::VectorXd& x) {
  const Vector3d& r = pinned.foot_body;
  const Vector3d v = x.segment<3>(RigidBody::kVelocity), w = x.segment<3>(RigidBody::kRates);
  PinnedMotion m;
  // θ̇ = J⁻¹·(−v + r×ω).
  m.map.leftCols<3>() = -pinned.jacobian_inverse;
  Eigen::Matrix3d skew;
  skew << 0.0, -r[2], r[1], r[2], 0.0, -r[0], -r[1], r[0], 0.0;
  m.map.rightCols<3>().noalias() = pinned.jacobian_inverse * skew;
  // J·θ̇ = −v − ω×r differentiated: J·θ̈ = −v̇ − ω̇×r − ω×ṙ − J̇·θ̇, ṙ = −v − ω×r;
  // the −v̇ − ω̇×r part is A·ν̇.
  const Vector3d r_rate = -v - w.cross(r);
  m.bias = pinned.jacobian_inverse *
           (-w.cross(r_rate) - FootAccelerationBias(leg, pinned.theta, pinned.rates));
  return m;
}

Matrix6d RotorInertia::AddedMass(const std::vector<const PinnedMotion*>& motions) const {
  Matrix6d added = Matrix6d::Zero();
  for (const PinnedMotion* m : motions) {
    added.noalias() += m->map.transpose() * inertia_.asDiagonal() * m->map;
  }
  return added;
}

Vector6d RotorInertia::Couple(const RigidBody& body, const Eigen::VectorXd& x,
                              const std::array<PinnedLeg*, kLegs>& pinned,
                              const std::array<PinnedMotion, kLegs>& motions,
                              std::array<Vector3d, kLegs>& acceleration, Vector3d& force,
                              Vector3d& moment, Matrix6d* mass) const {
  // The motors' wrench and the accelerations it alone gives, a₀.
  force.setZero();
  moment.setZero();
  Matrix6d system = body_mass_.asDiagonal();
  Vector6d rhs = Vector6d::Zero();
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (pinned[n] == nullptr) continue;
    force += pinned[n]->force_body;
    moment += pinned[n]->foot_body.cross(pinned[n]->force_body);
    const Eigen::Matrix<double, 6, 3> weighted = motions[n].map.transpose() * inertia_.asDiagonal();
    system.noalias() += weighted * motions[n].map;
    rhs.noalias() -= weighted * motions[n].bias;
  }
  Vector3d angular;
  const Vector3d linear = body.Acceleration(x, force, moment, angular);
  Vector6d a0;
  a0 << linear, angular;
  rhs += body_mass_.cwiseProduct(a0);
  // (M + Σ AᵀIA)·ν̇ = M·a₀ − Σ AᵀIb: symmetric positive definite.
  const Vector6d nu_rate = system.llt().solve(rhs);
  if (mass != nullptr) *mass = system;
  // Each leg's torques less the rotors' inertial torques, and the sums.
  force.setZero();
  moment.setZero();
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (pinned[n] == nullptr) continue;
    acceleration[n] = motions[n].map * nu_rate + motions[n].bias;
    ApplyTorques(pinned[n]->torque - inertia_.cwiseProduct(acceleration[n]), *pinned[n]);
    force += pinned[n]->force_body;
    moment += pinned[n]->foot_body.cross(pinned[n]->force_body);
  }
  return nu_rate;
}

double RotorInertia::Impact(Eigen::VectorXd& x, const std::array<const PinnedLeg*, kLegs>& pinned,
                            const std::array<PinnedMotion, kLegs>& motions,
                            const std::array<bool, kLegs>& touching) const {
  const Vector6d before = x.segment<6>(RigidBody::kVelocity);
  // Generalised momentum on the pinned motions, and the effective mass.
  Matrix6d mass = body_mass_.asDiagonal();
  Vector6d momentum = body_mass_.cwiseProduct(before);
  double energy_before = 0.5 * before.dot(momentum);
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (pinned[n] == nullptr) continue;
    const Vector3d rates = touching[n] ? Rates(x, static_cast<int>(n)) : motions[n].map * before;
    const Eigen::Matrix<double, 6, 3> weighted = motions[n].map.transpose() * inertia_.asDiagonal();
    mass.noalias() += weighted * motions[n].map;
    momentum.noalias() += weighted * rates;
    energy_before += KineticEnergy(rates);
  }
  const Vector6d after = mass.llt().solve(momentum);
  x.segment<6>(RigidBody::kVelocity) = after;
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (pinned[n] == nullptr) continue;
    SetRotors(x, static_cast<int>(n), pinned[n]->theta, motions[n].map * after);
  }
  return energy_before - 0.5 * after.dot(mass * after);
}

}  // namespace aquasim::hexapod
