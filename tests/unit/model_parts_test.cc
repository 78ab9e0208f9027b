// Models as composed parts: a model saved mid-run and restored continues
// exactly as the run never interrupted (hexapod held and continuous, with
// spring-damper and servo joints; joint actuator sampled and analog), with
// fixed-step integrators and with CVODE started afresh; a part added
// through its registry (a ground plane at a given height, registered in
// this file alone) changes the hexapod as the physics says; a commander's
// contact intent lifts a foot under both force schemes; and a metric
// needing a signal the model lacks is refused when the experiment loads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>

#include "config/experiment_loader.h"
#include "integrators/cvode_integrator.h"
#include "models/hexapod/flat_ground.h"
#include "models/hexapod/hexapod.h"
#include "models/hexapod/hold_stance.h"
#include "models/hexapod/spring_damper_drive.h"
#include "models/joint_actuator/joint_actuator.h"
#include "sim/signal_layout.h"
#include "sim/simulator.h"

namespace aquasim {
namespace {

// A ground plane `height` above z = 0 (world z down: at z = −height). The
// whole of a new ground as the parts see it: this class, handed to
// HexapodParts (a shipped kind adds its parameters and one variant entry,
// ground_params.h, so that experiment files can name it).
class RaisedPlane final : public hexapod::Ground {
 public:
  explicit RaisedPlane(double height) : height_(height) {}
  double SurfaceZ(double, double) const override { return -height_; }

 private:
  double height_;
};

// Every output at every tick of a run of `ticks` ticks from the model's
// present state x at tick `first`, the integrator made fresh by `make`.
std::vector<double> RunFrom(sim::HybridModel& model, Eigen::VectorXd x, long long first,
                            long long ticks,
                            const std::function<std::unique_ptr<integrators::Integrator>()>& make) {
  const auto integrator = make();
  std::vector<double> all, y(model.Channels().size());
  integrators::IntegratorStats stats;
  std::vector<sim::Event> events;
  const double period = model.ControlPeriod();
  for (long long k = first; k < first + ticks; ++k) {
    const double t = static_cast<double>(k) * period;
    const sim::TickReport report = model.ControlTick(t, x, events);
    model.Outputs(t, x, y.data());
    all.insert(all.end(), y.begin(), y.end());
    if (report.failure) break;
    integrator->Advance(model, t, static_cast<double>(k + 1) * period, x, stats,
                        k == first || report.rhs_changed);
    model.Project(x);
  }
  all.push_back(static_cast<double>(events.size()));
  return all;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Runs `model` to tick `middle`, saves it, runs on; restores and runs on
// again: the two continuations are the same to the bit.
void ExpectRestoredRunIsTheSame(
    sim::HybridModel& model, long long middle, long long rest,
    const std::function<std::unique_ptr<integrators::Integrator>()>& make) {
  Eigen::VectorXd x = model.InitialState();
  {
    // To the middle, through the same loop.
    const auto integrator = make();
    integrators::IntegratorStats stats;
    std::vector<sim::Event> events;
    for (long long k = 0; k < middle; ++k) {
      const double t = static_cast<double>(k) * model.ControlPeriod();
      const sim::TickReport report = model.ControlTick(t, x, events);
      ASSERT_FALSE(report.failure) << *report.failure;
      std::vector<double> y(model.Channels().size());
      model.Outputs(t, x, y.data());
      integrator->Advance(model, t, static_cast<double>(k + 1) * model.ControlPeriod(), x, stats,
                          k == 0 || report.rhs_changed);
      model.Project(x);
    }
  }
  const std::unique_ptr<sim::ModelState> saved = model.SaveState();
  const Eigen::VectorXd x_saved = x;
  const std::vector<double> first = RunFrom(model, x, middle, rest, make);
  model.RestoreState(*saved);
  const std::vector<double> again = RunFrom(model, x_saved, middle, rest, make);
  EXPECT_TRUE(SameBits(first, again));
  // The continuation is not trivial: the state moved.
  EXPECT_GT(first.size(), model.Channels().size() * 10);
}

hexapod::HexapodParams Drop(double height, double dt, double roll_deg = 0.0) {
  hexapod::HexapodParams p;
  p.initial.drop_height = height;
  p.initial.roll_deg = roll_deg;  // tilted: legs touch down one after another
  p.update_period = dt;
  return p;
}

// The model's own fixed-step scheme (`integrator: euler`).
auto FixedStep(sim::HybridModel& model) {
  return [&model] { return integrators::EulerConfig{}.Build(model); };
}

auto Cvode() {
  return [] {
    integrators::CvodeConfig c;
    c.rtol = 1e-8;
    c.atol = 1e-10;
    return std::unique_ptr<integrators::Integrator>(
        std::make_unique<integrators::CvodeIntegrator>(c));
  };
}

TEST(ModelState, AHexapodRestoredMidRunContinuesExactly) {
  // Held forces, springs, the listing's scheme: saved at 0.2 s, in the
  // bounce after the touchdown of a 0.1 m drop.
  hexapod::Hexapod held(Drop(0.1, 0.001));
  ExpectRestoredRunIsTheSame(held, 200, 800, FixedStep(held));
  // Continuous forces with servo joints (pending events, the drivers'
  // states), Euler and CVODE.
  // (0.1 ms updates and drivers, as the servo studies use.)
  hexapod::HexapodParams servo = Drop(0.05, 0.0001, 3.0);
  servo.joints = hexapod::ServoJoints{};
  std::get<hexapod::ServoJoints>(servo.joints).control_period = 0.0001;
  servo.leg_forces = hexapod::LegForces::kContinuous;
  hexapod::Hexapod continuous(servo);
  ExpectRestoredRunIsTheSame(continuous, 1500, 1500, FixedStep(continuous));
  hexapod::Hexapod with_cvode(servo);
  ExpectRestoredRunIsTheSame(with_cvode, 1500, 500, Cvode());
  // A walk (the gait's footholds closed on the pins, lift-offs, early
  // touchdowns, implicit damping): saved at 2.6 s, mid-transfer.
  hexapod::HexapodParams walk;
  hexapod::ServoJoints walking;
  walking.control_period = 0.001;
  walking.gait = hexapod::GaitParams{};
  walking.gait->stride_length = 0.2;
  walk.joints = walking;
  walk.update_period = 0.001;
  walk.leg_forces = hexapod::LegForces::kHeldImplicit;
  hexapod::Hexapod walker(walk);
  ExpectRestoredRunIsTheSame(walker, 2600, 2000, FixedStep(walker));
  // With rotor inertia (the rotors' states, the impacts' energy, the
  // continuous scheme's coupling kept between evaluations): the tilted
  // servo drop under CVODE, and the walk.
  std::get<hexapod::ServoJoints>(servo.joints).rotor_inertia.emplace();
  hexapod::Hexapod rotors_cvode(servo);
  ExpectRestoredRunIsTheSame(rotors_cvode, 1500, 500, Cvode());
  std::get<hexapod::ServoJoints>(walk.joints).rotor_inertia.emplace();
  hexapod::Hexapod rotor_walker(walk);
  ExpectRestoredRunIsTheSame(rotor_walker, 2600, 2000, FixedStep(rotor_walker));
}

TEST(ModelState, AJointActuatorRestoredMidMoveContinuesExactly) {
  joint_actuator::JointActuatorParams p;
  joint_actuator::SampledJointActuator sampled(p, joint_actuator::MoveListCommand{});
  ExpectRestoredRunIsTheSame(sampled, 3000, 3000, FixedStep(sampled));
  p.controller = joint_actuator::ControllerForm::kContinuous;
  p.control_period = 0.01;
  joint_actuator::AnalogJointActuator analog(p, joint_actuator::MoveListCommand{});
  ExpectRestoredRunIsTheSame(analog, 300, 300, Cvode());
}

// The level stance on a plane: the body's height and the pins' z.
struct Stance {
  double height;
  double pin_z;
  double weight_fraction;  // the feet's total upward force over the weight
};

Stance Settle(std::unique_ptr<hexapod::Ground> ground) {
  hexapod::HexapodParams p;
  p.update_period = 0.001;
  p.initial.drop_height = 0.05;
  hexapod::HexapodParts parts(
      p,
      std::make_unique<hexapod::SpringDamperDrive>(std::get<hexapod::SpringDamperJoints>(p.joints),
                                                   hexapod::HexapodParts(p).default_angles),
      std::move(ground),
      std::make_unique<hexapod::HoldStance>(hexapod::HexapodParts(p).default_angles));
  hexapod::Hexapod model(std::move(parts), 0.001);
  const auto integrator = model.MakeFixedStepIntegrator(1);
  sim::SimulationSettings settings;
  settings.ticks = 40000;  // 40 s: settled
  settings.sample_every = 40000;
  std::vector<int> all(model.Channels().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const sim::RunResult r = sim::Simulate(model, *integrator, settings, all);
  EXPECT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  const auto& c = model.Channels();
  const auto at = [&](const char* name) {
    return r.columns[static_cast<std::size_t>(*sim::FindSignal(c, name))].back();
  };
  double up = 0.0;
  for (int n = 1; n <= 6; ++n) up -= at(("leg" + std::to_string(n) + "_force_z").c_str());
  return {at("height"), model.state().legs[0].pin[2], up / (p.body.mass * p.gravity)};
}

TEST(GroundParts, ARaisedPlaneRaisesTheStanceByItsHeight) {
  const Stance flat = Settle(std::make_unique<hexapod::FlatGround>());
  const Stance raised = Settle(std::make_unique<RaisedPlane>(0.1));
  // The same stance, 0.1 m up: the legs see the same geometry relative to
  // their pins, so the difference is exact up to the run's rounding.
  EXPECT_NEAR(raised.height - flat.height, 0.1, 1e-9);
  EXPECT_EQ(flat.pin_z, 0.0);
  EXPECT_NEAR(raised.pin_z, -0.1, 1e-15);
  EXPECT_NEAR(raised.weight_fraction, 1.0, 1e-9);
}

// Holds the stance, lifting leg 1 (raising its knee 20°) from 1 s to 2 s:
// on five legs the body sinks until the lifted foot meets the ground, where
// it touches down (a lifted foot never passes below the ground) and, on
// these springs, which its orders do not move, it stays.
class LiftLegOne final : public hexapod::Commander {
 public:
  explicit LiftLegOne(const Eigen::Vector3d& stance) : stance_(stance) {}
  Eigen::Vector3d Orders(int leg, double t, const hexapod::LegState&) const override {
    if (leg != 0 || !Lifting(t)) return stance_;
    return stance_ + Eigen::Vector3d(0.0, 20.0 * units::kRadPerDeg, 0.0);
  }
  Eigen::Vector3d OrderRates(int, double, const hexapod::LegState&) const override {
    return Eigen::Vector3d::Zero();
  }
  hexapod::ContactIntent Intent(int leg, double t) const override {
    return leg == 0 && Lifting(t) ? hexapod::ContactIntent::kLift : hexapod::ContactIntent::kAny;
  }

 private:
  static bool Lifting(double t) { return t >= 1.0 && t < 2.0; }
  Eigen::Vector3d stance_;
};

TEST(CommanderParts, ALiftIntentReleasesTheFootUnderBothForceSchemes) {
  for (const auto forces : {hexapod::LegForces::kHeld, hexapod::LegForces::kContinuous}) {
    hexapod::HexapodParams p;
    p.update_period = 0.001;
    p.leg_forces = forces;
    const hexapod::HexapodParts defaults(p);
    hexapod::HexapodParts parts(
        p,
        std::make_unique<hexapod::SpringDamperDrive>(
            std::get<hexapod::SpringDamperJoints>(p.joints), defaults.default_angles),
        std::make_unique<hexapod::FlatGround>(),
        std::make_unique<LiftLegOne>(defaults.default_angles));
    hexapod::Hexapod model(std::move(parts), 0.001);
    const auto integrator =
        model.MakeFixedStepIntegrator(forces == hexapod::LegForces::kHeld ? 1 : 10);
    sim::SimulationSettings settings;
    settings.ticks = 3000;
    const auto& c = model.Channels();
    const std::vector<int> recorded{*sim::FindSignal(c, "leg1_foot_z"),
                                    *sim::FindSignal(c, "leg1_contact")};
    const sim::RunResult r = sim::Simulate(model, *integrator, settings, recorded);
    ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
    // Leg 1: down at the start, lifted off at 1 s by the lift (a lift-off,
    // not a release by the physics), down again 41 ms later as the body
    // sinks onto it, and no more (it bears on the ground, freed it would
    // stay in it).
    std::vector<std::pair<sim::EventKind, double>> leg_one;
    for (const sim::Event& e : r.events) {
      if (e.leg == 1) leg_one.emplace_back(e.kind, e.time);
    }
    ASSERT_EQ(leg_one.size(), 3u) << "held: " << (forces == hexapod::LegForces::kHeld);
    EXPECT_EQ(leg_one[0].first, sim::EventKind::kTouchdown);
    EXPECT_EQ(leg_one[1].first, sim::EventKind::kLiftOff);
    EXPECT_NEAR(leg_one[1].second, 1.0, 1e-9);
    EXPECT_EQ(leg_one[2].first, sim::EventKind::kTouchdown);
    EXPECT_GT(leg_one[2].second, 1.0);
    EXPECT_LT(leg_one[2].second, 1.1);
    // Never below the ground while free.
    const auto& z = r.columns[0];
    const auto& contact = r.columns[1];
    for (std::size_t k = 0; k < z.size(); ++k) {
      if (contact[k] < 0.5) {
        EXPECT_LE(z[k], 1e-12) << k;
      }
    }
  }
}

TEST(NamedSignals, AMetricOfAMissingSignalIsAnErrorWhenTheExperimentLoads) {
  sim::MetricsLayout layout;
  layout.signals = {"height", "leg7_force_z"};
  hexapod::HexapodParams p;
  try {
    sim::CheckMetricSignals(layout, hexapod::Hexapod::ChannelsFor(p));
    FAIL() << "accepted";
  } catch (const sim::MissingSignal& e) {
    EXPECT_NE(std::string(e.what()).find("'leg7_force_z'"), std::string::npos) << e.what();
  }
  // Every shipped model's metrics find their signals.
  for (const char* type : {"{type: joint_actuator}", "{type: hexapod}",
                           "{type: hexapod, update_period: 0.001, joints: {type: servo}}"}) {
    const std::string text = std::string("model: ") + type +
                             (std::string(type).find("joint_actuator") != std::string::npos
                                  ? "\ncommand: {type: move_list, moves_rev: [0.25]}\n"
                                  : "\n") +
                             "stop: {time: 0.1}\n";
    try {
      config::Experiment::LoadText(text, "x.yaml");
    } catch (const InputError& e) {
      ADD_FAILURE() << type << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace aquasim
