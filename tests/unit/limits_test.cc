// The servo robot's limits pinned at their boundaries from both sides, each
// against a value computed by hand from the parameters: the pulse counter
// at ±counter_limit and one pulse past it, the driver's voltage clip one
// pulse either side of where the error term alone reaches it, the F/V
// converter's clip, the trajectory's angle limits, and the rotor inertia
// reflected to the joint from each place it can be given (`at:`), and a
// leg's reach (|l2 − l3| to l2 + l3 from joint 2).
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "common/units.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/servo_actuator.h"
#include "models/hexapod/servo_joints.h"

namespace aquasim::hexapod {
namespace {

// The joint angle [rad] that leaves `pulses` between an order of 0 and it.
double AngleFor(const ServoActuator& actuator, double pulses) {
  return -pulses / actuator.pulses_per_rad();
}

TEST(Limits, TheCounterOverflowsOnePulsePastItsLimitNotAtIt) {
  const ServoJoints joints;
  ASSERT_EQ(joints.counter_limit, 6144.0);
  for (int j = 0; j < 3; ++j) {
    const ServoActuator actuator(joints, j);
    // Motor pulses per joint radian by hand: 100 a motor turn through the
    // harmonic and bevel gears.
    const double by_hand =
        100.0 * joints.Joint(j).harmonic_ratio * joints.Joint(j).bevel_ratio / (2.0 * units::kPi);
    ASSERT_NEAR(actuator.pulses_per_rad(), by_hand, 1e-12 * by_hand);
    for (const double sign : {1.0, -1.0}) {
      ServoState s{};
      EXPECT_FALSE(actuator.Tick(s, 0.0, AngleFor(actuator, sign * 6143.0), 0.0)) << j;
      EXPECT_NEAR(s.count, sign * 6143.0, 1e-6);
      EXPECT_TRUE(actuator.Tick(s, 0.0, AngleFor(actuator, sign * 6145.0), 0.0)) << j;
      EXPECT_EQ(s.count, sign * 6144.0);  // saturated at the limit
      EXPECT_NEAR(s.raw_count, sign * 6145.0, 1e-6);
    }
  }
}

TEST(Limits, TheDriverClipsOnePulseBeyondWhereItsErrorTermReachesSeventyFiveVolts) {
  const ServoJoints joints;
  for (int j = 0; j < 3; ++j) {
    const ServoActuator actuator(joints, j);
    const ServoJointParams& p = joints.Joint(j);
    // At rest, no saved current: V_s = K_e · count · (10 V / 6144 pulses).
    const double at_clip = 75.0 / (p.error_gain * 10.0 / 6144.0);
    const double below = std::floor(at_clip - 1e-9), above = std::ceil(at_clip + 1e-9);
    for (const double sign : {1.0, -1.0}) {
      ServoState s{};
      actuator.Tick(s, 0.0, AngleFor(actuator, sign * below), 0.0);
      EXPECT_FALSE(s.clipped) << j;
      EXPECT_NEAR(s.source_voltage, sign * p.error_gain * below * 10.0 / 6144.0, 1e-9);
      s = ServoState{};
      actuator.Tick(s, 0.0, AngleFor(actuator, sign * above), 0.0);
      EXPECT_TRUE(s.clipped) << j;
      EXPECT_EQ(s.source_voltage, sign * 75.0);
    }
  }
}

TEST(Limits, TheFvConverterClipsAtTenVolts) {
  const ServoJoints joints;
  for (int j = 0; j < 3; ++j) {
    const ServoActuator actuator(joints, j);
    const ServoJointParams& p = joints.Joint(j);
    // 3 V per 1000 motor RPM; the motor turns TotalRatio times the joint.
    const double volts_per_rad_s = 3.0 / 1000.0 * p.TotalRatio() * 30.0 / units::kPi;
    const double at_clip = 10.0 / volts_per_rad_s;  // joint rate [rad/s]
    for (const double sign : {1.0, -1.0}) {
      ServoState s{};
      actuator.Tick(s, 0.0, 0.0, sign * 0.99 * at_clip);
      EXPECT_NEAR(s.source_voltage, -sign * p.velocity_gain * 9.9, 1e-9) << j;
      s = ServoState{};
      actuator.Tick(s, 0.0, 0.0, sign * 1.01 * at_clip);
      EXPECT_NEAR(s.source_voltage, -sign * p.velocity_gain * 10.0, 1e-9) << j;
    }
  }
}

// A trajectory of one keyframe ordering the shoulder `degrees`, the knees
// midway between their limits.
ServoJoints ShoulderAt(double degrees) {
  ServoJoints joints;
  joints.trajectory.times = {1.0};
  joints.trajectory.theta1_deg = {degrees};
  joints.trajectory.theta2_deg = {0.5 * (joints.knee1.min_angle_deg + joints.knee1.max_angle_deg)};
  joints.trajectory.theta3_deg = {0.5 * (joints.knee2.min_angle_deg + joints.knee2.max_angle_deg)};
  return joints;
}

TEST(Limits, AKeyframeAtAnAngleLimitIsAcceptedAndOnePastItRefused) {
  const ServoJoints joints;
  const double max = joints.shoulder.max_angle_deg, min = joints.shoulder.min_angle_deg;
  ASSERT_EQ(max, 60.0);
  EXPECT_NO_THROW(ShoulderAt(max).Validate(0.001));
  EXPECT_NO_THROW(ShoulderAt(min).Validate(0.001));
  EXPECT_THROW(ShoulderAt(max + 1e-9).Validate(0.001), InvalidParameter);
  EXPECT_THROW(ShoulderAt(min - 1e-9).Validate(0.001), InvalidParameter);
}

TEST(Limits, RotorInertiaReflectsByTheSquareOfTheGearsInBetween) {
  ServoJoints joints;
  // The gears: shoulder 161:1 harmonic; knee1 160:1 and 3:1 bevel; knee2
  // 160:1 and 2:1 bevel.
  ASSERT_EQ(joints.knee1.harmonic_ratio, 160.0);
  ASSERT_EQ(joints.knee1.bevel_ratio, 3.0);
  ASSERT_EQ(joints.knee2.bevel_ratio, 2.0);
  RotorInertiaParams rotors;
  rotors.shoulder = 2e-4;
  rotors.knee1 = 1e-4;
  rotors.knee2 = 3e-4;
  rotors.scale = 2.0;
  struct Case {
    InertiaAt at;
    double shoulder, knee1, knee2;  // by hand [kg·m²]
  };
  const Case cases[] = {
      {InertiaAt::kJoint, 4e-4, 2e-4, 6e-4},
      {InertiaAt::kHarmonic, 4e-4, 2e-4 * 9.0, 6e-4 * 4.0},
      {InertiaAt::kMotor, 4e-4 * 161.0 * 161.0, 2e-4 * 480.0 * 480.0, 6e-4 * 320.0 * 320.0},
  };
  for (const Case& c : cases) {
    rotors.at = c.at;
    joints.rotor_inertia = rotors;
    const double expected[3] = {c.shoulder, c.knee1, c.knee2};
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(joints.JointRotorInertia(j), expected[j], 1e-12 * expected[j])
          << "at " << static_cast<int>(c.at) << " joint " << j + 1;
    }
  }
}

TEST(Limits, AFootJustWithinTheLegsReachSolvesAndJustBeyondItDoesNot) {
  // The thesis's leg: joint 2 is l0 + l1 = 0.575 m out along the leg's
  // axis; the thigh 0.52 m and the shank 1.02 m reach 0.50 to 1.54 m.
  const LegGeometry leg(0.0, 0.375, 0.20, 0.52, 1.02);
  for (const double reach : {1.54, 0.50}) {
    for (const double down : {0.0, 0.4 * reach}) {  // straight out, and reaching down
      const double out = std::sqrt(reach * reach - down * down);
      const auto foot = [&](double factor) {
        return Eigen::Vector3d(0.575 + factor * out, 0.0, factor * down);
      };
      std::string why;
      const double inside = reach > 1.0 ? 1.0 - 1e-9 : 1.0 + 1e-9;
      const double outside = reach > 1.0 ? 1.0 + 1e-9 : 1.0 - 1e-9;
      const auto solved = InverseKinematics(leg, foot(inside), &why);
      ASSERT_TRUE(solved) << reach << " " << down << ": " << why;
      EXPECT_LT((ForwardKinematics(leg, *solved) - foot(inside)).norm(), 1e-6);
      EXPECT_FALSE(InverseKinematics(leg, foot(outside), &why)) << reach << " " << down;
      EXPECT_NE(why.find("foot out of reach"), std::string::npos) << why;
    }
  }
}

}  // namespace
}  // namespace aquasim::hexapod
