// Brush drop (eq 4.27) and DC motor electrics (eqs 4.6-4.7) against
// hand-computed values.
#include "models/joint_actuator/brush_drop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "models/joint_actuator/dc_motor.h"

namespace aquasim::joint_actuator {
namespace {

TEST(BrushDrop, MatchesEquation427) {
  const MotorParams motor;  // 2 V max, 3 V at half drop
  // At V_s = V_bd,half the drop is half its maximum: 1 V.
  EXPECT_DOUBLE_EQ(AppliedVoltage(motor, 3.0), 2.0);
  // At 2·V_bd,half it is 3/4 of the maximum: 1.5 V.
  EXPECT_DOUBLE_EQ(AppliedVoltage(motor, 6.0), 4.5);
  // At 75 V it is 2·(1 − 2^−25) V.
  EXPECT_DOUBLE_EQ(AppliedVoltage(motor, 75.0), 75.0 - 2.0 * (1.0 - std::pow(2.0, -25.0)));
  // Odd in V_s, and zero at zero (the listing's `zerop` branch).
  EXPECT_DOUBLE_EQ(AppliedVoltage(motor, -6.0), -4.5);
  EXPECT_EQ(AppliedVoltage(motor, 0.0), 0.0);
}

TEST(BrushDrop, MatchesTheListingsForm) {
  // The listing computes V_s·(1 − (V_bd,max/|V_s|)·(1 − exp(ln 0.5·|V_s|/V_bd,half))).
  const MotorParams motor;
  for (const double vs : {0.01, 0.5, 1.0, 2.5, 10.0, 40.0, -0.3, -17.0}) {
    const double listing =
        vs *
        (1.0 - (motor.brush_drop_max / std::abs(vs)) *
                   (1.0 - std::exp(std::log(0.5) * std::abs(vs) / motor.brush_drop_half_voltage)));
    EXPECT_NEAR(AppliedVoltage(motor, vs), listing, 1e-14 * std::max(1.0, std::abs(vs)))
        << "V_s = " << vs;
  }
}

TEST(DcMotor, CurrentAndTorque) {
  const MotorParams motor;  // K_b 0.255 V·s/rad, R 1 Ω, K_t 0.005 N·m/A
  EXPECT_DOUBLE_EQ(ArmatureCurrent(motor, 10.0, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(ArmatureCurrent(motor, 10.0, 20.0), 10.0 - 0.255 * 20.0);
  EXPECT_DOUBLE_EQ(DevelopedTorque(motor, 4.0), 0.02);
}

}  // namespace
}  // namespace aquasim::joint_actuator
