// Parameters of the Aquarobot hexapod with spring-damper joints (Chapter V,
// Appendix D; docs/model.md "Hexapod") or servo joints (servo_joints.h),
// in SI. Immutable once validated.
//
// Body: a solid homogeneous cylinder, 500 kg, radius 0.30 m, height 0.50 m:
//   Ixx = Iyy = m(r²/4 + h²/12), Izz = m r²/2.
// Legs (massless): attachment angles 0°, 60°, …, 300°; L0 0.375 m (body
// centre to joint 1), L1 0.20, L2 0.52, L3 1.02 m; default (zero-torque)
// joint angles (0°, 25°, −115°), at which the feet are 0.8002 m below the
// body origin. Joints: τ = −K(θ − θ0) − D·θ̇ (C++ droptest K 500 N·m/rad,
// D 50 N·m·s/rad; thesis units 5 000 000 and 500 000 kg·cm²/s²).
// Gravity 9.80 m/s². World and body z point down; height above ground = −z.
#pragma once

#include <cmath>
#include <optional>
#include <variant>

#include "common/units.h"
#include "models/hexapod/command_params.h"
#include "models/hexapod/ground_params.h"
#include "models/hexapod/servo_joints.h"

namespace aquasim::hexapod {

struct BodyParams {
  double mass = 500.0;   // [kg]
  double radius = 0.30;  // [m]
  double height = 0.50;  // [m]

  template <class A>
  void Visit(A& a) {
    a.Number("mass", mass,
             {.doc = "body mass", .unit = "kg", .min = 0.0, .max = 1e6, .min_exclusive = true});
    a.Number("radius", radius,
             {.doc = "radius of the cylindrical body",
              .unit = "m",
              .min = 0.0,
              .max = 100.0,
              .min_exclusive = true});
    a.Number("height", height,
             {.doc = "height of the cylindrical body",
              .unit = "m",
              .min = 0.0,
              .max = 100.0,
              .min_exclusive = true});
  }
};

struct LegParams {
  double l0 = 0.375;  // body centre to joint 1 [m]
  double l1 = 0.20;   // [m]
  double l2 = 0.52;   // [m]
  double l3 = 1.02;   // [m]
  double theta1_deg = 0.0;
  double theta2_deg = 25.0;
  double theta3_deg = -115.0;

  template <class A>
  void Visit(A& a) {
    a.Number("l0", l0,
             {.doc = "body centre to joint 1 (L0)", .unit = "m", .min = 0.0, .max = 100.0});
    a.Number("l1", l1, {.doc = "joint 1 to joint 2 (L1)", .unit = "m", .min = 0.0, .max = 100.0});
    a.Number("l2", l2,
             {.doc = "joint 2 to joint 3 (L2)",
              .unit = "m",
              .min = 0.0,
              .max = 100.0,
              .min_exclusive = true});
    a.Number("l3", l3,
             {.doc = "joint 3 to the foot (L3)",
              .unit = "m",
              .min = 0.0,
              .max = 100.0,
              .min_exclusive = true});
    a.Number("theta1_deg", theta1_deg,
             {.doc = "default (zero-torque) angle of joint 1",
              .unit = "deg",
              .min = -180.0,
              .max = 180.0});
    a.Number("theta2_deg", theta2_deg,
             {.doc = "default angle of joint 2", .unit = "deg", .min = -180.0, .max = 180.0});
    a.Number("theta3_deg", theta3_deg,
             {.doc = "default angle of joint 3", .unit = "deg", .min = -180.0, .max = 180.0});
  }
};

// Spring-damper joints (Chapter V.D): τ = −K(θ − θ0) − D·θ̇.
struct SpringDamperJoints {
  static constexpr const char* kType = "spring_damper";
  static constexpr const char* kDoc =
      "a spring and a damper in every joint (the thesis's Chapter V model)";
  double stiffness = 500.0;  // K [N·m/rad]
  double damping = 50.0;     // D [N·m·s/rad]
  bool omega_cross_r = true;

  template <class A>
  void Visit(A& a) {
    a.Number("stiffness", stiffness,
             {.doc = "joint spring constant K (C++ droptest 500; its argument range 200-1500)",
              .unit = "N*m/rad",
              .min = 0.0,
              .max = 1e7,
              .min_exclusive = true});
    a.Number("damping", damping,
             {.doc = "joint damping constant D (C++ droptest 50; range 5-150)",
              .unit = "N*m*s/rad",
              .min = 0.0,
              .max = 1e7});
    a.Boolean("omega_cross_r", omega_cross_r,
              {.doc = "include the omega x r term in the foot velocity (false: the ablation "
                      "that reproduces Chapter VII.A's limit cycle)"});
  }
  void Validate(double) const {}  // no cross-field checks
  // Springs have no orders but the stance.
  CommandParams Command() const { return HoldStanceParams{}; }
};

using JointModel = std::variant<SpringDamperJoints, ServoJoints>;

// The drop: initial pose and body rates (a tumbling drop); the body's
// linear velocity starts at zero.
struct InitialPose {
  double drop_height = 0.0;  // feet above the ground at the default angles [m]
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
  double roll_rate = 0.0;   // p, about body x [rad/s]
  double pitch_rate = 0.0;  // q, about body y [rad/s]
  double yaw_rate = 0.0;    // r, about body z [rad/s]

  template <class A>
  void Visit(A& a) {
    a.Number("drop_height", drop_height,
             {.doc = "height of the feet above the ground at the start (0: they just touch "
                     "it in a level pose); the body starts at z0 = L2 sin(theta2) - L3 - "
                     "drop_height",
              .unit = "m",
              .min = 0.0,
              .max = 100.0});
    a.Number("roll_deg", roll_deg,
             {.doc = "initial roll (R = Rz(yaw) Ry(pitch) Rx(roll))",
              .unit = "deg",
              .min = -180.0,
              .max = 180.0});
    a.Number("pitch_deg", pitch_deg,
             {.doc = "initial pitch", .unit = "deg", .min = -90.0, .max = 90.0});
    a.Number("yaw_deg", yaw_deg,
             {.doc = "initial yaw", .unit = "deg", .min = -180.0, .max = 180.0});
    a.Number("roll_rate", roll_rate,
             {.doc = "initial body rate p about body x (nonzero rates: a tumbling drop; the "
                     "attitude is a rotation matrix, so any orientation works)",
              .unit = "rad/s",
              .min = -100.0,
              .max = 100.0});
    a.Number(
        "pitch_rate", pitch_rate,
        {.doc = "initial body rate q about body y", .unit = "rad/s", .min = -100.0, .max = 100.0});
    a.Number(
        "yaw_rate", yaw_rate,
        {.doc = "initial body rate r about body z", .unit = "rad/s", .min = -100.0, .max = 100.0});
  }
};

// How the legs' ground forces enter the body's equations: held over each
// update (the listing's update_aquarobot) or computed from the state at
// every evaluation, with touchdown and release located as events.
enum class LegForces { kHeld, kContinuous, kHeldImplicit };

struct HexapodParams {
  BodyParams body;
  LegParams legs;
  JointModel joints;
  InitialPose initial;
  double gravity = 9.80;        // [m/s²]
  double update_period = 0.01;  // the listing's dynamic update step [s] (Lisp's)
  LegForces leg_forces = LegForces::kHeld;
  std::optional<GroundModel> ground;  // absent: the flat plane

  template <class A>
  void Visit(A& a) {
    a.Section("body", body, {.doc = "the cylindrical body"});
    a.Section("legs", legs, {.doc = "the six massless legs (all alike)"});
    a.Variant("joints", joints, {.doc = "the joint model (default: spring_damper)"});
    a.Section("initial", initial, {.doc = "the drop: initial pose, velocities zero"});
    a.Number("gravity", gravity,
             {.doc = "gravitational acceleration", .unit = "m/s^2", .min = 0.0, .max = 1e3});
    a.Number("update_period", update_period,
             {.doc = "dynamic update step of the listing's update_aquarobot (C++ 50 ms, "
                     "Lisp 10 ms, the default); contacts and leg forces are updated once per "
                     "step",
              .unit = "s",
              .min = 1e-6,
              .max = 1.0});
    a.Choice("leg_forces", leg_forces,
             {{LegForces::kHeld, "held"},
              {LegForces::kContinuous, "continuous"},
              {LegForces::kHeldImplicit, "held_implicit"}},
             {.doc = "held: the listing's scheme, leg forces and contacts updated once per "
                     "update_period and held; held_implicit: the same with the joints' "
                     "rate-dependent torques (dampers, the servos' back-EMF and friction) "
                     "taken implicitly over the update, stable at periods where held rings; "
                     "continuous: forces from the state at every "
                     "evaluation, touchdown and release located in time (CVODE root "
                     "functions, Euler at each step's end); update_period is then only the "
                     "grid of metrics and samples, and Euler integrates plain x + h f"});
    a.OptionalVariant("ground", ground,
                      {.doc = "the ground the feet stand on (default: the flat plane z = 0)"});
  }

  // `run_time`: how long the run lasts [s]; a check of what happens in
  // time (a gait's reach) looks no further.
  void Validate(double run_time = std::numeric_limits<double>::infinity()) const;

  // The files its parameters name (a height map's), each part's own
  // (`Files()` of a part's parameters that name any).
  std::vector<ModelFileField> Files() {
    if (!ground) return {};
    return std::visit(
        [](auto& kind) -> std::vector<ModelFileField> {
          if constexpr (requires { kind.Files(); }) {
            return kind.Files();
          } else {
            return {};
          }
        },
        *ground);
  }

  // What the legs are told to do (the joints' keys say).
  CommandParams Command() const {
    return std::visit([](const auto& j) { return j.Command(); }, joints);
  }

  // Principal inertias of the cylinder [kg·m²].
  double Ixx() const {
    return body.mass * (body.radius * body.radius / 4 + body.height * body.height / 12);
  }
  double Izz() const { return body.mass * body.radius * body.radius / 2; }
};

}  // namespace aquasim::hexapod
