// window.aquasimReplay: what the browser tests and the video recorder ask
// the page — the runs, the replay time, the drawn feet and their colours,
// the event marks as drawn, layout and camera, and a measured playback.
import { groundHeight } from './ground.js';

export function exposeTestApi(win, replay, palette, timings) {
  const view = (r) => {
    const v = replay.views[r];
    if (!v) throw new Error(`no run at position ${r} (the page shows ${replay.views.length})`);
    return v;
  };
  win.aquasimReplay = {
    ready: true,
    error: null,
    palette,
    timings,
    info: () => ({
      start: replay.start,
      end: replay.end,
      runs: replay.runs.map((r) => ({ index: r.index, id: r.id, samples: r.samples,
        start: r.startTime, end: r.endTime, status: r.status })),
    }),
    time: () => replay.t,
    setTime: (t) => replay.setTime(t),
    play: () => replay.play(),
    pause: () => replay.pause(),
    playing: () => replay.playing,
    speed: () => replay.speed,
    setSpeed: (s) => replay.setSpeed(s),
    layout: () => replay.layout,
    setLayout: (l) => replay.setLayout(l),
    cameraPreset: (name) => replay.cameraPreset(name),
    cameraPosition: () => replay.camera.position.toArray(),
    feet: (r) => view(r).drawnFeet(),
    // At each of the times: the replay time, run r's drawn feet and their
    // colours, and whether each foot's force arrow is drawn.
    sample: (r, times) => times.map((t) => {
      replay.setTime(t);
      const v = view(r);
      return { time: replay.t, feet: v.drawnFeet(), colours: v.drawnContactColours(),
        arrows: v.legs.arrowsShown(), footprints: v.prints.count };
    }),
    contactColours: (r) => view(r).drawnContactColours(),
    footprintsShown: (r) => view(r).prints.count,
    groundHeight: (r, x, y) => groundHeight(view(r).run.ground, x, y),
    // The marks as drawn on the timeline.
    eventMarks: () => Array.from(document.querySelectorAll('#marks .mark')).map((m) => ({
      run: Number(m.dataset.run), time: Number(m.dataset.time), kind: m.dataset.kind,
      leg: Number(m.dataset.leg), left: m.offsetLeft, colour: m.style.background })),
    setRobotsVisible: (on) => {
      for (const v of replay.views) {
        v.shown = on;
        v.robot.visible = on;
      }
      replay.renderNow();
    },
    render: () => replay.renderNow(),
    // Plays for `seconds` of wall time from t0 and reports the frames drawn.
    measurePlayback: (seconds, t0) => new Promise((resolve) => {
      replay.setTime(t0 ?? replay.start);
      const frames0 = replay.frames;
      const intervals = [];
      let last = null;
      const begin = performance.now();
      replay.play();
      const tick = (now) => {
        if (last != null) intervals.push(now - last);
        last = now;
        if (now - begin < seconds * 1000) {
          requestAnimationFrame(tick);
          return;
        }
        replay.pause();
        const elapsed = (performance.now() - begin) / 1000;
        intervals.sort((a, b) => a - b);
        resolve({ frames: replay.frames - frames0, seconds: elapsed,
          fps: (replay.frames - frames0) / elapsed,
          median_frame_ms: intervals[Math.floor(intervals.length / 2)],
          p95_frame_ms: intervals[Math.floor(0.95 * (intervals.length - 1))],
          replay_time: replay.t });
      };
      requestAnimationFrame(tick);
    }),
  };
}
