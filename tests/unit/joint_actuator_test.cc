// The joint-actuator model against independent truths: the closed-form
// no-load speed and first-order time constant, the stick rule, energy
// balance over a run, the sampled driver law, and the thesis move list.
#include "models/joint_actuator/joint_actuator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "integrators/explicit_euler.h"
#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/friction.h"
#include "models/joint_actuator/sampled_controller.h"
#include "sim/simulator.h"

namespace aquasim::joint_actuator {
namespace {

JointActuatorParams NoLoad() {
  JointActuatorParams p;
  p.load = LoadParams{0.0, 0.0, 0.0};
  return p;
}

sim::RunResult SimulateJoint(const JointActuatorParams& params, const JointCommand& command,
                             double stop_time, int substeps, long long sample_every = 1) {
  SampledJointActuator model(params, command);
  integrators::ExplicitEuler euler(substeps);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop_time / params.control_period);
  settings.sample_every = sample_every;
  std::vector<int> all(JointMechanics::Channels().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return sim::Simulate(model, euler, settings, all);
}

enum Column {
  kMotorPos,
  kMotorSpeed,
  kJointPos,
  kJointSpeed,
  kOrdered,
  kError,
  kSource,
  kDemand,
  kApplied,
  kCurrent,
  kTorque
};

// Closed-form open-loop motion at constant V_s (ω > 0): J ω̇ = K_t(V_a − K_b ω)/R − Fc − Fv ω.
struct FirstOrder {
  double steady_speed;   // ω* [rad/s]
  double time_constant;  // J/(Fv + K_t K_b/R) [s]
};
FirstOrder OpenLoopSolution(const JointActuatorParams& p, double source_voltage) {
  const ReflectedLoad r = ReflectToMotor(p.motor, p.gear, p.load);
  const double va = AppliedVoltage(p.motor, source_voltage);
  const double ktr = p.motor.torque_constant / p.motor.armature_resistance;
  const double damping = r.viscous_friction + ktr * p.motor.back_emf_constant;
  return {(ktr * va - r.coulomb_friction) / damping, r.inertia / damping};
}

TEST(JointActuator, NoLoadSteadySpeedMatchesClosedForm) {
  const JointActuatorParams p = NoLoad();
  const FirstOrder exact = OpenLoopSolution(p, 75.0);
  // 15 s is 39 time constants: the transient is below 1e-16 of ω*.
  const sim::RunResult r = SimulateJoint(p, OpenLoopCommand{75.0}, 15.0, 100, 1000);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  const double final_speed = r.columns[kMotorSpeed].back();
  EXPECT_NEAR(final_speed / exact.steady_speed, 1.0, 1e-6)
      << "simulated " << final_speed << " rad/s, closed form " << exact.steady_speed << " rad/s";
  // The thesis motor's no-load speed, ~2596 RPM at the motor, 13 RPM at the joint.
  EXPECT_NEAR(units::RadPerSecToRpm(exact.steady_speed), 2596.0, 1.0);
  EXPECT_NEAR(r.columns[kJointSpeed].back(), final_speed / 200.0, 1e-12);
}

// Largest deviation from ω*(1 − e^(−t/τ)), relative to ω*, over a 3τ rise.
double RiseError(int substeps) {
  const JointActuatorParams p = NoLoad();
  const FirstOrder exact = OpenLoopSolution(p, 75.0);
  const sim::RunResult r = SimulateJoint(p, OpenLoopCommand{75.0}, 1.2, substeps);
  double worst = 0.0;
  for (std::size_t k = 0; k < r.samples; ++k) {
    const double t = static_cast<double>(k) * p.control_period;
    const double expected = exact.steady_speed * (1.0 - std::exp(-t / exact.time_constant));
    worst = std::max(worst, std::abs(r.columns[kMotorSpeed][k] - expected));
  }
  return worst / exact.steady_speed;
}

TEST(JointActuator, SpeedRiseFollowsFirstOrderTimeConstant) {
  // Euler's global error on a first-order rise is about h/(2τ)·ω*/e: with
  // h = 10 µs and τ = 0.38 s that is 5e-6; allow 2e-5.
  const double fine = RiseError(100);
  EXPECT_LT(fine, 2e-5);
  // First-order convergence: ten times the step, about ten times the error.
  const double coarse = RiseError(10);
  EXPECT_GT(coarse / fine, 8.0);
  EXPECT_LT(coarse / fine, 12.0);
}

TEST(JointActuator, TorqueBelowCoulombNeverMovesARestingShaft) {
  const JointActuatorParams p;  // Fc at the motor = 0.0075 + 0.1/200 = 0.008 N·m
  // V_s = 1.8 V gives V_a = 1.8 − 2(1 − 2^−0.6) = 1.12 V, τ = 0.0056 N·m < Fc.
  const sim::RunResult r = SimulateJoint(p, OpenLoopCommand{1.8}, 10.0, 1);
  ASSERT_LT(p.motor.torque_constant * AppliedVoltage(p.motor, 1.8), 0.008);
  for (std::size_t k = 0; k < r.samples; ++k) {
    ASSERT_EQ(r.columns[kMotorSpeed][k], 0.0) << "sample " << k;
    ASSERT_EQ(r.columns[kMotorPos][k], 0.0) << "sample " << k;
  }
  // Just above break-away it moves.
  const sim::RunResult moving = SimulateJoint(p, OpenLoopCommand{3.0}, 1.0, 1);
  EXPECT_GT(moving.columns[kMotorSpeed].back(), 0.0);
}

TEST(JointActuator, CoastingShaftSticksAtZeroWithoutChatter) {
  // Coasting at 5 rad/s with V_s = 0: back-EMF and friction brake the shaft;
  // once ω reaches 0 the remaining torque is below Fc and it must stay 0.
  const JointActuatorParams p;
  SampledJointActuator model(p, OpenLoopCommand{0.0});
  std::vector<sim::Event> events;
  Eigen::VectorXd x(2);
  x << 0.0, 5.0;  // coasting at 5 rad/s, V_s = 0: braking by back-EMF and friction
  model.ControlTick(0.0, x, events);
  integrators::ExplicitEuler euler(1);
  integrators::IntegratorStats stats;
  int sign_changes = 0;
  double previous = x[1];
  for (int k = 0; k < 20000; ++k) {
    euler.Advance(model, k * 1e-3, (k + 1) * 1e-3, x, stats, true);
    if ((previous > 0) != (x[1] > 0) && x[1] != 0.0) ++sign_changes;
    previous = x[1];
  }
  EXPECT_EQ(x[1], 0.0);
  EXPECT_EQ(sign_changes, 0);
}

// Integrates the powers of the run along the Euler steps (left rectangle
// rule, the same as Euler's), as an independent account of the energy.
class EnergyMeter final : public integrators::ContinuousSystem {
 public:
  EnergyMeter(SampledJointActuator& model, const JointActuatorParams& p, double h)
      : model_(model), p_(p), h_(h), reflected_(ReflectToMotor(p.motor, p.gear, p.load)) {}
  int StateSize() const override { return 2; }
  integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override {
    model_.Derivatives(t, x, xdot);
    const double w = x[1];
    auto& sampled = model_.controller();
    const double current = sampled.Current(w);
    const double va = AppliedVoltage(p_.motor, sampled.source_voltage());
    const double torque = p_.motor.torque_constant * current;
    const Friction friction{reflected_.coulomb_friction, reflected_.viscous_friction};
    electrical_in += va * current * h_;
    resistive += p_.motor.armature_resistance * current * current * h_;
    mechanical += torque * w * h_;
    frictional += FrictionLoss(friction, w, torque) * w * h_;
    // Euler's own energy error per step is ½J(h·ω̇)².
    euler_bound += 0.5 * reflected_.inertia * (h_ * xdot[1]) * (h_ * xdot[1]);
    return {};
  }
  void AtStepEnd(double t_start, double t, const Eigen::VectorXd& before, Eigen::VectorXd& after,
                 integrators::RootHandler& roots) override {
    model_.AtStepEnd(t_start, t, before, after, roots);
  }
  double electrical_in = 0, resistive = 0, mechanical = 0, frictional = 0, euler_bound = 0;

 private:
  SampledJointActuator& model_;
  const JointActuatorParams& p_;
  double h_;
  ReflectedLoad reflected_;
};

struct EnergyAccount {
  double kinetic_change, electrical_in, resistive, mechanical, frictional, euler_bound;
};

EnergyAccount MeasureEnergy(const JointActuatorParams& p, const JointCommand& command,
                            double stop_time, int substeps) {
  SampledJointActuator model(p, command);
  EnergyMeter meter(model, p, p.control_period / substeps);
  integrators::ExplicitEuler euler(substeps);
  integrators::IntegratorStats stats;
  std::vector<sim::Event> events;
  Eigen::VectorXd x = model.InitialState();
  const long long ticks = std::llround(stop_time / p.control_period);
  for (long long k = 0; k < ticks; ++k) {
    const double t = k * p.control_period;
    model.ControlTick(t, x, events);
    euler.Advance(meter, t, t + p.control_period, x, stats, true);
  }
  const double inertia = ReflectToMotor(p.motor, p.gear, p.load).inertia;
  return {0.5 * inertia * x[1] * x[1],
          meter.electrical_in,
          meter.resistive,
          meter.mechanical,
          meter.frictional,
          meter.euler_bound};
}

TEST(JointActuator, EnergyBalanceWithAPhysicalMotor) {
  // With K_t = K_b (true in SI for a real motor) electrical input =
  // ΔKE + friction + resistive losses, up to Euler's own error.
  JointActuatorParams p;
  p.motor.torque_constant = p.motor.back_emf_constant;
  p.driver.error_gain = 20.0;
  MoveListCommand moves;
  moves.moves_rev = {0.25, -0.5};
  std::vector<double> residuals;
  for (const int substeps : {1, 10, 100}) {
    const EnergyAccount e = MeasureEnergy(p, moves, 3.0, substeps);
    const double residual = e.electrical_in - e.resistive - e.frictional - e.kinetic_change;
    // Explicit Euler's energy error is exactly the sum of ½J(Δω)² per step.
    EXPECT_LE(std::abs(residual), e.euler_bound + 1e-12 * e.electrical_in)
        << "substeps " << substeps;
    EXPECT_GT(e.electrical_in, 1.0);  // the run did real work (J)
    residuals.push_back(std::abs(residual) / e.electrical_in);
  }
  // The imbalance is Euler's first-order error: ten times smaller per
  // tenfold step refinement, and below 0.1 % of the input at dt = 10 µs.
  EXPECT_NEAR(residuals[0] / residuals[1], 10.0, 2.0);
  EXPECT_NEAR(residuals[1] / residuals[2], 10.0, 2.0);
  EXPECT_LT(residuals[2], 1e-3);
}

TEST(JointActuator, EnergyBalanceWithTheThesisConstants) {
  // K_t = 0.005 ≠ K_b = 0.255: the electromechanical conversion is not
  // energy-conserving, so balance each side on its own: armature
  // V_a·I_a = R·I_a² + K_b·ω·I_a exactly, shaft K_t·I_a·ω = ΔKE + friction.
  const JointActuatorParams p;
  MoveListCommand moves;
  moves.moves_rev = {0.25, 0.5, -1.0};
  const EnergyAccount e = MeasureEnergy(p, moves, 15.0, 1);
  const double shaft_residual = e.mechanical - e.frictional - e.kinetic_change;
  EXPECT_LE(std::abs(shaft_residual), e.euler_bound + 1e-12 * std::abs(e.mechanical));
  EXPECT_GT(e.mechanical, 0.1);
  // The armature side: electrical power to the back EMF is K_b/K_t times the mechanical.
  const double emf = e.electrical_in - e.resistive;
  EXPECT_NEAR(emf, e.mechanical * p.motor.back_emf_constant / p.motor.torque_constant,
              1e-9 * std::abs(emf));
}

TEST(JointActuator, DriverIsASampledControllerWithTheListingsSigns) {
  const JointActuatorParams p;
  const sim::RunResult r = SimulateJoint(p, MoveListCommand{}, 3.0, 1);
  const DriverParams& d = p.driver;
  for (std::size_t k = 1; k < r.samples; ++k) {
    // I_a at the tick: the previous tick's held V_s, the present ω_m.
    const double w = r.columns[kMotorSpeed][k];
    const double held = r.columns[kSource][k - 1];
    const double current = (AppliedVoltage(p.motor, held) - p.motor.back_emf_constant * w) /
                           p.motor.armature_resistance;
    const double demand = d.error_gain * r.columns[kError][k] - d.velocity_gain * d.fv_gain * w +
                          d.current_gain * current;
    ASSERT_NEAR(r.columns[kDemand][k], demand, 1e-9 * std::max(1.0, std::abs(demand)))
        << "tick " << k;
    ASSERT_EQ(r.columns[kSource][k], std::clamp(demand, -75.0, 75.0)) << "tick " << k;
  }
  // The F/V converter gain is 0.003 V per motor RPM.
  EXPECT_NEAR(d.fv_gain * units::RpmToRadPerSec(1000.0), 3.0, 1e-12);
}

TEST(JointActuator, ThesisMoveListCompletesEveryMove) {
  for (const auto reflection : {ViscousReflection::kListing, ViscousReflection::kPhysical}) {
    JointActuatorParams p;
    p.gear.viscous_reflection = reflection;
    const sim::RunResult r = SimulateJoint(p, MoveListCommand{}, 60.0, 1, 10);
    ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
    int completed = 0;
    for (const auto& event : r.events) completed += event.kind == sim::EventKind::kMoveComplete;
    EXPECT_EQ(completed, 6);
    // Sum of the moves: +3.25 rev.
    EXPECT_NEAR(r.columns[kOrdered].back(), units::RevToRad(3.25), 1e-9);
    EXPECT_LT(std::abs(r.columns[kOrdered].back() - r.columns[kJointPos].back()), 0.05);
    EXPECT_LT(std::abs(r.columns[kError].back()), 0.05);
  }
}

TEST(JointActuator, DemoSpeedIsBeyondTheJointsTopSpeed) {
  // (run-joint 15) asks for more than the loaded joint can do: it fails with
  // a time-out; 10 RPM is reached.
  const JointActuatorParams p;
  SpeedCommand too_fast{15.0, 0.1, 20.0};
  const sim::RunResult fast = SimulateJoint(p, too_fast, 30.0, 1, 100);
  EXPECT_EQ(fast.status, sim::RunStatus::kFailed);
  EXPECT_NE(fast.message.find("not reached"), std::string::npos) << fast.message;
  SpeedCommand reachable{10.0, 0.1, 20.0};
  const sim::RunResult ok = SimulateJoint(p, reachable, 30.0, 1, 100);
  EXPECT_EQ(ok.status, sim::RunStatus::kOk) << ok.message;
  EXPECT_NEAR(units::RadPerSecToRpm(ok.columns[kJointSpeed].back()), 10.0, 0.2);
}

TEST(JointActuator, UnfinishedMoveIsReportedAsIncompleteOrTimedOut) {
  const JointActuatorParams p;
  // The stop time cuts the sequence: incomplete, naming the move.
  const sim::RunResult cut = SimulateJoint(p, MoveListCommand{}, 5.0, 1, 100);
  EXPECT_EQ(cut.status, sim::RunStatus::kIncomplete);
  EXPECT_NE(cut.message.find("move 2 of 6"), std::string::npos) << cut.message;
  // A move time-out shorter than the move: failed.
  MoveListCommand hurried;
  hurried.settings.move_timeout = 1.0;
  const sim::RunResult late = SimulateJoint(p, hurried, 60.0, 1, 100);
  EXPECT_EQ(late.status, sim::RunStatus::kFailed);
  EXPECT_NE(late.message.find("move 1 of 6"), std::string::npos) << late.message;
}

}  // namespace
}  // namespace aquasim::joint_actuator
