// The control bar: play/pause, speed (¼×–4×), the time slider with the
// runs' event marks above it (a lane per run, a colour per kind; a click
// jumps there), camera presets and following, the runs' layout and what
// the scene shows. It drives the replay and shows its state.
export const MARK_COLOURS = {
  touchdown: '#00a651',
  release: '#d62728',
  lift_off: '#ff7f0e',
  counter_overflow: '#6a3d9a',
  touchdown_off_plan: '#8c564b',
};
const LANE = 7;

function colourText(hex) {
  return `#${hex.toString(16).padStart(6, '0')}`;
}

export class Controls {
  constructor(doc, replay) {
    this.doc = doc;
    this.replay = replay;
    const $ = (id) => doc.getElementById(id);
    this.playButton = $('play');
    this.slider = $('time-slider');
    this.timeText = $('time-text');
    this.clock = $('clock');
    this.slider.min = String(replay.start);
    this.slider.max = String(replay.end);
    this.playButton.addEventListener('click',
      () => (replay.playing ? replay.pause() : replay.play()));
    $('speed').addEventListener('change', (e) => replay.setSpeed(Number(e.target.value)));
    this.slider.addEventListener('input', () => replay.setTime(Number(this.slider.value)));
    doc.querySelectorAll('[data-camera]').forEach((b) => b.addEventListener('click',
      () => replay.cameraPreset(b.dataset.camera)));
    $('follow').addEventListener('change', (e) => { replay.follow = e.target.checked; });
    doc.querySelectorAll('[data-layout]').forEach((b) => b.addEventListener('click',
      () => replay.setLayout(b.dataset.layout)));
    doc.querySelectorAll('[data-option]').forEach((c) => c.addEventListener('change',
      () => replay.setOption(c.dataset.option, c.checked)));
    doc.addEventListener('keydown', (e) => this.key(e));
    if (replay.runs.length < 2) $('layout-group').hidden = true;
    doc.querySelectorAll('.run-key').forEach((k) => {
      const colour = replay.views[Number(k.dataset.run)].colour;
      k.querySelector('.swatch').style.background = colourText(colour);
    });
    this.drawMarks($('marks'));
  }

  // Space: play/pause; ← →: the previous/next sample of the first run
  // (paused); Home, End: the start and the end.
  key(e) {
    if (e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
    const replay = this.replay;
    const run = replay.runs[0];
    const k = run.sampleAt(replay.t);
    const moves = {
      ArrowLeft: () => run.time[run.time[k] < replay.t ? k : Math.max(k - 1, 0)],
      ArrowRight: () => run.time[Math.min(k + 1, run.samples - 1)],
      Home: () => replay.start,
      End: () => replay.end,
    };
    if (e.key === ' ') {
      this.playButton.click();
    } else if (e.key in moves) {
      replay.pause();
      replay.setTime(moves[e.key]());
    } else {
      return;
    }
    e.preventDefault();
  }

  drawMarks(box) {
    const { start, end, runs } = this.replay;
    box.style.height = `${LANE * runs.length}px`;
    runs.forEach((run, r) => {
      for (const e of run.events) {
        if (!(e.kind in MARK_COLOURS)) continue;
        const mark = this.doc.createElement('div');
        mark.className = 'mark';
        mark.style.left = `${(100 * (e.time - start)) / Math.max(end - start, 1e-12)}%`;
        mark.style.top = `${LANE * r}px`;
        mark.style.height = `${LANE - 1}px`;
        mark.style.background = MARK_COLOURS[e.kind];
        Object.assign(mark.dataset, { run: String(r), time: String(e.time), kind: e.kind,
          leg: String(e.leg) });
        const leg = e.leg ? `, leg ${e.leg}` : '';
        const kind = e.kind.replace(/_/g, ' ');
        mark.title = `run ${run.index}: ${kind}${leg} at ${e.time.toFixed(3)} s`;
        mark.addEventListener('click', () => this.replay.setTime(e.time));
        box.appendChild(mark);
      }
    });
  }

  showTime(t) {
    this.slider.value = String(t);
    const text = `${t.toFixed(3)} s`;
    this.timeText.textContent = text;
    this.clock.textContent = `t = ${text}`;
  }

  showSpeed(s) {
    this.doc.getElementById('speed').value = String(s);
  }

  showPlaying(on) {
    this.playButton.textContent = on ? '❚❚' : '▶';
  }

  showLayout(layout) {
    this.doc.querySelectorAll('[data-layout]').forEach((b) => b.classList.toggle('on',
      b.dataset.layout === layout));
  }
}
