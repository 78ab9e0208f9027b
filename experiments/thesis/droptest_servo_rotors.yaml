# Chapter VII.B's second way, the "added mass" (docs/model.md, "Rotor
# inertia"): the servo droptest (droptest_servo.yaml: the C++ droptest pose,
# 20 s, default gains, drivers and leg forces every 0.1 ms) with the rotors'
# reflected inertia, the NPS Aquarobot model's 5.3, 148.5 and 66 kg*m^2 at
# the joints. docs/reproduction.md compares the two.
extends: droptest_servo.yaml
name: droptest_servo_rotors
description: Servo-driven hexapod with rotor inertia, C++ droptest pose (Chapter VII.B)
model:
  joints: {rotor_inertia: {}}
