// Cross-field validation of the joint-actuator parameters and the
// reflection of the load to the motor shaft (eqs 4.22-4.24).
#include "models/joint_actuator/joint_actuator_params.h"

#include <cmath>
#include <numbers>

#include "common/errors.h"

namespace aquasim::joint_actuator {

void JointActuatorParams::Validate() const {
  // Eq 4.27's drop grows fastest at V_s = 0, with slope V_bd,max·ln2/V_bd,half;
  // above 1 the drop would exceed the source voltage and reverse V_a.
  const double slope = motor.brush_drop_max * std::numbers::ln2 / motor.brush_drop_half_voltage;
  if (slope > 1.0) {
    throw InvalidParameter("motor.brush_drop_max",
                           "brush drop would exceed the source voltage at low voltage "
                           "(brush_drop_max*ln2/brush_drop_half_voltage = " +
                               std::to_string(slope) + " > 1)");
  }
  // The analog current loop V = clip(u + G_i·I_a(V)) has one solution only
  // if its slope G_i/R_a stays below 1 (docs/model.md, "Continuous controller").
  if (controller == ControllerForm::kContinuous &&
      driver.current_gain >= motor.armature_resistance) {
    throw InvalidParameter("driver.current_gain",
                           "the continuous controller needs current_gain < "
                           "motor.armature_resistance (the current loop's gain G_i/R_a = " +
                               std::to_string(driver.current_gain / motor.armature_resistance) +
                               " must be below 1 for the driver voltage to be unique)");
  }
}

ReflectedLoad ReflectToMotor(const MotorParams& motor, const GearParams& gear,
                             const LoadParams& load) {
  const double n = gear.ratio;
  const double viscous_divisor =
      gear.viscous_reflection == ViscousReflection::kPhysical ? n * n : n;
  return ReflectedLoad{
      .inertia = motor.inertia + load.inertia / (n * n),
      .coulomb_friction = motor.coulomb_friction + load.coulomb_friction / n,
      .viscous_friction = motor.viscous_friction + load.viscous_friction / viscous_divisor,
  };
}

}  // namespace aquasim::joint_actuator
