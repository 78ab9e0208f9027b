// What turns a leg's joint angles, rates and orders into joint torques, a
// part behind this interface (docs/model.md "Hexapod, joint drives"): the
// thesis's spring-dampers (spring_damper_drive.h), the inertialess servos
// of Chapter VII.B (servo_drive.h); room for a drive with rotor inertia.
// A drive may have controllers that update at the model's updates (the
// servos' drivers) with their state in DriveState, signals of its own, and
// energy it stores (springs). Parts are const; state is passed in.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/part_metrics.h"
#include "models/hexapod/pinned_leg.h"
#include "sim/metrics.h"
#include "sim/part_state.h"
#include "sim/signal_layout.h"

namespace aquasim::hexapod {

// How a foot that pulls the body down is released at an update, chosen
// with the drive:
// - kListing, the listing's `still_in_contact` (Appendix D): at once, its
//   joints at their orders — the thesis's spring-damper robot, as it ran;
// - kComplementary: contact is complementary, a pinned foot bears on the
//   ground and a released one leaves it: released only if it separates
//   (HexapodParts::Separates), decided for all such feet together, and at
//   the instant of release it is still where it stood — the servo robot,
//   whose lightly loaded feet would otherwise release at zero load and
//   touch down again an update later.
// A foot the commander lifts (no lift is the thesis's) leaves once it
// separates: under kComplementary once its servos have unloaded it too
// (a foot bearing on the ground stays, whatever it is ordered to do); under
// kListing (springs: its orders do not act on a pinned leg) at once then.
enum class ReleaseRule { kListing, kComplementary };

// What a drive may need of the rest of the robot when it is built.
struct DriveSetting {
  Eigen::Vector3d default_angles;  // the legs' stance angles [rad]
  double update_period;            // the model's update period [s]
};

// What the joints of each type (shoulder, knee1, knee2) can do: their
// angle limits and how fast the drive turns them at most, unloaded — what
// a commander checks its orders against (a gait's reach and speed).
struct JointLimits {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  std::array<double, 3> min_angle_deg{-180.0, -180.0, -180.0};
  std::array<double, 3> max_angle_deg{180.0, 180.0, 180.0};
  Eigen::Vector3d top_rate = Eigen::Vector3d::Constant(kNone);  // [rad/s]
  std::string top_rate_basis;  // what makes the top rate, for a message
};

// The ordered joint angles of the six legs at an output [rad].
using LegOrders = std::array<Eigen::Vector3d, kLegs>;

class JointDrive {
 public:
  virtual ~JointDrive() = default;

  // A name of the drive's kind (its signals are the same for every drive
  // of the kind).
  virtual std::string Kind() const = 0;
  // Whether a pinned foot's velocity relative to the body includes ω×r
  // (eq 5.22; false only in the Chapter VII.A ablation of the springs).
  virtual bool OmegaCrossR() const { return true; }
  // Its controllers' state at the start of a run (DriveState::controllers;
  // none by default).
  virtual sim::PartState InitialState() const { return {}; }
  // How its feet leave the ground (see ReleaseRule).
  virtual ReleaseRule Release() const { return ReleaseRule::kComplementary; }
  // What its joints can do (none: no limits).
  virtual JointLimits Limits() const { return {}; }
  // Declares the drive's signals (after the body's and the legs'); what it
  // got (its signals' indices, of its own type) is kept in the model's
  // layout and handed back to WriteSignals.
  virtual sim::PartState DeclareSignals(sim::SignalLayout&) const { return {}; }
  // At an output at t, with the legs' orders then.
  virtual void WriteSignals(double, const LegOrders&, const HexapodState&,
                            const sim::PartState& signals, double*) const {
    (void)signals;
  }
  // At the update at time t: whether the drive's controllers update now
  // (held inputs change). Sets drive.sampling.
  virtual bool BeginUpdate(double, DriveState&) const { return false; }
  // A free leg's controllers at an update at t: it follows its orders,
  // unloaded, at `rates` (its orders' rates; a lagging joint's, the rate
  // that catches up by the next update), `lag` behind them (ordered −
  // actual angles [rad]). Returns the rates its joints turn at: `rates`,
  // except where the drive cannot turn a joint that fast (a servo at its
  // clip).
  virtual Eigen::Vector3d UpdateFree(int, double, const Eigen::Vector3d& rates,
                                     const Eigen::Vector3d& lag, DriveState&,
                                     std::vector<sim::Event>&) const {
    (void)lag;
    return rates;
  }
  // A pinned leg's controllers at an update, from its ordered angles and
  // its angles and rates.
  virtual void UpdatePinned(int, double, const Eigen::Vector3d& ordered, const PinnedLeg&,
                            DriveState&, std::vector<sim::Event>&) const {
    (void)ordered;
  }
  // The joint torques [N·m] of pinned leg `leg` at its angles and rates.
  virtual Eigen::Vector3d Torques(int leg, const PinnedLeg& pinned,
                                  const DriveState& drive) const = 0;
  // ∂τ_j/∂θ̇_j [N·m·s/rad] of pinned leg `leg` at its rates, the joints'
  // rate-dependent torques (dampers, back-EMF, friction) with the
  // controllers' held outputs fixed: what the held_implicit force scheme
  // takes implicitly over an update (≤ 0 for a passive joint).
  virtual Eigen::Vector3d RateSensitivity(int leg, const PinnedLeg& pinned,
                                          const DriveState& drive) const = 0;
  // Its run-metric columns, after the drop test's, and the signals they
  // read, resolved in `channels` (`window_label` says over which time its
  // totals run, in their descriptions); what it got (slots and signal
  // indices) is kept in the model's layout and handed to MakeMetrics, which
  // makes its part of one run's metrics, its totals over `window` (the
  // commander's: Commander::Window).
  virtual sim::PartState DeclareMetrics(const std::vector<sim::Channel>&, sim::MetricsLayout&,
                                        const std::string& window_label) const {
    (void)window_label;
    return {};
  }
  virtual std::unique_ptr<PartMetrics> MakeMetrics(const sim::PartState& declared,
                                                   const MetricsWindow&) const {
    (void)declared;
    return std::make_unique<PartMetrics>();
  }
  // The rotors' inertia reflected to the joints of types shoulder, knee1,
  // knee2 [kg·m²], when the drive has it (rotor_inertia.h): then a free
  // leg's joints are states the drive turns (UpdatePinned and Torques at
  // the rotors' angles and rates), not its orders.
  virtual std::optional<Eigen::Vector3d> RotorInertias() const { return std::nullopt; }
  // Energy stored in the pinned legs' joints [J] (springs), added to
  // `energy` leg by leg.
  virtual double AddStoredEnergy(double energy, const std::array<LegState, kLegs>&) const {
    return energy;
  }
};

}  // namespace aquasim::hexapod
