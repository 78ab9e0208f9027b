// The replay's data as analysis/view.py embeds it in the page (a JSON
// script element, id "aquasim-replay"): per run its recorded signals as
// base64 little-endian float64 (its times too), its events, geometry
// and ground. This file
// decodes it and answers "what was signal s of run r at time t".

function decodeBytes(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

function decodeFloat64(text) {
  return new Float64Array(decodeBytes(text));
}

function decodeFloat32(text) {
  return new Float32Array(decodeBytes(text));
}

export const ANGLE_SIGNALS = new Set(['roll', 'pitch', 'yaw']);

// One run: its sample times, its signals by name, its events.
export class RunRecord {
  constructor(raw) {
    this.index = raw.index;
    this.id = raw.id;
    this.status = raw.status;
    this.message = raw.message;
    this.warnings = raw.warnings || []; // pages of files before warnings: none
    this.label = raw.label;
    this.geometry = raw.geometry;
    this.ground = raw.ground;
    if (raw.ground.grid) raw.ground.grid.values = decodeFloat32(raw.ground.grid.heights);
    this.samples = raw.samples;
    this.time = decodeFloat64(raw.time);
    this.units = raw.units;
    this.signals = {};
    for (const [name, text] of Object.entries(raw.signals)) {
      this.signals[name] = decodeFloat64(text);
    }
    this.events = raw.events.map(([time, kind, leg, value]) => ({ time, kind, leg, value }));
  }

  has(name) {
    return name in this.signals;
  }

  // Index of the last sample at or before t (0 before the first).
  sampleAt(t) {
    const time = this.time;
    if (!(t > time[0])) return 0;
    let lo = 0;
    let hi = this.samples - 1;
    if (t >= time[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (time[mid] <= t) lo = mid;
      else hi = mid;
    }
    return lo;
  }

  // Linear between samples; exact at a sample time. Angles take the short
  // way round (yaw wraps at ±π).
  value(name, t) {
    const s = this.signals[name];
    const k = this.sampleAt(t);
    if (k + 1 >= this.samples || t <= this.time[k]) return s[k];
    const w = (t - this.time[k]) / (this.time[k + 1] - this.time[k]);
    let step = s[k + 1] - s[k];
    if (ANGLE_SIGNALS.has(name)) step = Math.atan2(Math.sin(step), Math.cos(step));
    return s[k] + w * step;
  }

  // A discrete signal (contact): the sample at or before t.
  held(name, t) {
    return this.signals[name][this.sampleAt(t)];
  }

  get startTime() {
    return this.time[0];
  }

  get endTime() {
    return this.time[this.samples - 1];
  }
}

export function readPayload(doc) {
  const element = doc.getElementById('aquasim-replay');
  if (!element) throw new Error('this page holds no aquasim replay (no #aquasim-replay element)');
  const raw = JSON.parse(element.textContent);
  if (raw.format !== 'aquasim-replay' || raw.version !== 1) {
    throw new Error(`replay data of format ${raw.format} ${raw.version}; this page reads aquasim-replay 1`);
  }
  return {
    source: raw.source,
    plots: raw.plots,
    forceScale: raw.force_scale,
    runs: raw.runs.map((r) => new RunRecord(r)),
  };
}
