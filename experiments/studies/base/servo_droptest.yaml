# The servo-driven hexapod (MODEL.md section 3): the thesis's joint actuator
# in all 18 joints, inertialess, holding the stance. Its drivers are sampled
# at the update period: 0.1 ms, because the drives' velocity feedback and
# back-EMF make the joints very stiffly damped (about 6e3-9e3 N*m*s/rad at
# the knees) and the body's roll and pitch modes then need updates shorter
# than ~0.2 ms (at 1 ms the drop diverges, measured). Not an experiment
# itself: the servo studies extend it.
model:
  type: hexapod
  joints: {type: servo}
  initial: {drop_height: 0.1}
  update_period: 0.0001
stop:
  time: 3
output:
  sample_period: 0.01
