// The Aquarobot hexapod with spring-damper joints, dropped onto flat ground
// (Chapter V, Appendix D; MODEL.md §2), as a hybrid model — or with the
// thesis's servo joint actuators in its 18 joints (Chapter VII.B, Appendix B;
// MODEL.md §3: servo_actuator.h), whose free legs hold their ordered angles
// (joint_orders.h) instead of the default ones.
//
// State (18): world position p of the body's centre (z down) [m], attitude
// R (body→world, row-major, 9), body-frame velocity v [m/s] and rates ω
// [rad/s]. Mode: each foot free or pinned at a world point on the ground.
// Dynamics (eqs 2.1-2.6): v̇ = −ω×v + F/m + g·Rᵀe3, ω̇ from Euler's equations
// with the cylinder's principal inertias, ṗ = R v, Ṙ = R[ω]×. F, M: the sum
// of the pinned legs' ground forces f = −(Jᵀ)⁻¹τ and their moments r×f, with
// τ = −K(θ − θ0) − D θ̇, θ̇ = J⁻¹·(−(v + ω×r)), θ from the inverse kinematics
// of the pinned foot. Forces are computed once per update period and held
// (the listing's update order).
// Mode changes at each update: a free foot (at the default angles) whose
// world z is > 0 touches down, pinned at its world (x, y) on z = 0; a pinned
// foot whose world-vertical ground force is > 0 (pulling down) is released.
// Fixed step (`update_aquarobot`): accelerations from the held forces, then
// velocities, then the pose with the new velocities, H ← H·T(dt·ω, dt·v).
// Failures: a pinned foot out of the leg's reach, a singular Jacobian, the
// body centre below the ground (only feet touch it in this model).
// With leg_forces: continuous the forces are computed from the state at
// every evaluation instead, and each leg's guard (free: the default foot's
// world z; pinned: its world-vertical force, both rising through zero) is
// a root function for a variable-step integrator and tested at each step's
// end by Euler, which then integrates plain x ← x + h·f.
//
// Outputs (SI): body x, y, z, height (−z), roll, pitch, yaw, u, v, w, p, q, r,
// and per leg n = 1..6: legN_contact (1/0), legN_foot_x/y/z (world),
// legN_force_x/y/z (world ground force on the body through the leg),
// legN_theta1..3, legN_torque1..3.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "models/hexapod/hexapod_params.h"
#include "models/hexapod/joint_orders.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/servo_actuator.h"
#include "sim/hybrid_model.h"

namespace aquasim::hexapod {

class Hexapod final : public sim::HybridModel {
 public:
  static constexpr int kLegs = 6;
  explicit Hexapod(const HexapodParams& params);

  static const std::vector<sim::Channel>& OutputChannels();
  // With servo joints: the same plus, per leg n and joint j, legN_orderedJ
  // rad, legN_countJ pulses, legN_voltageJ V (V_s), legN_currentJ A and
  // legN_motor_torqueJ N·m (K_t·I_a at the harmonic output).
  static const std::vector<sim::Channel>& ServoOutputChannels();

  int StateSize() const override { return 18; }
  Eigen::VectorXd InitialState() const override;
  std::vector<std::string> StateNames() const override;
  double ControlPeriod() const override { return params_.update_period; }
  bool HasCompletion() const override { return false; }
  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override;
  std::vector<integrators::StateQuantity> StateQuantities() const override;
  // Continuous forces: the servos' sampled drivers change V_s at their
  // ticks, which request a restart (TakeRestartRequest).
  bool HeldOverIntervals() const override { return !continuous_; }
  std::string EvaluationProblem() const override { return evaluation_problem_; }
  bool FixedStep(double t, double h, Eigen::VectorXd& x) const override;
  // Continuous forces: one guard per leg (see above).
  int GuardCount() const override { return continuous_ ? kLegs : 0; }
  void GuardDirections(int* directions) const override;
  void Guards(double t, const Eigen::VectorXd& x, double* g) const override;
  bool OnGuard(int guard, double t, Eigen::VectorXd& x) override;
  void AfterFixedStep(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after) override;
  bool TakeRestartRequest() override {
    const bool requested = restart_requested_;
    restart_requested_ = false;
    return requested;
  }
  // The attitude back to the nearest rotation (Gram-Schmidt on its columns):
  // a variable-step integrator's R drifts from orthonormal. With continuous
  // forces only once the drift passes 1e-7 (a projection restarts CVODE).
  void Project(Eigen::VectorXd& x) const override;
  sim::TickReport ControlTick(double t, const Eigen::VectorXd& x,
                              std::vector<sim::Event>& events) override;
  const std::vector<sim::Channel>& Channels() const override {
    return servo_ ? ServoOutputChannels() : OutputChannels();
  }
  void Outputs(double t, const Eigen::VectorXd& x, double* y) const override;
  std::string Progress() const override { return "drop test"; }
  std::unique_ptr<sim::MetricsObserver> MakeMetricsObserver(
      const sim::MetricsSettings& settings) const override;

  // Energy [J]: kinetic, potential (height above the ground), springs.
  double Energy(const Eigen::VectorXd& x) const override;
  // The robot is passive after release (springs store, dampers dissipate):
  // its energy cannot rise above the initial one. Bound: the initial energy
  // plus that of a further 10 m drop.
  std::optional<double> EnergyBound(const Eigen::VectorXd& initial) const override;
  const Eigen::Vector3d& force() const { return force_; }
  const HexapodParams& params() const { return params_; }
  // The stance body z at which the level feet just touch (−0.8002 m).
  double TouchingBodyZ() const;

 private:
  struct Leg {
    int index = 0;  // 0-5
    LegGeometry geometry;
    bool pinned = false;
    Eigen::Vector3d pin = Eigen::Vector3d::Zero();     // world, on the ground
    Eigen::Vector3d foot = Eigen::Vector3d::Zero();    // world
    Eigen::Vector3d theta = Eigen::Vector3d::Zero();   // joint angles
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // joint torques
    Eigen::Vector3d force_world = Eigen::Vector3d::Zero();
  };
  // A pinned leg's state at the body state x.
  struct PinnedLeg {
    Eigen::Vector3d theta, rates, torque, force_body, force_world, foot_body;
    Eigen::Matrix3d jacobian;
  };
  // Its angles and rates; nullopt with `why` when the foot is out of reach
  // or the Jacobian singular.
  std::optional<PinnedLeg> Kinematics(const Leg& leg, const Eigen::VectorXd& x,
                                      std::string* why) const;
  // Its joint torques and ground force from the angles and rates.
  void Load(const Leg& leg, const Eigen::VectorXd& x, PinnedLeg& pinned) const;
  // Both.
  std::optional<PinnedLeg> Pinned(const Leg& leg, const Eigen::VectorXd& x, std::string* why) const;
  // At a tick: the kinematics, the leg's servo controllers' update, then
  // the load (the listing's order).
  std::optional<PinnedLeg> PinnedAtTick(const Leg& leg, const Eigen::VectorXd& x, double t,
                                        std::string* why, std::vector<sim::Event>& events);
  // The servos of a free leg: following its orders unloaded (Follow).
  void TickFreeServos(const Leg& leg, double t);
  // One servo's update with overflow bookkeeping.
  void TickServo(const Leg& leg, int joint, double ordered, double theta, double rate, double t,
                 std::vector<sim::Event>& events);
  // The angles a free leg holds at time t: the orders (servo) or the
  // default angles (spring-damper).
  Eigen::Vector3d StanceAt(const Leg& leg, double t) const;
  Eigen::Vector3d Acceleration(const Eigen::VectorXd& x, const Eigen::Vector3d& force,
                               const Eigen::Vector3d& moment, Eigen::Vector3d& angular) const;
  // A free leg's outputs at time t: its held angles, no torque or force,
  // the foot where those angles put it.
  void HoldFree(Leg& leg, const Eigen::VectorXd& x, double t) const;
  // A free leg's foot at its held angles at time t, in world coordinates.
  Eigen::Vector3d FreeFoot(const Leg& leg, const Eigen::VectorXd& x, double t) const;
  // Continuous forces: pins a free leg (touchdown) or frees a pinned one
  // (release) at time t, recording the event until the next tick.
  void Touchdown(Leg& leg, int n, double t, const Eigen::VectorXd& x);
  void Release(Leg& leg, int n, double t, double vertical_force);
  // Continuous forces, at a tick: contact changes no root located (a foot
  // that starts on the ground, a guard that started at zero); true if a leg
  // changed. Releases use the forces UpdateLegOutputs just computed, for
  // legs pinned since before the tick.
  bool CatchUpTouchdowns(double t, const Eigen::VectorXd& x);
  bool CatchUpReleases(double t, const Eigen::VectorXd& x,
                       const std::array<bool, kLegs>& was_pinned);
  // Continuous forces: the legs' outputs at the tick state.
  std::optional<std::string> UpdateLegOutputs(double t, const Eigen::VectorXd& x,
                                              std::vector<sim::Event>& events);

  HexapodParams params_;
  const SpringDamperJoints* springs_;  // spring-damper joints, or null
  const ServoJoints* servo_;           // servo joints, or null
  bool omega_cross_r_;
  std::vector<ServoActuator> servos_;  // leg n joint j at 3n + j
  std::vector<bool> overflowed_;       // per servo: beyond the counter's range now
  std::optional<JointOrders> orders_;
  std::optional<std::string> servo_failure_;
  long long updates_per_servo_tick_ = 1;
  bool servo_tick_ = true;  // the drivers update at this tick
  Eigen::Vector3d default_angles_;
  Eigen::Vector3d inertia_;  // principal (Ixx, Iyy, Izz)
  std::array<Leg, kLegs> legs_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();   // held F, body frame
  Eigen::Vector3d moment_ = Eigen::Vector3d::Zero();  // held M, body frame
  bool continuous_;
  std::vector<sim::Event> pending_events_;  // continuous: since the last tick
  bool restart_requested_ = false;
  mutable std::string evaluation_problem_;
};

}  // namespace aquasim::hexapod
