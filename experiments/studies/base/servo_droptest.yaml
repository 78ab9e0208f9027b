# The servo-driven hexapod (docs/model.md, "Servos"): the thesis's joint actuator
# in all 18 joints, inertialess, holding the stance. The legs' forces are
# updated every 0.1 ms (the listing's held-force scheme): the drives'
# back-EMF and velocity feedback damp the joints very stiffly (about
# 6e3-9e3 N*m*s/rad at the knees), and with forces held over 1 ms the drop
# diverges (measured). The drivers are sampled every 0.1 ms too: the real
# amplifiers are analog, and at the bench model's 1 ms sampling the foot
# forces ring and the feet chatter on and off the ground
# (servo_control_period.yaml). Not an experiment itself: the servo studies
# extend it.
model:
  type: hexapod
  joints: {type: servo, control_period: 0.0001}
  initial: {drop_height: 0.1}
  update_period: 0.0001
stop:
  time: 3
output:
  sample_period: 0.01
