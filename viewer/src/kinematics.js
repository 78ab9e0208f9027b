// The hexapod's kinematics as the model computes them (docs/model.md
// "Legs" and "Body"): body-to-world rotation R = Rz(yaw)·Ry(pitch)·Rx(roll);
// leg n attached at θ_leg = (n − 1)·60° on a circle of radius l0; forward
// kinematics (thesis eq. 5.15 with its misprint corrected):
//   x = l0 cos θ_leg + (l1 + l2 cos θ2 + l3 cos θ23) cos θ01
//   y = l0 sin θ_leg + (l1 + l2 cos θ2 + l3 cos θ23) sin θ01
//   z = −l2 sin θ2 − l3 sin θ23,   θ01 = θ_leg + θ1, θ23 = θ2 + θ3.
// World and body frames have z down. Everything here is in the model's
// world frame [m]; scene.js maps it to the renderer's y-up frame.

export const LEGS = 6;

export function attachmentAngle(leg) {
  return ((leg - 1) * Math.PI) / 3;
}

// Row-major 3×3 body-to-world rotation.
export function rotationZYX(yaw, pitch, roll) {
  const cz = Math.cos(yaw), sz = Math.sin(yaw);
  const cy = Math.cos(pitch), sy = Math.sin(pitch);
  const cx = Math.cos(roll), sx = Math.sin(roll);
  return [
    cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,
    sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,
    -sy, cy * sx, cy * cx,
  ];
}

// The leg's joints in the body frame, hip to foot: joint 1 (on the body's
// rim, l0 out), joint 2 (l1 further), joint 3 (the knee), the foot.
export function legPoints(geometry, leg, theta1, theta2, theta3) {
  const a = attachmentAngle(leg);
  const a01 = a + theta1;
  const t23 = theta2 + theta3;
  const ca = Math.cos(a), sa = Math.sin(a);
  const c01 = Math.cos(a01), s01 = Math.sin(a01);
  const { l0, l1, l2, l3 } = geometry;
  const hip = [l0 * ca, l0 * sa, 0];
  const joint2 = [hip[0] + l1 * c01, hip[1] + l1 * s01, 0];
  const knee = [joint2[0] + l2 * Math.cos(theta2) * c01, joint2[1] + l2 * Math.cos(theta2) * s01,
    -l2 * Math.sin(theta2)];
  const reach = l1 + l2 * Math.cos(theta2) + l3 * Math.cos(t23);
  const foot = [l0 * ca + reach * c01, l0 * sa + reach * s01,
    -l2 * Math.sin(theta2) - l3 * Math.sin(t23)];
  return [hip, joint2, knee, foot];
}

// A body-frame point in the world at the body's pose.
export function toWorld(pose, p) {
  const r = pose.rotation;
  return [
    pose.position[0] + r[0] * p[0] + r[1] * p[1] + r[2] * p[2],
    pose.position[1] + r[3] * p[0] + r[4] * p[1] + r[5] * p[2],
    pose.position[2] + r[6] * p[0] + r[7] * p[1] + r[8] * p[2],
  ];
}

// The body's pose of a run at time t.
export function poseAt(run, t) {
  const v = (name) => run.value(name, t);
  return {
    position: [v('body_x'), v('body_y'), v('body_z')],
    rotation: rotationZYX(v('yaw'), v('pitch'), v('roll')),
  };
}

// The pose and the legs' world points of a run at time t.
export function robotAt(run, t) {
  const v = (name) => run.value(name, t);
  const pose = poseAt(run, t);
  const legs = [];
  for (let leg = 1; leg <= LEGS; ++leg) {
    const points = legPoints(run.geometry, leg, v(`leg${leg}_theta1`), v(`leg${leg}_theta2`),
      v(`leg${leg}_theta3`));
    const force = run.has(`leg${leg}_force_x`)
      ? [v(`leg${leg}_force_x`), v(`leg${leg}_force_y`), v(`leg${leg}_force_z`)] : null;
    legs.push({
      points: points.map((p) => toWorld(pose, p)),
      contact: run.held(`leg${leg}_contact`, t) > 0.5,
      force,
    });
  }
  return { pose, legs };
}
