# An alias inside the node it names: a cycle, not a tree.
model: &m {type: joint_actuator, loop: [*m]}
