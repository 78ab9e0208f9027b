// The aquasim replay page: reads the embedded replay (payload.js), builds
// the scene (scene.js), the controls (controls.js) and the signal plots
// (plots.js), runs the render loop and exposes window.aquasimReplay, the
// small API the browser tests and the video recorder drive.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import uplotCss from 'uplot/dist/uPlot.min.css';

import { readPayload } from './payload.js';
import { RunView, RUN_COLOURS, CONTACT_COLOURS } from './scene.js';
import { SignalPlots } from './plots.js';
import { Controls } from './controls.js';
import { pageCss, pageHtml } from './page.js';
import { exposeTestApi } from './test_api.js';

const BACKGROUND = 0xeef2f6;

function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return true;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '';
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

class Replay {
  constructor(doc, payload, videoMode) {
    this.payload = payload;
    // Antialiasing costs a software renderer (SwiftShader, headless) its
    // frame rate, as rendering every pixel would (it draws ¾ of them,
    // scaled up); a video's frames are rendered one by one and keep both.
    const software = softwareRenderer();
    this.antialias = videoMode || !software;
    this.resolution = software && !videoMode ? 0.75 : 1;
    this.needsRender = false;
    this.runs = payload.runs;
    this.start = Math.min(...this.runs.map((r) => r.startTime));
    this.end = Math.max(...this.runs.map((r) => r.endTime));
    this.t = this.start;
    this.speed = 1;
    this.playing = false;
    this.anchor = { t: this.t, at: 0 };  // where and when play started (clockTime)
    this.options = { forces: true, footprints: true, trail: true, forceScale: payload.forceScale };
    this.layout = 'side';
    this.follow = true;  // the camera keeps its offset from run 0's body (videos too)
    this.frames = 0;
    this.buildScene(doc.getElementById('stage'));
    this.controls = new Controls(doc, this);
    this.plots = videoMode ? null : new SignalPlots(doc.getElementById('plots'), this.runs,
      payload.plots, this.views.map((v) => v.colour), (t) => this.setTime(t));
    this.setLayout(this.runs.length > 1 ? 'side' : 'overlay');
    this.setTime(this.start);
    this.cameraPreset('oblique');
    requestAnimationFrame((now) => this.frame(now));
  }

  buildScene(stage) {
    this.stage = stage;
    this.renderer = new THREE.WebGLRenderer({ antialias: this.antialias,
      preserveDrawingBuffer: false });
    this.renderer.setPixelRatio((window.devicePixelRatio || 1) * this.resolution);
    stage.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(4, 9, 6);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 500);
    this.orbit = new OrbitControls(this.camera, this.renderer.domElement);
    this.orbit.addEventListener('change', () => this.render());
    this.views = this.runs.map((run, i) => {
      const view = new RunView(run, RUN_COLOURS[i % RUN_COLOURS.length]);
      view.colour = RUN_COLOURS[i % RUN_COLOURS.length];
      this.scene.add(view.group);
      return view;
    });
    new ResizeObserver(() => this.resize()).observe(stage);
    this.resize();
  }

  resize() {
    const w = Math.max(this.stage.clientWidth, 1), h = Math.max(this.stage.clientHeight, 1);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    if (this.plots) this.plots.resize(document.getElementById('plots').clientWidth);
    this.render();
  }

  // Side by side: run i shifted 4.7 m (two leg spans) along world y each;
  // overlaid: all at the world origin, one ground per distinct ground.
  setLayout(layout) {
    this.layout = layout;
    const g = this.runs[0].geometry;
    const spacing = 2 * (g.l0 + g.l1 + g.l2 + g.l3) + 0.5;
    const seen = new Set();
    this.views.forEach((v, i) => {
      v.group.position.set(0, 0, layout === 'side' ? i * spacing : 0);
      const key = JSON.stringify(v.run.ground);
      v.ground.visible = layout === 'side' || !seen.has(key);
      seen.add(key);
    });
    this.controls.showLayout(layout);
    this.render();
  }

  centre() {
    const v = this.views[0];
    const p = v.state ? v.state.pose.position : [0, 0, 0];
    const last = this.views[this.views.length - 1].group.position;
    return new THREE.Vector3(p[0], -p[2], p[1] + (this.layout === 'side' ? last.z / 2 : 0));
  }

  cameraPreset(name) {
    const c = this.centre();
    const extent = 6 + (this.layout === 'side' ? this.views.length * 2.2 : 0);
    const offsets = {
      side: new THREE.Vector3(0, 0.25 * extent, -extent),
      front: new THREE.Vector3(extent, 0.25 * extent, 0),
      top: new THREE.Vector3(0, 1.3 * extent, -0.001 * extent),
      oblique: new THREE.Vector3(0.7 * extent, 0.5 * extent, -0.7 * extent),
    };
    if (!(name in offsets)) throw new Error(`unknown camera preset '${name}'`);
    this.orbit.target.copy(c);
    this.camera.position.copy(c).add(offsets[name]);
    this.orbit.update();
    this.render();
  }

  // Moves the replay to t (clamped to the runs' span); while playing, play
  // goes on from there.
  setTime(t) {
    const shown = this.showAt(t);
    if (this.playing) this.anchor = { t: shown, at: performance.now() };
    return shown;
  }

  showAt(t) {
    const before = this.views[0].state ? this.centre() : null;
    this.t = Math.min(Math.max(t, this.start), this.end);
    for (const v of this.views) v.update(this.t, this.options);
    if (this.follow && before) {
      const shift = this.centre().sub(before);
      this.orbit.target.add(shift);
      this.camera.position.add(shift);
      this.orbit.update();
    }
    this.render();
    // While playing, the slider, clock and plot cursors follow at most every
    // 50 ms: redrawing them costs a software compositor its frame rate.
    const now = performance.now();
    if (!this.playing || !(now - (this.shownAt ?? -Infinity) < 50) || this.t >= this.end) {
      this.shownAt = now;
      this.controls.showTime(this.t);
      if (this.plots) this.plots.setTime(this.t);
    }
    return this.t;
  }

  // While playing, the replay time is the page clock's (performance.now(),
  // which a test may drive virtually) since play or the last change of time
  // or speed, times the speed: it does not depend on how often frames come.
  clockTime(now = performance.now()) {
    return this.anchor.t + (Math.max(now - this.anchor.at, 0) / 1000) * this.speed;
  }

  setSpeed(s) {
    if (this.playing) this.anchor = { t: this.clockTime(), at: performance.now() };
    this.speed = s;
    this.controls.showSpeed(s);
  }

  play() {
    if (this.t >= this.end) this.setTime(this.start);
    this.playing = true;
    this.anchor = { t: this.t, at: performance.now() };
    this.controls.showPlaying(true);
  }

  pause() {
    const t = this.playing ? this.clockTime() : this.t;
    this.playing = false;
    this.controls.showPlaying(false);
    this.setTime(t);
  }

  setOption(name, on) {
    this.options[name] = on;
    this.showAt(this.t);
  }

  // Drawn once at the next frame, however often asked.
  render() {
    this.needsRender = true;
  }

  renderNow() {
    this.renderer.render(this.scene, this.camera);
    this.needsRender = false;
    ++this.frames;
  }

  frame(now) {
    if (this.playing) {
      const t = this.clockTime(now);
      this.showAt(t);
      if (t >= this.end) this.pause();
    }
    if (this.needsRender) this.renderNow();
    requestAnimationFrame((n) => this.frame(n));
  }
}

function start() {
  const videoMode = /(^|[?#&])video\b/.test(location.search + location.hash);
  const style = document.createElement('style');
  style.textContent = uplotCss + pageCss;
  document.head.appendChild(style);
  const begin = performance.now();
  const payload = readPayload(document);
  const decoded = performance.now();
  document.body.insertAdjacentHTML('beforeend', pageHtml(payload, videoMode));
  if (videoMode) document.body.classList.add('video');
  const replay = new Replay(document, payload, videoMode);
  replay.renderNow();
  // How long the page took to read its data and to build and draw its
  // first frame (shader compilation included) [ms].
  const timings = { script_start_ms: begin, decode_ms: decoded - begin,
    scene_ms: performance.now() - decoded };
  exposeTestApi(window, replay, { background: BACKGROUND, contact: CONTACT_COLOURS }, timings);
}

try {
  start();
} catch (e) {
  window.aquasimReplay = { ready: false, error: String(e && e.message ? e.message : e) };
  // The error's text may quote the page's data: shown as text, never as markup.
  const box = document.createElement('pre');
  box.className = 'replay-error';
  box.textContent = String(e);
  document.body.appendChild(box);
  throw e;
}
