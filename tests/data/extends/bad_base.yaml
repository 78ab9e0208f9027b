model:
  type: joint_actuator
  driver:
    eror_gain: 150
command:
  type: move_list
