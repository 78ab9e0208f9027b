// The 3D scene of one or more hexapod runs (three.js): per run a robot —
// the cylindrical body with a heading mark toward leg 1, six legs drawn
// link by link from their joints (kinematics.js), feet coloured by contact,
// ground-reaction force arrows — its ground, the footprints of its pinned
// feet and the trail of its body centre. The model's world frame (x, y, z
// down) maps to the renderer's y-up frame as (x, −z, y), a rotation.
import * as THREE from 'three';

import { LEGS, poseAt, robotAt, toWorld, legPoints } from './kinematics.js';
import { buildGround } from './ground.js';

export const CONTACT_COLOURS = { pinned: 0x00a651, free: 0xb8b8b8 };
export const RUN_COLOURS = [0x1f77b4, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf,
  0xbcbd22, 0xff7f0e, 0x393b79, 0x637939];
const FOOT_RADIUS = 0.04;
const LINK_RADIUS = 0.022;

export function toScene(p) {
  return new THREE.Vector3(p[0], -p[2], p[1]);
}

export function fromScene(v) {
  return [v.x, v.z, -v.y];
}

// Cylinders (or cones) of unit size along y, one instance per segment
// placed between two scene points: a run's links in one draw call, its
// force arrows' shafts and heads in one each.
class Segments {
  constructor(geometry, material, count) {
    this.mesh = new THREE.InstancedMesh(geometry, material, count);
    this.mesh.frustumCulled = false;  // the instances move; no bound is kept
    this.place = new THREE.Object3D();
    this.up = new THREE.Vector3(0, 1, 0);
    this.axis = new THREE.Vector3();
  }

  set(i, from, to, radius) {
    const axis = this.axis.copy(to).sub(from);
    const length = axis.length();
    this.place.position.copy(from).addScaledVector(axis, 0.5);
    this.place.scale.set(radius, Math.max(length, 1e-9), radius);
    if (length > 0) this.place.quaternion.setFromUnitVectors(this.up, axis.divideScalar(length));
    this.place.updateMatrix();
    this.mesh.setMatrixAt(i, this.place.matrix);
  }

  hide(i) {
    this.place.scale.set(0, 0, 0);
    this.place.updateMatrix();
    this.mesh.setMatrixAt(i, this.place.matrix);
  }

  commit() {
    this.mesh.instanceMatrix.needsUpdate = true;
  }
}

// A run's six legs: four links each (centre to hip, hip to joint 2, the
// thigh, the shank) and the feet, as drawn meshes coloured by contact, and
// the feet's force arrows.
class LegsView {
  constructor(group, linkMaterial) {
    this.links = new Segments(new THREE.CylinderGeometry(1, 1, 1, 10), linkMaterial, 4 * LEGS);
    const orange = new THREE.MeshLambertMaterial({ color: 0xff8c00 });
    this.shafts = new Segments(new THREE.CylinderGeometry(1, 1, 1, 6), orange, LEGS);
    this.heads = new Segments(new THREE.ConeGeometry(1, 1, 10), orange, LEGS);
    for (const s of [this.links, this.shafts, this.heads]) group.add(s.mesh);
    this.materials = {
      pinned: new THREE.MeshLambertMaterial({ color: CONTACT_COLOURS.pinned }),
      free: new THREE.MeshLambertMaterial({ color: CONTACT_COLOURS.free }),
    };
    const sphere = new THREE.SphereGeometry(FOOT_RADIUS, 16, 12);
    this.feet = Array.from({ length: LEGS }, () => new THREE.Mesh(sphere, this.materials.free));
    for (const f of this.feet) group.add(f);
  }

  update(centre, legs, forceScale, showForces) {
    const c = toScene(centre);
    legs.forEach((leg, n) => {
      const points = leg.points.map(toScene);
      [c, ...points].slice(0, 4).forEach((from, j) => this.links.set(4 * n + j, from, points[j],
        LINK_RADIUS));
      const foot = this.feet[n];
      foot.position.copy(points[3]);
      foot.material = leg.contact ? this.materials.pinned : this.materials.free;
      const f = leg.force ? toScene(leg.force) : new THREE.Vector3();
      const length = f.length() * forceScale;
      if (!showForces || !(length > 1e-3)) {
        this.shafts.hide(n);
        this.heads.hide(n);
        return;
      }
      const head = Math.min(0.08, 0.4 * length);
      const neck = points[3].clone().addScaledVector(f, (length - head) / f.length());
      const tip = points[3].clone().addScaledVector(f, length / f.length());
      this.shafts.set(n, points[3], neck, 0.008);
      this.heads.set(n, neck, tip, Math.min(0.03, 0.25 * length));
    });
    for (const s of [this.links, this.shafts, this.heads]) s.commit();
  }

  arrowsShown() {
    const m = new THREE.Matrix4();
    return this.feet.map((_, n) => {
      this.shafts.mesh.getMatrixAt(n, m);
      return m.determinant() !== 0;
    });
  }
}

// Touchdown instants and world positions of a run's feet: the first sample
// of each pinned stretch.
function footprintsOf(run) {
  const prints = [];
  for (let leg = 1; leg <= LEGS; ++leg) {
    const contact = run.signals[`leg${leg}_contact`];
    for (let k = 0; k < run.samples; ++k) {
      if (!(contact[k] > 0.5) || (k > 0 && contact[k - 1] > 0.5)) continue;
      const t = run.time[k];
      const pose = poseAt(run, t);
      const s = (j) => run.signals[`leg${leg}_theta${j}`][k];
      const foot = legPoints(run.geometry, leg, s(1), s(2), s(3))[3];
      prints.push({ time: t, leg, position: toWorld(pose, foot) });
    }
  }
  return prints.sort((a, b) => a.time - b.time);
}

// One run's robot, ground, footprints and trail, in a group that a layout
// can shift.
export class RunView {
  constructor(run, colour) {
    this.run = run;
    this.group = new THREE.Group();
    this.robot = new THREE.Group();
    this.group.add(this.robot);
    const bodyMaterial = new THREE.MeshLambertMaterial({ color: colour });
    const g = run.geometry;
    // The body: its axis is body z; drawn in a frame of its own, set each
    // time from the body's pose.
    this.body = new THREE.Group();
    this.body.matrixAutoUpdate = false;
    const cylinder = new THREE.Mesh(new THREE.CylinderGeometry(g.radius, g.radius, g.height, 40),
      bodyMaterial);
    this.body.add(cylinder);
    const heading = new THREE.Mesh(new THREE.ConeGeometry(0.06, 0.2, 16),
      new THREE.MeshLambertMaterial({ color: 0xffd400 }));
    heading.rotation.z = -Math.PI / 2;  // tip along +x (body x, toward leg 1)
    heading.position.set(g.radius + 0.06, g.height / 2 + 0.01, 0);  // on top (body −z)
    this.body.add(heading);
    this.robot.add(this.body);
    const linkMaterial = new THREE.MeshLambertMaterial({ color: 0x404850 });
    this.legs = new LegsView(this.robot, linkMaterial);
    this.ground = buildGround(run.ground);
    this.group.add(this.ground);
    this.footprints = footprintsOf(run);
    this.prints = new THREE.InstancedMesh(new THREE.CircleGeometry(0.05, 20),
      new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.55,
        side: THREE.DoubleSide, depthWrite: false }), Math.max(this.footprints.length, 1));
    const place = new THREE.Object3D();
    this.footprints.forEach((p, i) => {
      place.position.copy(toScene(p.position)).add(new THREE.Vector3(0, 0.004, 0));
      place.rotation.set(-Math.PI / 2, 0, 0);
      place.updateMatrix();
      this.prints.setMatrixAt(i, place.matrix);
    });
    this.prints.count = 0;
    this.group.add(this.prints);
    const trail = new Float32Array(3 * run.samples);
    for (let k = 0; k < run.samples; ++k) {
      const v = toScene([run.signals.body_x[k], run.signals.body_y[k], run.signals.body_z[k]]);
      trail.set([v.x, v.y, v.z], 3 * k);
    }
    const trailGeometry = new THREE.BufferGeometry();
    trailGeometry.setAttribute('position', new THREE.BufferAttribute(trail, 3));
    this.trail = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: colour }));
    this.group.add(this.trail);
  }

  update(t, options) {
    const state = robotAt(this.run, t);
    // A diverged run's last samples may not be finite: its robot is then
    // not drawn (its plots show the gap).
    const finite = state.pose.position.every(Number.isFinite) &&
      state.legs.every((l) => l.points[3].every(Number.isFinite));
    this.robot.visible = finite && this.shown !== false;
    if (!finite) return;
    this.state = state;
    const r = state.pose.rotation;
    const p = toScene(state.pose.position);
    // The body frame's axes in scene coordinates: M·R·Mᵀ with M = (x, −z, y).
    const m = new THREE.Matrix4();
    m.set(r[0], -r[2], r[1], p.x,
      -r[6], r[8], -r[7], p.y,
      r[3], -r[5], r[4], p.z,
      0, 0, 0, 1);
    this.body.matrix.copy(m);
    this.body.matrixWorldNeedsUpdate = true;
    this.legs.update(state.pose.position, state.legs, options.forceScale, options.forces);
    const k = this.run.sampleAt(t);
    this.trail.geometry.setDrawRange(0, k + 1);
    this.trail.visible = options.trail;
    let shown = 0;
    while (shown < this.footprints.length && this.footprints[shown].time <= t) ++shown;
    this.prints.count = shown;
    this.prints.visible = options.footprints;
  }

  // The drawn feet in the model's world frame (the run's own, without the
  // layout's shift).
  drawnFeet() {
    this.group.updateMatrixWorld(true);
    const shift = this.group.position;
    return this.legs.feet.map((f) => fromScene(f.getWorldPosition(new THREE.Vector3()).sub(shift)));
  }

  drawnContactColours() {
    return this.legs.feet.map((f) => f.material.color.getHex());
  }
}
