// The servo hexapod's joint actuator alone (servo_actuator.h) and the
// drop-test metrics' warnings (hexapod_metrics.h), against closed forms:
// a free joint's top rate balances the motor's torque at the clip against
// its friction; a free joint follows its orders below the clip and turns at
// that rate beyond it; five contact changes of one foot within 0.1 s are
// chatter, four are not.
#include "models/hexapod/servo_actuator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "models/hexapod/hexapod.h"
#include "models/hexapod/hexapod_metrics.h"
#include "models/joint_actuator/brush_drop.h"
#include "sim/signal_layout.h"

namespace aquasim::hexapod {
namespace {

joint_actuator::MotorParams Brushes(const ServoMotorParams& m) {
  joint_actuator::MotorParams brush;
  brush.brush_drop_max = m.brush_drop_max;
  brush.brush_drop_half_voltage = m.brush_drop_half_voltage;
  return brush;
}

TEST(ServoActuator, TheTopRateBalancesTheClippedMotorAgainstItsFriction) {
  const ServoJoints joints;
  // The rates a saturated free joint turns at, measured in walks: shoulder,
  // knee1, knee2 (the spec sheet's no-load 25 RPM less its friction).
  const double measured[3] = {2.18, 0.719, 1.079};
  for (int j = 0; j < 3; ++j) {
    const ServoJointParams& p = joints.Joint(j);
    const ServoMotorParams& m = p.motor;
    const ServoActuator actuator(joints, j);
    for (const double direction : {1.0, -1.0}) {
      const double rate = actuator.TopRate(direction);
      EXPECT_EQ(std::signbit(rate), std::signbit(direction));
      // K_t·(V_a(±75) − K_b·ω_h)/R_a = Fv·ω_h + Fc·sgn(ω_h) beyond ω_ε.
      const double speed = p.bevel_ratio * rate;
      const double applied = joint_actuator::AppliedVoltage(
          Brushes(m), std::copysign(joints.voltage_limit, direction));
      const double developed =
          m.torque_constant * (applied - m.BackEmf() * speed) / m.armature_resistance;
      const double friction =
          m.ViscousFriction() * speed + std::copysign(m.CoulombFriction(), speed);
      EXPECT_NEAR(developed, friction, 1e-12 * std::abs(friction)) << "joint " << j + 1;
      EXPECT_NEAR(std::abs(rate), measured[j], 0.005) << "joint " << j + 1;
    }
  }
}

TEST(ServoActuator, AFreeLegFollowsBelowTheClipAndTurnsAtItsTopRateBeyondIt) {
  const ServoJoints joints;
  const std::array<ServoActuator, 3> types{ServoActuator(joints, 0), ServoActuator(joints, 1),
                                           ServoActuator(joints, 2)};
  std::array<ServoState, 3> states{};
  const std::array<ServoState*, 3> pointers{&states[0], &states[1], &states[2]};
  // Half the top rates: followed, the drivers within their clip, and the
  // motors' torque exactly their friction (no load on a massless leg).
  const Eigen::Vector3d slow(0.5 * types[0].TopRate(1), -0.5 * types[1].TopRate(-1),
                             0.5 * types[2].TopRate(1));
  const Eigen::Vector3d followed =
      ServoActuator::FollowLeg(types, pointers, slow, Eigen::Vector3d::Zero());
  EXPECT_EQ(followed, slow);
  for (int j = 0; j < 3; ++j) {
    EXPECT_FALSE(states[static_cast<std::size_t>(j)].clipped);
    EXPECT_LT(std::abs(states[static_cast<std::size_t>(j)].source_voltage), joints.voltage_limit);
    EXPECT_NEAR(types[static_cast<std::size_t>(j)].JointTorque(states[static_cast<std::size_t>(j)],
                                                               slow[j]),
                0.0, 1e-9);
  }
  // Knee 1 asked for twice its top rate, lagging 0.01 rad: it turns at its
  // top rate with its driver at the clip, the lag's pulses in its count.
  const Eigen::Vector3d fast(slow[0], 2.0 * types[1].TopRate(1), slow[2]);
  const Eigen::Vector3d lag(0.0, 0.01, 0.0);
  const Eigen::Vector3d turned = ServoActuator::FollowLeg(types, pointers, fast, lag);
  EXPECT_EQ(turned[0], fast[0]);
  EXPECT_EQ(turned[1], types[1].TopRate(1));
  EXPECT_TRUE(states[1].clipped);
  EXPECT_EQ(states[1].source_voltage, joints.voltage_limit);
  EXPECT_NEAR(types[1].JointTorque(states[1], turned[1]), 0.0, 1e-9);
  ServoState on_track{};
  std::array<ServoState*, 3> again{&states[0], &on_track, &states[2]};
  ServoActuator::FollowLeg(types, again, fast, Eigen::Vector3d::Zero());
  EXPECT_NEAR(states[1].raw_count - on_track.raw_count, 0.01 * types[1].pulses_per_rad(), 1e-9);
}

// The drop-test metrics of a servo robot fed `changes` contact changes of
// leg 1, `gap` apart, from t = 1 s.
std::vector<std::string> WarningsOf(int changes, double gap) {
  HexapodParams params;
  params.joints = ServoJoints{};
  const Hexapod model(params);
  const auto observer = model.MakeMetricsObserver();
  std::vector<double> y(model.Channels().size(), 0.0);
  for (int n = 1; n <= 6; ++n) {
    y[static_cast<std::size_t>(
        *sim::FindSignal(model.Channels(), "leg" + std::to_string(n) + "_contact"))] = 1.0;
  }
  int done = 0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = 0.001 * k;
    std::vector<sim::Event> events;
    if (k == 1) events.push_back(sim::Event::Touchdown(t, 1, 0.0));
    if (done < changes && t >= 1.0 + done * gap - 1e-12) {
      events.push_back(done % 2 == 0 ? sim::Event::Release(t, 1, 1.0)
                                     : sim::Event::Touchdown(t, 1, 0.0));
      ++done;
    }
    observer->OnTick(t, y.data(), events.data(), events.size());
  }
  return observer->Finish().warnings;
}

TEST(HexapodWarnings, FiveContactChangesOfAFootWithinATenthOfASecondAreChatter) {
  // 5 changes 20 ms apart span 80 ms (the first touchdown is long before).
  const std::vector<std::string> chatter = WarningsOf(5, 0.02);
  ASSERT_EQ(chatter.size(), 1u);
  EXPECT_NE(chatter[0].find("chatter: leg 1 changed contact 5 times within 0.1 s"),
            std::string::npos)
      << chatter[0];
  // The same spread over 0.104 s, or one change fewer: no chatter.
  EXPECT_TRUE(WarningsOf(5, 0.026).empty());
  EXPECT_TRUE(WarningsOf(4, 0.02).empty());
}

}  // namespace
}  // namespace aquasim::hexapod
