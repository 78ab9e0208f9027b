// Friction with stick/slip (eqs 4.9-4.12) and the fixed-step stick rule.
#include "models/joint_actuator/friction.h"

#include <gtest/gtest.h>

#include "models/joint_actuator/joint_actuator_params.h"

namespace aquasim::joint_actuator {
namespace {

const Friction kFriction{0.008, 0.001};

TEST(Friction, MovingShaftLosesCoulombPlusViscous) {
  EXPECT_DOUBLE_EQ(FrictionLoss(kFriction, 10.0, 0.0), 0.001 * 10.0 + 0.008);
  EXPECT_DOUBLE_EQ(FrictionLoss(kFriction, -10.0, 5.0), -0.001 * 10.0 - 0.008);
}

TEST(Friction, RestingShaftHeldBelowCoulomb) {
  // |τ| ≤ Fc: the loss cancels the torque, so ω̇ = 0.
  EXPECT_DOUBLE_EQ(FrictionLoss(kFriction, 0.0, 0.005), 0.005);
  EXPECT_DOUBLE_EQ(FrictionLoss(kFriction, 0.0, -0.008), -0.008);
  // |τ| > Fc: break-away, the loss is Fc against the torque.
  EXPECT_DOUBLE_EQ(FrictionLoss(kFriction, 0.0, 0.02), 0.008);
  EXPECT_DOUBLE_EQ(FrictionLoss(kFriction, 0.0, -0.02), -0.008);
}

TEST(Friction, StickRuleStopsAReversalFrictionCanHold) {
  EXPECT_EQ(StickRule(kFriction, 0.1, -0.05, 0.003), 0.0);
  EXPECT_EQ(StickRule(kFriction, -0.1, 0.05, -0.008), 0.0);
  // A torque beyond Fc really reverses the shaft.
  EXPECT_EQ(StickRule(kFriction, 0.1, -0.05, -0.02), -0.05);
  // No reversal: untouched.
  EXPECT_EQ(StickRule(kFriction, 0.1, 0.05, 0.0), 0.05);
}

TEST(GearReflection, PhysicalAndListingForms) {
  const MotorParams motor;
  GearParams gear;  // n = 200
  const LoadParams load;
  const ReflectedLoad physical = ReflectToMotor(motor, gear, load);
  EXPECT_DOUBLE_EQ(physical.inertia, 0.0005 + 5.0 / (200.0 * 200.0));
  EXPECT_DOUBLE_EQ(physical.coulomb_friction, 0.0075 + 0.1 / 200.0);
  EXPECT_DOUBLE_EQ(physical.viscous_friction, 0.00004 + 0.02 / (200.0 * 200.0));
  gear.viscous_reflection = ViscousReflection::kListing;
  const ReflectedLoad listing = ReflectToMotor(motor, gear, load);
  EXPECT_DOUBLE_EQ(listing.viscous_friction, 0.00004 + 0.02 / 200.0);
  EXPECT_DOUBLE_EQ(listing.inertia, physical.inertia);
  EXPECT_DOUBLE_EQ(listing.coulomb_friction, physical.coulomb_friction);
}

}  // namespace
}  // namespace aquasim::joint_actuator
