# Which gaits keep a positive static stability margin, and what each
# costs: the tripod (duty factor 1/2), ripple (2/3) and wave (5/6) patterns
# at 2.5-10 cm/s with 6 s cycles (strides of 15-60 cm), 30 s each on flat
# ground; compare min_stability_margin, cost_of_transport and the peak and
# RMS currents per joint type. The wave gait stops at 5 cm/s: its feet
# then cross their 1 s transfers at 25 cm/s relative to the body (Yoneda
# and Suzuki's limit), and at 7.5 cm/s the knee2 joints would have to turn
# faster than their motors can (aquasim refuses that gait at load time).
extends: base/servo_walk.yaml
name: speed_duty
description: Gait pattern x body speed, flat ground
model:
  joints:
    gait: {pattern: tripod, forward_speed: 0.05, stride_length: 0, cycle_time: 6, step_height: 0.08}
stop:
  time: 30
sweep:
  cases:
    - {model.joints.gait.pattern: tripod, model.joints.gait.forward_speed: 0.025}
    - {model.joints.gait.pattern: tripod, model.joints.gait.forward_speed: 0.05}
    - {model.joints.gait.pattern: tripod, model.joints.gait.forward_speed: 0.075}
    - {model.joints.gait.pattern: tripod, model.joints.gait.forward_speed: 0.1}
    - {model.joints.gait.pattern: ripple, model.joints.gait.forward_speed: 0.025}
    - {model.joints.gait.pattern: ripple, model.joints.gait.forward_speed: 0.05}
    - {model.joints.gait.pattern: ripple, model.joints.gait.forward_speed: 0.075}
    - {model.joints.gait.pattern: ripple, model.joints.gait.forward_speed: 0.1}
    - {model.joints.gait.pattern: wave, model.joints.gait.forward_speed: 0.025}
    - {model.joints.gait.pattern: wave, model.joints.gait.forward_speed: 0.05}
