// Aquarobot hexapod hybrid model (see hexapod.h).
#include "models/hexapod/hexapod.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "models/hexapod/hexapod_metrics.h"
#include "models/hexapod/rotation.h"

namespace aquasim::hexapod {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d AttitudeOf(const Eigen::VectorXd& x) {
  Matrix3d r;
  r << x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11];
  return r;
}

void SetAttitude(Eigen::VectorXd& x, const Matrix3d& r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) x[3 + 3 * i + j] = r(i, j);
  }
}

}  // namespace

const std::vector<sim::Channel>& Hexapod::OutputChannels() {
  static const std::vector<sim::Channel> channels = [] {
    std::vector<sim::Channel> c{
        {"body_x", "m", "world x of the body centre"},
        {"body_y", "m", "world y of the body centre"},
        {"body_z", "m", "world z of the body centre (down)"},
        {"height", "m", "height of the body centre above the ground (-z)"},
        {"roll", "rad", "roll of R = Rz(yaw) Ry(pitch) Rx(roll)"},
        {"pitch", "rad", "pitch"},
        {"yaw", "rad", "yaw"},
        {"u", "m/s", "body-frame velocity, x"},
        {"v", "m/s", "body-frame velocity, y"},
        {"w", "m/s", "body-frame velocity, z (down)"},
        {"p", "rad/s", "roll rate (body x)"},
        {"q", "rad/s", "pitch rate (body y)"},
        {"r", "rad/s", "yaw rate (body z)"},
    };
    for (int n = 1; n <= kLegs; ++n) {
      const std::string leg = "leg" + std::to_string(n);
      c.push_back({leg + "_contact", "1", "1 while the foot is pinned to the ground"});
      for (const char* axis : {"x", "y", "z"}) {
        c.push_back({leg + "_foot_" + axis, "m", std::string("world ") + axis + " of the foot"});
      }
      for (const char* axis : {"x", "y", "z"}) {
        c.push_back({leg + "_force_" + axis, "N",
                     std::string("world ") + axis + " of the ground force on the body"});
      }
      for (int j = 1; j <= 3; ++j) {
        c.push_back({leg + "_theta" + std::to_string(j), "rad", "joint angle"});
      }
      for (int j = 1; j <= 3; ++j) {
        c.push_back({leg + "_torque" + std::to_string(j), "N*m", "joint torque"});
      }
    }
    return c;
  }();
  return channels;
}

Hexapod::Hexapod(const HexapodParams& params)
    : params_(params),
      springs_(std::get_if<SpringDamperJoints>(&params_.joints)),
      servo_(std::get_if<ServoJoints>(&params_.joints)),
      omega_cross_r_(springs_ == nullptr || springs_->omega_cross_r),
      continuous_(params.leg_forces == LegForces::kContinuous) {
  const auto& l = params.legs;
  default_angles_ = Vector3d(l.theta1_deg, l.theta2_deg, l.theta3_deg) * units::kRadPerDeg;
  inertia_ = Vector3d(params.Ixx(), params.Ixx(), params.Izz());
  if (servo_ != nullptr) {
    orders_.emplace(servo_->trajectory, default_angles_);
    for (int n = 0; n < kLegs; ++n) {
      for (int j = 0; j < 3; ++j) servos_.emplace_back(*servo_, j);
    }
    overflowed_.assign(servos_.size(), false);
    updates_per_servo_tick_ = std::llround(servo_->control_period / params.update_period);
  }
  for (int i = 0; i < kLegs; ++i) {
    Leg& leg = legs_[static_cast<std::size_t>(i)];
    leg.index = i;
    leg.geometry = LegGeometry{i * units::kPi / 3.0, l.l0, l.l1, l.l2, l.l3};
    leg.theta = StanceAt(leg, 0.0);
  }
}

Vector3d Hexapod::StanceAt(const Leg& leg, double t) const {
  return orders_ ? orders_->At(leg.index, t) : default_angles_;
}

const std::vector<sim::Channel>& Hexapod::ServoOutputChannels() {
  static const std::vector<sim::Channel> channels = [] {
    std::vector<sim::Channel> c = OutputChannels();
    for (int n = 1; n <= kLegs; ++n) {
      const std::string leg = "leg" + std::to_string(n);
      for (int j = 1; j <= 3; ++j) {
        const std::string k = std::to_string(j);
        c.push_back({leg + "_ordered" + k, "rad", "ordered joint angle"});
        c.push_back({leg + "_count" + k, "1", "pulse counter count (pulses, saturated)"});
        c.push_back({leg + "_voltage" + k, "V", "driver output V_s (held over the update)"});
        c.push_back({leg + "_current" + k, "A", "armature current I_a"});
        c.push_back({leg + "_motor_torque" + k, "N*m",
                     "developed torque K_t*I_a at the harmonic gear's output"});
      }
    }
    return c;
  }();
  return channels;
}

double Hexapod::TouchingBodyZ() const {
  return params_.legs.l2 * std::sin(default_angles_[1]) - params_.legs.l3;
}

Eigen::VectorXd Hexapod::InitialState() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(18);
  x[2] = TouchingBodyZ() - params_.initial.drop_height;
  const auto& pose = params_.initial;
  SetAttitude(x, RotationZYX(pose.yaw_deg * units::kRadPerDeg, pose.pitch_deg * units::kRadPerDeg,
                             pose.roll_deg * units::kRadPerDeg));
  x[15] = pose.roll_rate;
  x[16] = pose.pitch_rate;
  x[17] = pose.yaw_rate;
  return x;
}

std::vector<std::string> Hexapod::StateNames() const {
  return {"x",   "y",   "z",   "R00", "R01", "R02", "R10", "R11", "R12",
          "R20", "R21", "R22", "u",   "v",   "w",   "p",   "q",   "r"};
}

std::vector<integrators::StateQuantity> Hexapod::StateQuantities() const {
  using integrators::StateQuantity;
  std::vector<StateQuantity> q(3, StateQuantity::kLength);
  q.insert(q.end(), 9, StateQuantity::kAttitude);
  q.insert(q.end(), 3, StateQuantity::kSpeed);
  q.insert(q.end(), 3, StateQuantity::kAngularSpeed);
  return q;
}

Vector3d Hexapod::Acceleration(const Eigen::VectorXd& x, const Vector3d& force,
                               const Vector3d& moment, Vector3d& angular) const {
  const Matrix3d r = AttitudeOf(x);
  const Vector3d v = x.segment<3>(12), w = x.segment<3>(15);
  // Eqs 2.1-2.3: v̇ = −ω×v + F/m + g·Rᵀe3 (e3: world down).
  const Vector3d down = r.row(2).transpose();
  const Vector3d linear = -w.cross(v) + force / params_.body.mass + params_.gravity * down;
  // Eqs 2.4-2.6 (Euler's equations, principal axes).
  angular = Vector3d(((inertia_[1] - inertia_[2]) * w[1] * w[2] + moment[0]) / inertia_[0],
                     ((inertia_[2] - inertia_[0]) * w[2] * w[0] + moment[1]) / inertia_[1],
                     ((inertia_[0] - inertia_[1]) * w[0] * w[1] + moment[2]) / inertia_[2]);
  return linear;
}

void Hexapod::Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const {
  const Matrix3d r = AttitudeOf(x);
  const Vector3d v = x.segment<3>(12), w = x.segment<3>(15);
  Vector3d force = force_, moment = moment_;
  if (continuous_) {
    // The pinned legs' forces at this very state.
    force.setZero();
    moment.setZero();
    evaluation_problem_.clear();
    for (const Leg& leg : legs_) {
      if (!leg.pinned) continue;
      const auto pinned = Pinned(leg, x, &evaluation_problem_);
      if (!pinned) {
        xdot.setConstant(std::numeric_limits<double>::quiet_NaN());
        return;
      }
      force += pinned->force_body;
      moment += pinned->foot_body.cross(pinned->force_body);
    }
  }
  Vector3d angular;
  const Vector3d linear = Acceleration(x, force, moment, angular);
  xdot.segment<3>(0) = r * v;
  Matrix3d skew;
  skew << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  const Matrix3d rdot = r * skew;
  SetAttitude(xdot, rdot);
  xdot.segment<3>(12) = linear;
  xdot.segment<3>(15) = angular;
}

void Hexapod::Project(Eigen::VectorXd& x) const {
  Matrix3d r = AttitudeOf(x);
  if (continuous_ && (r.transpose() * r - Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-7) {
    return;
  }
  Vector3d c0 = r.col(0).normalized();
  Vector3d c1 = (r.col(1) - c0.dot(r.col(1)) * c0).normalized();
  r.col(0) = c0;
  r.col(1) = c1;
  r.col(2) = c0.cross(c1);
  SetAttitude(x, r);
}

bool Hexapod::FixedStep(double, double h, Eigen::VectorXd& x) const {
  if (continuous_) return false;  // plain Euler on the continuous forces
  // update_acceleration and update_velocity: from the held forces.
  Vector3d angular;
  const Vector3d linear = Acceleration(x, force_, moment_, angular);
  x.segment<3>(12) += h * linear;
  x.segment<3>(15) += h * angular;
  // update_H_matrix: H ← H·T(dt·ω, dt·v) with the new velocities.
  const Vector3d v = x.segment<3>(12), w = x.segment<3>(15);
  const Matrix3d r = AttitudeOf(x);
  x.segment<3>(0) += r * (h * v);
  SetAttitude(x, r * RotationZYX(h * w[2], h * w[1], h * w[0]));
  return true;
}

sim::TickReport Hexapod::ControlTick(double t, const Eigen::VectorXd& x,
                                     std::vector<sim::Event>& events) {
  sim::TickReport report;
  const Vector3d p = x.segment<3>(0);
  if (servo_) {
    const long long update = std::llround(t / params_.update_period);
    servo_tick_ = update % updates_per_servo_tick_ == 0;
    if (servo_tick_ && continuous_) restart_requested_ = true;  // V_s changes
  }
  // Only the feet touch the ground in this model (Chapter V.A): a body
  // centre below it means the drop has no physical meaning any more.
  if (p[2] > 0.0) {
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "the body centre went %.3g m below the ground", p[2]);
    report.failure = buffer;
    return report;
  }
  if (continuous_) {
    std::array<bool, kLegs> was_pinned{};
    for (int n = 0; n < kLegs; ++n)
      was_pinned[static_cast<std::size_t>(n)] = legs_[static_cast<std::size_t>(n)].pinned;
    if (CatchUpTouchdowns(t, x)) restart_requested_ = true;
    // In time order: the interval's located events, then this tick's.
    const auto flush = [&] {
      events.insert(events.end(), pending_events_.begin(), pending_events_.end());
      pending_events_.clear();
    };
    flush();
    report.failure = UpdateLegOutputs(t, x, events);
    if (!report.failure && CatchUpReleases(t, x, was_pinned)) restart_requested_ = true;
    flush();
    if (!report.failure && servo_failure_) report.failure = servo_failure_;
    return report;
  }
  force_.setZero();
  moment_.setZero();
  for (int n = 0; n < kLegs; ++n) {
    Leg& leg = legs_[static_cast<std::size_t>(n)];
    // update_legs: a free foot follows the body at the default (servo:
    // ordered) angles.
    if (!leg.pinned) {
      HoldFree(leg, x, t);
      // new_contact: below the ground, it is pinned where it is, on z = 0.
      if (leg.foot[2] > 0.0) {
        leg.pinned = true;
        leg.pin = Vector3d(leg.foot[0], leg.foot[1], 0.0);
        leg.foot = leg.pin;
        events.push_back({t, "touchdown", n + 1, leg.pin[0]});
      } else {
        if (servo_) TickFreeServos(leg, t);
        continue;
      }
    }
    std::string why;
    const auto pinned = PinnedAtTick(leg, x, t, &why, events);
    if (!pinned) {
      report.failure = "leg " + std::to_string(n + 1) + ": " + why;
      return report;
    }
    const Vector3d& f = pinned->force_body;
    const Vector3d& f_world = pinned->force_world;
    const Vector3d& foot_body = pinned->foot_body;
    // still_in_contact: a force pulling the body down releases the foot.
    if (f_world[2] > 0.0) {
      leg.pinned = false;
      leg.theta = StanceAt(leg, t);
      leg.torque.setZero();
      leg.force_world.setZero();
      events.push_back({t, "release", n + 1, f_world[2]});
      continue;
    }
    leg.theta = pinned->theta;
    leg.torque = pinned->torque;
    leg.force_world = f_world;
    leg.foot = leg.pin;
    force_ += f;
    moment_ += foot_body.cross(f);
  }
  if (servo_failure_) report.failure = servo_failure_;
  return report;
}

std::optional<Hexapod::PinnedLeg> Hexapod::Kinematics(const Leg& leg, const Eigen::VectorXd& x,
                                                      std::string* why) const {
  const Matrix3d r = AttitudeOf(x);
  const Vector3d p = x.segment<3>(0), v = x.segment<3>(12), w = x.segment<3>(15);
  // The pinned foot in the body frame, the joint angles that reach it.
  PinnedLeg out;
  out.foot_body = r.transpose() * (leg.pin - p);
  const auto theta = InverseKinematics(leg.geometry, out.foot_body, why);
  if (!theta) return std::nullopt;
  out.jacobian = Jacobian(leg.geometry, *theta);
  const double det = out.jacobian.determinant();
  if (!(std::abs(det) > 1e-9)) {
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "singular Jacobian (det %.3g)", det);
    *why = buffer;
    return std::nullopt;
  }
  // Joint rates from the foot's velocity relative to the body (eq 5.22).
  const Vector3d foot_rate =
      omega_cross_r_ ? Vector3d(-(v + w.cross(out.foot_body))) : Vector3d(-v);
  out.rates = out.jacobian.inverse() * foot_rate;
  out.theta = *theta;
  return out;
}

void Hexapod::Load(const Leg& leg, const Eigen::VectorXd& x, PinnedLeg& out) const {
  if (servo_) {
    for (int j = 0; j < 3; ++j) {
      out.torque[j] =
          servos_[static_cast<std::size_t>(3 * leg.index + j)].JointTorque(out.rates[j]);
    }
  } else {
    out.torque =
        -springs_->stiffness * (out.theta - default_angles_) - springs_->damping * out.rates;
  }
  out.force_body = -(out.jacobian.transpose().inverse() * out.torque);
  out.force_world = AttitudeOf(x) * out.force_body;
}

std::optional<Hexapod::PinnedLeg> Hexapod::Pinned(const Leg& leg, const Eigen::VectorXd& x,
                                                  std::string* why) const {
  auto out = Kinematics(leg, x, why);
  if (out) Load(leg, x, *out);
  return out;
}

std::optional<Hexapod::PinnedLeg> Hexapod::PinnedAtTick(const Leg& leg, const Eigen::VectorXd& x,
                                                        double t, std::string* why,
                                                        std::vector<sim::Event>& events) {
  auto out = Kinematics(leg, x, why);
  if (!out) return out;
  if (servo_) {
    const Vector3d ordered = StanceAt(leg, t);
    for (int j = 0; j < 3; ++j)
      TickServo(leg, j, ordered[j], out->theta[j], out->rates[j], t, events);
  }
  Load(leg, x, *out);
  return out;
}

void Hexapod::TickFreeServos(const Leg& leg, double t) {
  if (!servo_tick_) return;
  const Vector3d rates = orders_->RateAt(leg.index, t);
  for (int j = 0; j < 3; ++j) {
    const auto k = static_cast<std::size_t>(3 * leg.index + j);
    servos_[k].Follow(rates[j]);
    overflowed_[k] = false;
  }
}

void Hexapod::TickServo(const Leg& leg, int joint, double ordered, double theta, double rate,
                        double t, std::vector<sim::Event>& events) {
  if (!servo_tick_) return;  // between the drivers' samples V_s is held
  const auto k = static_cast<std::size_t>(3 * leg.index + joint);
  ServoActuator& servo = servos_[k];
  const bool overflow = servo.Tick(ordered, theta, rate);
  if (overflow && !overflowed_[k]) {
    events.push_back({t, "counter_overflow", 10 * (leg.index + 1) + joint + 1, servo.raw_count()});
    if (servo_->overflow_fails && !servo_failure_) {
      char buffer[160];
      std::snprintf(buffer, sizeof(buffer),
                    "leg %d joint %d: pulse counter overflow (%.0f pulses, range +-%.0f) at t = "
                    "%.6g s",
                    leg.index + 1, joint + 1, servo.raw_count(), servo_->counter_limit, t);
      servo_failure_ = buffer;
    }
  }
  overflowed_[k] = overflow;
}

void Hexapod::HoldFree(Leg& leg, const Eigen::VectorXd& x, double t) const {
  leg.theta = StanceAt(leg, t);
  leg.torque.setZero();
  leg.force_world.setZero();
  leg.foot = FreeFoot(leg, x, t);
}

Vector3d Hexapod::FreeFoot(const Leg& leg, const Eigen::VectorXd& x, double t) const {
  return x.segment<3>(0) + AttitudeOf(x) * ForwardKinematics(leg.geometry, StanceAt(leg, t));
}

void Hexapod::GuardDirections(int* directions) const {
  for (int n = 0; n < kLegs; ++n) directions[n] = +1;
}

void Hexapod::Guards(double t, const Eigen::VectorXd& x, double* g) const {
  for (int n = 0; n < kLegs; ++n) {
    const Leg& leg = legs_[static_cast<std::size_t>(n)];
    if (!leg.pinned) {
      g[n] = FreeFoot(leg, x, t)[2];  // > 0: below the ground
      continue;
    }
    std::string why;
    const auto pinned = Pinned(leg, x, &why);
    // Out of reach: no sign change to locate (the tick reports it).
    g[n] = pinned ? pinned->force_world[2] : -1.0;  // > 0: pulling down
  }
}

void Hexapod::Touchdown(Leg& leg, int n, double t, const Eigen::VectorXd& x) {
  const Vector3d foot = FreeFoot(leg, x, t);
  leg.pinned = true;
  leg.pin = Vector3d(foot[0], foot[1], 0.0);
  pending_events_.push_back({t, "touchdown", n + 1, leg.pin[0]});
}

void Hexapod::Release(Leg& leg, int n, double t, double vertical_force) {
  leg.pinned = false;
  pending_events_.push_back({t, "release", n + 1, vertical_force});
}

bool Hexapod::OnGuard(int guard, double t, Eigen::VectorXd& x) {
  Leg& leg = legs_[static_cast<std::size_t>(guard)];
  if (!leg.pinned) {
    Touchdown(leg, guard, t, x);
    return true;
  }
  std::string why;
  const auto pinned = Pinned(leg, x, &why);
  Release(leg, guard, t, pinned ? pinned->force_world[2] : 0.0);
  return true;
}

bool Hexapod::CatchUpTouchdowns(double t, const Eigen::VectorXd& x) {
  bool changed = false;
  for (int n = 0; n < kLegs; ++n) {
    Leg& leg = legs_[static_cast<std::size_t>(n)];
    // A free foot on or below the ground touches down (the listing's test
    // is z > 0; at z = 0 exactly, a foot that starts on the ground, the
    // crossing lies at the start where no root function can see it).
    if (!leg.pinned && FreeFoot(leg, x, t)[2] >= 0.0) {
      Touchdown(leg, n, t, x);
      changed = true;
    }
  }
  return changed;
}

bool Hexapod::CatchUpReleases(double t, const Eigen::VectorXd& x,
                              const std::array<bool, kLegs>& was_pinned) {
  bool changed = false;
  for (int n = 0; n < kLegs; ++n) {
    Leg& leg = legs_[static_cast<std::size_t>(n)];
    // A foot pinned since before this tick that pulls (its force from
    // UpdateLegOutputs, at this state) and that no root saw: released now.
    if (!leg.pinned || !was_pinned[static_cast<std::size_t>(n)] || !(leg.force_world[2] > 0.0)) {
      continue;
    }
    Release(leg, n, t, leg.force_world[2]);
    HoldFree(leg, x, t);
    changed = true;
  }
  return changed;
}

void Hexapod::AfterFixedStep(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after) {
  if (!continuous_) return;
  // What a root finder would see: a guard that went from <= 0 to > 0 in
  // this step (a foot released below the ground waits for the tick, as it
  // does under CVODE, whose guard never crosses there).
  double g_before[kLegs], g_after[kLegs];
  Guards(t, before, g_before);
  Guards(t, after, g_after);
  for (int n = 0; n < kLegs; ++n) {
    if (g_before[n] <= 0.0 && g_after[n] > 0.0) OnGuard(n, t, after);
  }
}

std::optional<std::string> Hexapod::UpdateLegOutputs(double t, const Eigen::VectorXd& x,
                                                     std::vector<sim::Event>& events) {
  for (int n = 0; n < kLegs; ++n) {
    Leg& leg = legs_[static_cast<std::size_t>(n)];
    if (!leg.pinned) {
      HoldFree(leg, x, t);
      if (servo_) TickFreeServos(leg, t);
      continue;
    }
    std::string why;
    const auto pinned = PinnedAtTick(leg, x, t, &why, events);
    if (!pinned) return "leg " + std::to_string(n + 1) + ": " + why;
    leg.theta = pinned->theta;
    leg.torque = pinned->torque;
    leg.force_world = pinned->force_world;
    leg.foot = leg.pin;
  }
  return std::nullopt;
}

void Hexapod::Outputs(double t, const Eigen::VectorXd& x, double* y) const {
  const Matrix3d r = AttitudeOf(x);
  const Vector3d rpy = RollPitchYaw(r);
  y[0] = x[0];
  y[1] = x[1];
  y[2] = x[2];
  y[3] = -x[2];
  y[4] = rpy[0];
  y[5] = rpy[1];
  y[6] = rpy[2];
  for (int i = 0; i < 6; ++i) y[7 + i] = x[12 + i];
  int k = 13;
  for (const Leg& leg : legs_) {
    y[k++] = leg.pinned ? 1.0 : 0.0;
    for (int i = 0; i < 3; ++i) y[k++] = leg.foot[i];
    for (int i = 0; i < 3; ++i) y[k++] = leg.force_world[i];
    for (int i = 0; i < 3; ++i) y[k++] = leg.theta[i];
    for (int i = 0; i < 3; ++i) y[k++] = leg.torque[i];
  }
  if (!servo_) return;
  for (const Leg& leg : legs_) {
    const Vector3d ordered = StanceAt(leg, t);
    for (int j = 0; j < 3; ++j) {
      const ServoActuator& servo = servos_[static_cast<std::size_t>(3 * leg.index + j)];
      // The current and torque at the tick's joint rate (the saved current).
      y[k++] = ordered[j];
      y[k++] = servo.count();
      y[k++] = servo.source_voltage();
      y[k++] = servo.saved_current();
      y[k++] = servo.saved_current() * servo_->Joint(j).motor.torque_constant;
    }
  }
}

double Hexapod::Energy(const Eigen::VectorXd& x) const {
  const Vector3d v = x.segment<3>(12), w = x.segment<3>(15);
  double energy = 0.5 * params_.body.mass * v.squaredNorm() +
                  0.5 * (inertia_.array() * w.array().square()).sum() -
                  params_.body.mass * params_.gravity * x[2];
  for (const Leg& leg : legs_) {
    if (leg.pinned && springs_) {
      energy += 0.5 * springs_->stiffness * (leg.theta - default_angles_).squaredNorm();
    }
  }
  return energy;
}

std::optional<double> Hexapod::EnergyBound(const Eigen::VectorXd& initial) const {
  return Energy(initial) + 10.0 * params_.body.mass * params_.gravity;
}

std::unique_ptr<sim::MetricsObserver> Hexapod::MakeMetricsObserver(
    const sim::MetricsSettings& settings) const {
  return std::make_unique<HexapodMetrics>(*this, settings.settling_tolerance);
}

}  // namespace aquasim::hexapod
