model:
  type: joint_actuator
   driver: {}
stop: {time: 1}
