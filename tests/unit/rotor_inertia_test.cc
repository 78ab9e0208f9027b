// The hexapod with its rotors' reflected inertia (rotor_inertia.h) against
// independent truths: J̇·θ̇ and the pinned legs' joint rates and
// accelerations against finite differences of the leg's kinematics, the
// added-mass matrix symmetric positive semi-definite and equal to the
// Hessian of the rotors' kinetic energy taken by finite differences, the
// coupled wrench giving the bare body the coupled accelerations, Carnot's
// theorem for the touchdown impact, energy conserved with the motors
// unpowered (both integrators), a free joint's mechanical time constant
// J·R/(K_t·K_b), convergence to the inertialess robot as the inertia
// vanishes, and CVODE against Euler.
#include "models/hexapod/rotor_inertia.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "convergence.h"
#include "integrators/cvode_integrator.h"
#include "models/hexapod/hexapod.h"
#include "models/hexapod/rotation.h"
#include "models/joint_actuator/brush_drop.h"
#include "sim/simulator.h"

namespace aquasim::hexapod {
namespace {

LegGeometry Leg(int n) { return {n * units::kPi / 3.0, 0.375, 0.20, 0.52, 1.02}; }

// A body state in motion: tilted, moving and turning.
Eigen::VectorXd MovingBody() {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(RigidBody::kStateSize);
  x[2] = -0.78;
  RigidBody::SetAttitude(x, RotationZYX(0.3, -0.05, 0.08));
  x.segment<3>(RigidBody::kVelocity) << 0.2, -0.1, 0.4;
  x.segment<3>(RigidBody::kRates) << 0.3, -0.5, 0.7;
  return x;
}

// Leg n pinned where its stance foot is with the body at x.
PinnedLeg PinnedAt(const LegGeometry& leg, const Eigen::VectorXd& x, Eigen::Vector3d* pin) {
  const Eigen::Vector3d stance(0.0, 25.0 * units::kRadPerDeg, -115.0 * units::kRadPerDeg);
  *pin = FootInWorld(leg, stance, x);
  PinnedLeg pinned;
  std::string why;
  EXPECT_TRUE(PinnedKinematics(leg, *pin, x, true, pinned, &why)) << why;
  return pinned;
}

// The foot (body frame) after time s of the body moving with its body-frame
// velocities fixed: ṙ = −v − ω×r, integrated by RK4 in fine steps.
Eigen::Vector3d FootAfter(const Eigen::Vector3d& r0, const Eigen::VectorXd& x, double s) {
  const Eigen::Vector3d v = x.segment<3>(RigidBody::kVelocity), w = x.segment<3>(RigidBody::kRates);
  const auto f = [&](const Eigen::Vector3d& r) -> Eigen::Vector3d { return -v - w.cross(r); };
  Eigen::Vector3d r = r0;
  const int steps = 200;
  const double h = s / steps;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector3d k1 = f(r), k2 = f(r + 0.5 * h * k1), k3 = f(r + 0.5 * h * k2),
                          k4 = f(r + h * k3);
    r += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return r;
}

Eigen::Vector3d AnglesAt(const LegGeometry& leg, const Eigen::Vector3d& foot) {
  std::string why;
  const auto theta = InverseKinematics(leg, foot, &why);
  EXPECT_TRUE(theta) << why;
  return theta.value_or(Eigen::Vector3d::Zero());
}

TEST(RotorKinematics, FootAccelerationBiasIsTheForwardKinematicsSecondDerivative) {
  // d²/ds² FK(θ + s·θ̇) by central differences; h = 1e-4 rad: truncation
  // ~h²·|FK''''| ≈ 1e-8 m/s² at rates of 1 rad/s, rounding ~1e-16/h² = 1e-8.
  for (int n = 0; n < 6; ++n) {
    const LegGeometry leg = Leg(n);
    for (const Eigen::Vector3d& theta :
         {Eigen::Vector3d(0.1, 0.4, -2.0), Eigen::Vector3d(-0.5, -0.2, -1.0),
          Eigen::Vector3d(0.9, 1.2, -2.6)}) {
      const Eigen::Vector3d rates(0.7, -1.3, 2.1);
      const double h = 1e-4;
      const Eigen::Vector3d fd =
          (ForwardKinematics(leg, theta + h * rates) - 2.0 * ForwardKinematics(leg, theta) +
           ForwardKinematics(leg, theta - h * rates)) /
          (h * h);
      EXPECT_LT((FootAccelerationBias(leg, theta, rates) - fd).cwiseAbs().maxCoeff(), 1e-5);
    }
  }
}

TEST(RotorKinematics, PinnedJointRatesAndAccelerationsMatchTheKinematics) {
  // With the body's velocities fixed (ν̇ = 0), θ(s) from the inverse
  // kinematics of the moving foot: θ̇ = A·ν and θ̈ = b. Central differences
  // at s = 1e-4 s: truncation ~s²·|θ⁗| ≈ 1e-7, rounding 1e-16/s² ≈ 1e-8.
  const Eigen::VectorXd x = MovingBody();
  Eigen::Matrix<double, 6, 1> nu = x.segment<6>(RigidBody::kVelocity);
  for (int n = 0; n < 6; ++n) {
    const LegGeometry leg = Leg(n);
    Eigen::Vector3d pin;
    const PinnedLeg pinned = PinnedAt(leg, x, &pin);
    const PinnedMotion motion = RotorInertia::Motion(leg, pinned, x);
    const double s = 1e-4;
    const Eigen::Vector3d ahead = AnglesAt(leg, FootAfter(pinned.foot_body, x, s));
    const Eigen::Vector3d behind = AnglesAt(leg, FootAfter(pinned.foot_body, x, -s));
    const Eigen::Vector3d rates = (ahead - behind) / (2.0 * s);
    const Eigen::Vector3d accelerations = (ahead - 2.0 * pinned.theta + behind) / (s * s);
    EXPECT_LT((motion.map * nu - rates).cwiseAbs().maxCoeff(), 1e-7) << "leg " << n + 1;
    EXPECT_LT((pinned.rates - rates).cwiseAbs().maxCoeff(), 1e-7) << "leg " << n + 1;
    EXPECT_LT((motion.bias - accelerations).cwiseAbs().maxCoeff(), 1e-5) << "leg " << n + 1;
  }
}

TEST(AddedMass, IsSymmetricPositiveSemidefiniteAndTheRotorEnergysHessian) {
  const Eigen::VectorXd x = MovingBody();
  const Eigen::Vector3d inertia(5.3, 148.5, 66.0);
  HexapodParams params;
  const RigidBody body(params);
  const RotorInertia rotors(inertia, body);
  std::array<PinnedLeg, kLegs> legs;
  std::array<PinnedMotion, kLegs> motions;
  std::vector<const PinnedMotion*> all;
  for (int n = 0; n < kLegs; ++n) {
    Eigen::Vector3d pin;
    legs[static_cast<std::size_t>(n)] = PinnedAt(Leg(n), x, &pin);
    motions[static_cast<std::size_t>(n)] =
        RotorInertia::Motion(Leg(n), legs[static_cast<std::size_t>(n)], x);
    all.push_back(&motions[static_cast<std::size_t>(n)]);
  }
  const Matrix6d added = rotors.AddedMass(all);
  EXPECT_LT((added - added.transpose()).cwiseAbs().maxCoeff(), 1e-9 * added.norm());
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(added);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-9 * added.norm());
  // The rotors' kinetic energy T(ν) = ½ Σ I·θ̇², with θ̇ by central
  // differences of the inverse kinematics along each body motion, and its
  // Hessian by the polarisation of T: M_a = ∂²T/∂ν². Errors ~1e-7 relative
  // (the rates' differences), so 1e-5 of the matrix's norm.
  const auto rotor_energy = [&](const Vector6d& velocity) {
    Eigen::VectorXd moving = x;
    moving.segment<6>(RigidBody::kVelocity) = velocity;
    double energy = 0.0;
    for (int n = 0; n < kLegs; ++n) {
      const PinnedLeg& leg = legs[static_cast<std::size_t>(n)];
      const double s = 1e-5;
      const Eigen::Vector3d rates = (AnglesAt(Leg(n), FootAfter(leg.foot_body, moving, s)) -
                                     AnglesAt(Leg(n), FootAfter(leg.foot_body, moving, -s))) /
                                    (2.0 * s);
      energy += rotors.KineticEnergy(rates);
    }
    return energy;
  };
  Matrix6d hessian;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const Vector6d ei = Vector6d::Unit(i), ej = Vector6d::Unit(j);
      // T quadratic: T(ei + ej) − T(ei − ej) = 2·eiᵀ M_a ej.
      hessian(i, j) = 0.5 * (rotor_energy(ei + ej) - rotor_energy(ei - ej));
    }
  }
  EXPECT_LT((hessian - added).cwiseAbs().maxCoeff(), 1e-5 * added.norm());
}

TEST(AddedMass, CoupledLegForcesGiveTheBareBodyTheCoupledAccelerations) {
  // The legs' forces with the rotors' inertial torques taken out, on the
  // rigid body alone, give the accelerations of (M + M_a)·ν̇ = M·a₀ − ΣAᵀIb;
  // and each leg's torque is the motor's less I·(A·ν̇ + b).
  const Eigen::VectorXd x = MovingBody();
  HexapodParams params;
  const RigidBody body(params);
  const RotorInertia rotors(Eigen::Vector3d(5.3, 148.5, 66.0), body);
  std::array<PinnedLeg, kLegs> legs;
  std::array<PinnedLeg*, kLegs> pinned{};
  std::array<PinnedMotion, kLegs> motions;
  for (int n = 0; n < kLegs; n += 2) {  // legs 1, 3, 5
    const auto k = static_cast<std::size_t>(n);
    Eigen::Vector3d pin;
    legs[k] = PinnedAt(Leg(n), x, &pin);
    ApplyTorques(Eigen::Vector3d(30.0 * n - 50.0, -400.0, 250.0), legs[k]);
    motions[k] = RotorInertia::Motion(Leg(n), legs[k], x);
    pinned[k] = &legs[k];
  }
  const std::array<PinnedLeg, kLegs> motors = legs;
  std::array<Eigen::Vector3d, kLegs> acceleration;
  Eigen::Vector3d force, moment;
  const Vector6d nu_rate =
      rotors.Couple(body, x, pinned, motions, acceleration, force, moment, nullptr);
  Eigen::Vector3d angular;
  const Eigen::Vector3d linear = body.Acceleration(x, force, moment, angular);
  EXPECT_LT((linear - nu_rate.head<3>()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((angular - nu_rate.tail<3>()).cwiseAbs().maxCoeff(), 1e-9);
  for (std::size_t k = 0; k < kLegs; k += 2) {
    const Eigen::Vector3d theta_rate2 = motions[k].map * nu_rate + motions[k].bias;
    EXPECT_LT((acceleration[k] - theta_rate2).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((legs[k].torque - (motors[k].torque - rotors.inertia().cwiseProduct(theta_rate2)))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
  }
}

TEST(TouchdownImpact, KeepsMomentumOnThePinnedMotionsAndLosesCarnotsEnergy) {
  // Legs 1-5 pinned, leg 6 touching down with its rotors turning: after
  // the impact every pinned rotor turns with the body (θ̇ = A·ν⁺), and the
  // energy lost is the kinetic energy of the velocity jump (Carnot):
  // ½·(u⁻ − u⁺)ᵀ·𝕄·(u⁻ − u⁺) over the body and the rotors.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(RotorInertia::kStateSize);
  x.head<RigidBody::kStateSize>() = MovingBody();
  HexapodParams params;
  const RigidBody body(params);
  const RotorInertia rotors(Eigen::Vector3d(5.3, 148.5, 66.0), body);
  std::array<PinnedLeg, kLegs> legs;
  std::array<const PinnedLeg*, kLegs> pinned{};
  std::array<PinnedMotion, kLegs> motions;
  std::array<bool, kLegs> touching{};
  touching[5] = true;
  for (int n = 0; n < kLegs; ++n) {
    const auto k = static_cast<std::size_t>(n);
    Eigen::Vector3d pin;
    legs[k] = PinnedAt(Leg(n), x, &pin);
    motions[k] = RotorInertia::Motion(Leg(n), legs[k], x);
    pinned[k] = &legs[k];
  }
  const Eigen::Vector3d free_rates(0.4, -0.9, 1.5);
  RotorInertia::SetRotors(x, 5, legs[5].theta, free_rates);
  const Eigen::VectorXd before = x;
  const double absorbed = rotors.Impact(x, pinned, motions, touching);
  const Vector6d nu_before = before.segment<6>(RigidBody::kVelocity);
  const Vector6d nu_after = x.segment<6>(RigidBody::kVelocity);
  const Vector6d jump = nu_before - nu_after;
  double carnot = 0.5 * jump.dot(rotors.BodyMass().cwiseProduct(jump));
  for (std::size_t k = 0; k < kLegs; ++k) {
    const Eigen::Vector3d rates_before = touching[k] ? free_rates : motions[k].map * nu_before;
    EXPECT_LT((RotorInertia::Rates(x, static_cast<int>(k)) - motions[k].map * nu_after)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
    carnot += rotors.KineticEnergy(rates_before - motions[k].map * nu_after);
  }
  EXPECT_GT(absorbed, 0.0);
  EXPECT_NEAR(absorbed, carnot, 1e-9 * carnot);
}

// --- whole runs ---

HexapodParams RotorParams(double drop, double dt, double scale = 1.0) {
  HexapodParams p;
  ServoJoints servo;
  servo.control_period = dt;
  servo.rotor_inertia.emplace();
  servo.rotor_inertia->scale = scale;
  p.joints = servo;
  p.initial.drop_height = drop;
  p.update_period = dt;
  return p;
}

sim::RunResult RunRobot(const HexapodParams& p, double stop, integrators::Integrator* integrator,
                        std::vector<double>* energy = nullptr) {
  Hexapod model(p);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop / p.update_period);
  settings.sample_every = 1;
  std::vector<int> all(model.Channels().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  std::unique_ptr<integrators::Integrator> euler;
  if (integrator == nullptr) {
    euler = model.MakeFixedStepIntegrator(1);
    integrator = euler.get();
  }
  if (energy == nullptr) return sim::Simulate(model, *integrator, settings, all);
  // Energy per update, from the model's state between updates.
  sim::RunResult r;
  Eigen::VectorXd x = model.InitialState();
  std::vector<sim::Event> events;
  integrators::IntegratorStats stats;
  for (long long k = 0; k < settings.ticks; ++k) {
    const double t = static_cast<double>(k) * p.update_period;
    const sim::TickReport report = model.ControlTick(t, x, events);
    EXPECT_FALSE(report.failure) << *report.failure;
    energy->push_back(model.Energy(x));
    integrator->Advance(model, t, t + p.update_period, x, stats, report.rhs_changed);
    model.Project(x);
  }
  r.events = events;
  return r;
}

int ChannelOf(const HexapodParams& p, const std::string& name) {
  const auto& c = Hexapod::ChannelsFor(p);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << name;
  return 0;
}

// The servos unpowered and frictionless: no driver gains, no back-EMF,
// no friction, so no joint torque at all.
HexapodParams Unpowered(LegForces forces) {
  HexapodParams p = RotorParams(0.02, 1e-3);
  ServoJoints& servo = std::get<ServoJoints>(p.joints);
  for (ServoJointParams* joint : {&servo.shoulder, &servo.knee1, &servo.knee2}) {
    joint->error_gain = joint->velocity_gain = joint->current_gain = 0.0;
    joint->motor.back_emf_rpm = 0.0;
    joint->motor.no_load_current = joint->motor.starting_current = 0.0;
  }
  p.leg_forces = forces;
  p.initial.roll_deg = 1.0;  // touchdowns one after another
  p.initial.roll_rate = 0.4;
  p.initial.pitch_rate = -0.3;
  return p;
}

TEST(RotorHexapod, UnpoweredEnergyIsConservedBetweenImpactsToTheIntegratorsOrder) {
  // Body + rotors + gravity with no joint torques: constant between the
  // touchdowns, which only take energy. CVODE at rtol 1e-10 holds it to
  // 1e-6 of the body's weight times a metre; Euler's drift falls at first
  // order with the step.
  const auto drift_after_last_touchdown = [](const HexapodParams& p,
                                             integrators::Integrator* integrator) {
    std::vector<double> energy;
    const sim::RunResult r = RunRobot(p, 0.3, integrator, &energy);
    double last = 0.0;
    for (const sim::Event& e : r.events) {
      if (e.kind == sim::EventKind::kTouchdown) last = std::max(last, e.time);
    }
    EXPECT_GT(last, 0.0);
    const auto from = static_cast<std::size_t>(std::ceil(last / p.update_period)) + 1;
    double worst = 0.0;
    for (std::size_t k = from; k < energy.size(); ++k) {
      worst = std::max(worst, std::abs(energy[k] - energy[from]));
    }
    return worst;
  };
  HexapodParams p = Unpowered(LegForces::kContinuous);
  integrators::CvodeConfig tight;
  tight.rtol = 1e-10;
  tight.atol = 1e-12;
  integrators::CvodeIntegrator cvode(tight);
  EXPECT_LT(drift_after_last_touchdown(p, &cvode), 1e-6 * 500.0 * 9.8);
  std::vector<double> drifts, steps;
  for (const double dt : {2e-4, 1e-4, 5e-5}) {
    p.update_period = std::get<ServoJoints>(p.joints).control_period = dt;
    drifts.push_back(std::log(drift_after_last_touchdown(p, nullptr)));
    steps.push_back(std::log(dt));
  }
  EXPECT_NEAR(testing::FittedSlope(steps, drifts), 1.0, 0.25);
}

TEST(RotorHexapod, AFreeJointsStepResponseHasTheMechanicalTimeConstant) {
  // High in the air (free fall, no touchdown), leg 1's shoulder ordered
  // 50 deg over: with G_e 1e4 the driver sits at its 75 V clip until the
  // joint is within a degree, and without friction the rate rises as
  // ω∞·(1 − e^(−t/τ)), ω∞ = V_a(75 V)/K_b, τ = J·R/(K_t·K_b) at the harmonic
  // output (16.3 ms). Euler at 0.1 ms: τ within 1 % (its error ~h/2τ).
  HexapodParams p = RotorParams(50.0, 1e-4);
  ServoJoints& servo = std::get<ServoJoints>(p.joints);
  servo.shoulder.error_gain = 1e4;
  servo.shoulder.velocity_gain = servo.shoulder.current_gain = 0.0;
  servo.shoulder.motor.no_load_current = servo.shoulder.motor.starting_current = 0.0;
  servo.trajectory.times = {0.01, 0.0101};
  servo.trajectory.theta1_deg = {0, 50};
  servo.trajectory.theta2_deg = {25, 25};
  servo.trajectory.theta3_deg = {-115, -115};
  servo.trajectory.legs = {1};
  const sim::RunResult r = RunRobot(p, 0.2, nullptr);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  const ServoMotorParams& m = servo.shoulder.motor;
  joint_actuator::MotorParams brush;
  brush.brush_drop_max = m.brush_drop_max;
  brush.brush_drop_half_voltage = m.brush_drop_half_voltage;
  const double final_rate = joint_actuator::AppliedVoltage(brush, 75.0) / m.BackEmf();
  const double tau =
      servo.JointRotorInertia(0) * m.armature_resistance / (m.torque_constant * m.BackEmf());
  const std::vector<double>& rate = r.columns[static_cast<std::size_t>(ChannelOf(p, "leg1_rate1"))];
  // The step starts at the first update with the new order (0.0101 s);
  // fit log(1 − ω/ω∞) against t over 1-4 τ.
  std::vector<double> t, y;
  for (std::size_t k = 0; k < rate.size(); ++k) {
    const double time = static_cast<double>(k) * p.update_period - 0.0101;
    if (time < tau || time > 4.0 * tau) continue;
    t.push_back(time);
    y.push_back(std::log(1.0 - rate[k] / final_rate));
  }
  ASSERT_GT(t.size(), 100u);
  EXPECT_NEAR(-1.0 / testing::FittedSlope(t, y), tau, 0.01 * tau);
}

TEST(RotorHexapod, ConvergesToTheInertialessRobotAsTheInertiaVanishes) {
  // A 5 cm drop with the inertias scaled by 1/25, 1/50, 1/100 of the
  // default: the height's largest difference from the inertialess servo
  // robot falls at first order in the inertia (fitted 1 ± 0.25).
  HexapodParams inertialess = RotorParams(0.05, 1e-4);
  std::get<ServoJoints>(inertialess.joints).rotor_inertia.reset();
  const sim::RunResult reference = RunRobot(inertialess, 0.4, nullptr);
  ASSERT_EQ(reference.status, sim::RunStatus::kOk) << reference.message;
  const auto height = [](const sim::RunResult& r, const HexapodParams& p) {
    return r.columns[static_cast<std::size_t>(ChannelOf(p, "height"))];
  };
  std::vector<double> log_scale, log_error;
  for (const double scale : {0.04, 0.02, 0.01}) {
    const HexapodParams p = RotorParams(0.05, 1e-4, scale);
    const sim::RunResult r = RunRobot(p, 0.4, nullptr);
    ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
    const double error = testing::LargestDifference(height(r, p), height(reference, inertialess));
    log_scale.push_back(std::log(scale));
    log_error.push_back(std::log(error));
  }
  EXPECT_NEAR(testing::FittedSlope(log_scale, log_error), 1.0, 0.25);
}

TEST(RotorHexapod, CvodeAgreesWithTheListingScheme) {
  // A 10 cm drop at the default inertia: the held scheme at 0.1 ms and
  // CVODE with continuous forces agree on the touchdown's absorbed energy
  // and the standing height (the held scheme is first order: 1e-4 s of
  // touchdown timing moves the impact by ~0.1 %).
  const HexapodParams held = RotorParams(0.1, 1e-4);
  HexapodParams continuous = RotorParams(0.1, 1e-3);
  continuous.leg_forces = LegForces::kContinuous;
  integrators::CvodeConfig config;
  config.rtol = 1e-8;
  config.atol = 1e-10;
  integrators::CvodeIntegrator cvode(config);
  const sim::RunResult a = RunRobot(held, 1.0, nullptr);
  const sim::RunResult b = RunRobot(continuous, 1.0, &cvode);
  ASSERT_EQ(a.status, sim::RunStatus::kOk) << a.message;
  ASSERT_EQ(b.status, sim::RunStatus::kOk) << b.message;
  const auto last = [](const sim::RunResult& r, const HexapodParams& p, const char* name) {
    return r.columns[static_cast<std::size_t>(ChannelOf(p, name))].back();
  };
  EXPECT_NEAR(last(a, held, "impact_energy"), last(b, continuous, "impact_energy"),
              0.005 * last(b, continuous, "impact_energy"));
  EXPECT_NEAR(last(a, held, "height"), last(b, continuous, "height"), 1e-5);
}

TEST(RotorHexapod, HeldImplicitConvergesToTheListingScheme) {
  // The same 10 cm drop with the joints' damping implicit over the update
  // (the coupled mass in the implicit solve): its difference from the
  // listing's explicit hold, in the height over the first 0.5 s, falls at
  // first order with the update (2e-4 ... 5e-5 s; fitted 1 ± 0.25).
  std::vector<double> log_step, log_error;
  for (const double dt : {2e-4, 1e-4, 5e-5}) {
    const HexapodParams held = RotorParams(0.1, dt);
    HexapodParams implicit = held;
    implicit.leg_forces = LegForces::kHeldImplicit;
    const sim::RunResult a = RunRobot(held, 0.5, nullptr);
    const sim::RunResult b = RunRobot(implicit, 0.5, nullptr);
    ASSERT_EQ(a.status, sim::RunStatus::kOk) << a.message;
    ASSERT_EQ(b.status, sim::RunStatus::kOk) << b.message;
    const auto height = static_cast<std::size_t>(ChannelOf(held, "height"));
    log_step.push_back(std::log(dt));
    log_error.push_back(std::log(testing::LargestDifference(a.columns[height], b.columns[height])));
  }
  EXPECT_NEAR(testing::FittedSlope(log_step, log_error), 1.0, 0.25);
}

TEST(RotorHexapod, TheEnergyMetricCountsTheRotorsKineticEnergy) {
  // energy_dissipated, from the recorded signals (body velocities, height,
  // the joints' rates), equals the model's own energy from its state
  // (Hexapod::Energy: body, rotors, potential) at the first tick less that
  // at the last, to rounding: a 5 cm drop whose rotors still turn at its
  // end (0.15 s, legs just pinned and moving with the body).
  const HexapodParams p = RotorParams(0.05, 1e-4);
  Hexapod model(p);
  const std::unique_ptr<sim::MetricsObserver> metrics = model.MakeMetricsObserver();
  Eigen::VectorXd x = model.InitialState();
  std::vector<sim::Event> events;
  std::vector<double> y(model.Channels().size());
  integrators::IntegratorStats stats;
  const std::unique_ptr<integrators::Integrator> euler = model.MakeFixedStepIntegrator(1);
  double first = 0.0, last = 0.0;
  const int ticks = 1500;
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * p.update_period;
    const std::size_t before = events.size();
    const sim::TickReport report = model.ControlTick(t, x, events);
    ASSERT_FALSE(report.failure) << *report.failure;
    model.Outputs(t, x, y.data());
    metrics->OnTick(t, y.data(), events.data() + before, events.size() - before);
    (k == 0 ? first : last) = model.Energy(x);
    if (k == ticks) break;
    euler->Advance(model, t, t + p.update_period, x, stats, report.rhs_changed);
    model.Project(x);
  }
  std::array<Eigen::Vector3d, kLegs> rates;
  for (std::size_t n = 0; n < kLegs; ++n) rates[n] = model.state().legs[n].rates;
  const double rotors = model.parts().leg_dynamics->AddJointKineticEnergy(rates, 0.0);
  ASSERT_GT(rotors, 1e-3);  // the rotors hold energy at the end
  const sim::RunMetrics r = metrics->Finish();
  const auto& columns = model.layout().metrics.run;
  std::size_t at = columns.size();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == "energy_dissipated") at = i;
  }
  ASSERT_LT(at, columns.size());
  EXPECT_NEAR(r.run[at], first - last, 1e-9 * std::abs(first));
}

TEST(RotorHexapod, HeldForcesGiveAVariableStepIntegratorTheWholeStatesRates) {
  // Held leg forces with rotors under CVODE or explicit Euler: every one of
  // the 54 rates written (the rotors' too, not only the body's 18), the
  // rotor angles moving at the rotor rates, and the rotor rates' rates those
  // the semi-implicit step uses (held without implicit damping: the same
  // held accelerations, the same motors).
  const HexapodParams p = RotorParams(0.02, 1e-3);
  Hexapod model(p);
  Eigen::VectorXd x = model.InitialState();
  std::vector<sim::Event> events;
  integrators::IntegratorStats stats;
  const std::unique_ptr<integrators::Integrator> euler = model.MakeFixedStepIntegrator(1);
  for (int k = 0; k < 120; ++k) {  // through the touchdowns: pinned and free legs
    const double t = k * p.update_period;
    const sim::TickReport report = model.ControlTick(t, x, events);
    ASSERT_FALSE(report.failure) << *report.failure;
    euler->Advance(model, t, t + p.update_period, x, stats, report.rhs_changed);
  }
  const double t = 120 * p.update_period;
  ASSERT_FALSE(model.ControlTick(t, x, events).failure);
  int pinned = 0;
  for (const LegState& leg : model.state().legs) pinned += leg.pinned ? 1 : 0;
  ASSERT_GT(pinned, 0);
  Eigen::VectorXd xdot = Eigen::VectorXd::Constant(x.size(), std::nan(""));
  ASSERT_TRUE(model.Derivatives(t, x, xdot).done());
  ASSERT_TRUE(xdot.allFinite());
  EXPECT_EQ(xdot.segment<kJoints>(RotorInertia::kAngles), x.segment<kJoints>(RotorInertia::kRates));
  integrators::MechanicalSystem* mechanical = model.Mechanical();
  ASSERT_NE(mechanical, nullptr);
  std::vector<double> rates(static_cast<std::size_t>(mechanical->VelocityCount()));
  mechanical->VelocityRates(t, x, rates.data());
  for (int i = 0; i < 6 + kJoints; ++i) {
    EXPECT_EQ(xdot[RigidBody::kVelocity + i], rates[static_cast<std::size_t>(i)]) << i;
  }
}

}  // namespace
}  // namespace aquasim::hexapod
