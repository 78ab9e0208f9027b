// The hexapod composed of its parts (see hexapod.h).
#include "models/hexapod/hexapod.h"

#include "models/hexapod/hexapod_metrics.h"
#include "models/hexapod/rotation.h"

namespace aquasim::hexapod {

Hexapod::Hexapod(const HexapodParams& params, double height_tolerance,
                 std::shared_ptr<const HexapodLayout> layout)
    : Hexapod(HexapodParts(params), height_tolerance, std::move(layout)) {}

Hexapod::Hexapod(HexapodParts parts, double height_tolerance,
                 std::shared_ptr<const HexapodLayout> layout)
    : Hexapod(
          std::move(parts),
          layout ? layout : MakeHexapodLayout(*parts.drive, CommanderDeclarationsOf(parts.params)),
          height_tolerance) {}

Hexapod::Hexapod(HexapodParts&& parts, const std::shared_ptr<const HexapodLayout>& layout,
                 double height_tolerance)
    : sim::HybridModel(layout->channels),
      parts_(std::move(parts)),
      layout_(layout),
      scheme_(parts_.leg_dynamics->MakeForceScheme(parts_, state_)),
      height_tolerance_(height_tolerance) {
  state_.drive.controllers = parts_.drive->InitialState();
  for (int n = 0; n < kLegs; ++n) {
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    leg.theta = parts_.commander->Orders(n, 0.0, leg);
  }
}

std::vector<sim::Channel> Hexapod::ChannelsFor(const HexapodParams& params) {
  return MakeHexapodLayout(params)->channels;
}

sim::MetricsLayout Hexapod::MetricsFor(const HexapodParams& params) {
  return MakeHexapodLayout(params)->metrics;
}

Eigen::VectorXd Hexapod::InitialState() const {
  const Eigen::VectorXd body = parts_.body.InitialState(
      parts_.TouchingBodyZ() - parts_.params.initial.drop_height, parts_.params.initial);
  return parts_.leg_dynamics->InitialState(body, state_.legs);
}

// The body's states, then the legs'.
std::vector<integrators::StateComponent> Hexapod::StateComponents() const {
  std::vector<integrators::StateComponent> state = RigidBody::StateComponents();
  const auto legs = parts_.leg_dynamics->StateComponents();
  state.insert(state.end(), legs.begin(), legs.end());
  return state;
}

void Hexapod::Outputs(double t, const Eigen::VectorXd& x, double* y) {
  const Eigen::Vector3d rpy = RollPitchYaw(RigidBody::Attitude(x));
  y[BodySignal("body_x")] = x[0];
  y[BodySignal("body_y")] = x[1];
  y[BodySignal("body_z")] = x[2];
  y[BodySignal("height")] = -x[2];
  y[BodySignal("roll")] = rpy[0];
  y[BodySignal("pitch")] = rpy[1];
  y[BodySignal("yaw")] = rpy[2];
  constexpr int kVelocities[6] = {BodySignal("u"), BodySignal("v"), BodySignal("w"),
                                  BodySignal("p"), BodySignal("q"), BodySignal("r")};
  for (int i = 0; i < 6; ++i) y[kVelocities[i]] = x[RigidBody::kVelocity + i];
  constexpr int kContact = sim::SignalIndex(kLegSignals, "contact");
  constexpr std::array<int, 3> kFoot = LegTriple("foot_x", "foot_y", "foot_z");
  constexpr std::array<int, 3> kForce = LegTriple("force_x", "force_y", "force_z");
  constexpr std::array<int, 3> kTheta = LegTriple("theta1", "theta2", "theta3");
  constexpr std::array<int, 3> kTorque = LegTriple("torque1", "torque2", "torque3");
  for (int n = 0; n < kLegs; ++n) {
    const LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    double* out = y + LegSignalsStart(n);
    out[kContact] = leg.pinned ? 1.0 : 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      out[kFoot[i]] = leg.foot[k];
      out[kForce[i]] = leg.force_world[k];
      out[kTheta[i]] = leg.theta[k];
      out[kTorque[i]] = leg.torque[k];
    }
  }
  if (!layout_->drive_signals.empty()) {
    LegOrders orders;
    for (int n = 0; n < kLegs; ++n) {
      const auto leg = static_cast<std::size_t>(n);
      orders[leg] = parts_.commander->Orders(n, t, state_.legs[leg]);
    }
    parts_.drive->WriteSignals(t, orders, state_, layout_->drive_signals, y);
  }
  parts_.commander->WriteSignals(t, x, state_, layout_->commander_signals, y);
}

double Hexapod::Energy(const Eigen::VectorXd& x) const {
  const double energy =
      parts_.leg_dynamics->AddKineticEnergy(parts_, x, state_.legs, parts_.body.Energy(x));
  return parts_.drive->AddStoredEnergy(energy, state_.legs);
}

std::optional<sim::EnergyGuard> Hexapod::DivergenceGuard(const Eigen::VectorXd& initial) const {
  return sim::EnergyGuard{[this](const Eigen::VectorXd& x) { return Energy(x); },
                          Energy(initial) + 10.0 * parts_.params.body.mass * parts_.params.gravity};
}

std::unique_ptr<sim::MetricsObserver> Hexapod::MakeMetricsObserver() const {
  return std::make_unique<HexapodMetrics>(
      layout_->metrics, layout_->drop_test, layout_->drive_metrics, layout_->commander_metrics,
      parts_.params, *parts_.drive, *parts_.commander, *parts_.leg_dynamics, -TouchingBodyZ(),
      height_tolerance_);
}

}  // namespace aquasim::hexapod
