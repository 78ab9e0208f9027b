// Aquarobot hexapod hybrid model (see hexapod.h).
#include "models/hexapod/hexapod.h"

#include <cmath>
#include <cstdio>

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
    : params_(params), joints_(std::get<SpringDamperJoints>(params.joints)) {
  const auto& l = params.legs;
  default_angles_ = Vector3d(l.theta1_deg, l.theta2_deg, l.theta3_deg) * units::kRadPerDeg;
  inertia_ = Vector3d(params.Ixx(), params.Ixx(), params.Izz());
  for (int i = 0; i < kLegs; ++i) {
    legs_[static_cast<std::size_t>(i)].geometry =
        LegGeometry{i * units::kPi / 3.0, l.l0, l.l1, l.l2, l.l3};
    legs_[static_cast<std::size_t>(i)].theta = default_angles_;
  }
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
  return x;
}

std::vector<std::string> Hexapod::StateNames() const {
  return {"x",   "y",   "z",   "R00", "R01", "R02", "R10", "R11", "R12",
          "R20", "R21", "R22", "u",   "v",   "w",   "p",   "q",   "r"};
}

Vector3d Hexapod::Acceleration(const Eigen::VectorXd& x, Vector3d& angular) const {
  const Matrix3d r = AttitudeOf(x);
  const Vector3d v = x.segment<3>(12), w = x.segment<3>(15);
  // Eqs 2.1-2.3: v̇ = −ω×v + F/m + g·Rᵀe3 (e3: world down).
  const Vector3d down = r.row(2).transpose();
  const Vector3d linear = -w.cross(v) + force_ / params_.body.mass + params_.gravity * down;
  // Eqs 2.4-2.6 (Euler's equations, principal axes).
  angular = Vector3d(((inertia_[1] - inertia_[2]) * w[1] * w[2] + moment_[0]) / inertia_[0],
                     ((inertia_[2] - inertia_[0]) * w[2] * w[0] + moment_[1]) / inertia_[1],
                     ((inertia_[0] - inertia_[1]) * w[0] * w[1] + moment_[2]) / inertia_[2]);
  return linear;
}

void Hexapod::Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const {
  const Matrix3d r = AttitudeOf(x);
  const Vector3d v = x.segment<3>(12), w = x.segment<3>(15);
  Vector3d angular;
  const Vector3d linear = Acceleration(x, angular);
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
  Vector3d c0 = r.col(0).normalized();
  Vector3d c1 = (r.col(1) - c0.dot(r.col(1)) * c0).normalized();
  r.col(0) = c0;
  r.col(1) = c1;
  r.col(2) = c0.cross(c1);
  SetAttitude(x, r);
}

bool Hexapod::FixedStep(double, double h, Eigen::VectorXd& x) const {
  // update_acceleration and update_velocity: from the held forces.
  Vector3d angular;
  const Vector3d linear = Acceleration(x, angular);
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
  const Matrix3d r = AttitudeOf(x);
  const Vector3d p = x.segment<3>(0), v = x.segment<3>(12), w = x.segment<3>(15);
  // Only the feet touch the ground in this model (Chapter V.A): a body
  // centre below it means the drop has no physical meaning any more.
  if (p[2] > 0.0) {
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "the body centre went %.3g m below the ground", p[2]);
    report.failure = buffer;
    return report;
  }
  force_.setZero();
  moment_.setZero();
  for (int n = 0; n < kLegs; ++n) {
    Leg& leg = legs_[static_cast<std::size_t>(n)];
    // update_legs: a free foot follows the body at the default angles.
    if (!leg.pinned) {
      leg.theta = default_angles_;
      leg.torque.setZero();
      leg.force_world.setZero();
      leg.foot = p + r * ForwardKinematics(leg.geometry, default_angles_);
      // new_contact: below the ground, it is pinned where it is, on z = 0.
      if (leg.foot[2] > 0.0) {
        leg.pinned = true;
        leg.pin = Vector3d(leg.foot[0], leg.foot[1], 0.0);
        leg.foot = leg.pin;
        events.push_back({t, "touchdown", n + 1, leg.pin[0]});
      } else {
        continue;
      }
    }
    // The pinned foot in the body frame, the joint angles that reach it.
    const Vector3d foot_body = r.transpose() * (leg.pin - p);
    std::string why;
    const auto theta = InverseKinematics(leg.geometry, foot_body, &why);
    if (!theta) {
      report.failure = "leg " + std::to_string(n + 1) + ": " + why;
      return report;
    }
    const Matrix3d jacobian = Jacobian(leg.geometry, *theta);
    const double det = jacobian.determinant();
    if (!(std::abs(det) > 1e-9)) {
      char buffer[96];
      std::snprintf(buffer, sizeof(buffer), "leg %d: singular Jacobian (det %.3g)", n + 1, det);
      report.failure = buffer;
      return report;
    }
    // Joint rates from the foot's velocity relative to the body (eq 5.22).
    const Vector3d foot_rate =
        joints_.omega_cross_r ? Vector3d(-(v + w.cross(foot_body))) : Vector3d(-v);
    const Vector3d rates = jacobian.inverse() * foot_rate;
    const Vector3d torque =
        -joints_.stiffness * (*theta - default_angles_) - joints_.damping * rates;
    const Vector3d f = -(jacobian.transpose().inverse() * torque);
    const Vector3d f_world = r * f;
    // still_in_contact: a force pulling the body down releases the foot.
    if (f_world[2] > 0.0) {
      leg.pinned = false;
      leg.theta = default_angles_;
      leg.torque.setZero();
      leg.force_world.setZero();
      events.push_back({t, "release", n + 1, f_world[2]});
      continue;
    }
    leg.theta = *theta;
    leg.torque = torque;
    leg.force_world = f_world;
    leg.foot = leg.pin;
    force_ += f;
    moment_ += foot_body.cross(f);
  }
  return report;
}

void Hexapod::Outputs(double, const Eigen::VectorXd& x, double* y) const {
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
}

double Hexapod::Energy(const Eigen::VectorXd& x) const {
  const Vector3d v = x.segment<3>(12), w = x.segment<3>(15);
  double energy = 0.5 * params_.body.mass * v.squaredNorm() +
                  0.5 * (inertia_.array() * w.array().square()).sum() -
                  params_.body.mass * params_.gravity * x[2];
  for (const Leg& leg : legs_) {
    if (leg.pinned) energy += 0.5 * joints_.stiffness * (leg.theta - default_angles_).squaredNorm();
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
