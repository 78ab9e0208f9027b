// The signal plots beneath the scene (uPlot): each plot one or more signals
// of every shown run against time, with a cursor line at the replay time;
// a click in a plot moves the replay there.
import uPlot from 'uplot';

const LINE_DASH = [[], [6, 3], [2, 2], [8, 3, 2, 3]];

function colourText(hex) {
  return `#${hex.toString(16).padStart(6, '0')}`;
}

function plotData(runs, signals, scale) {
  const longest = runs.reduce((a, r) => (r.samples > a.samples ? r : a), runs[0]);
  const x = Array.from(longest.time);
  const data = [x];
  for (const run of runs) {
    for (const name of signals) {
      const s = run.signals[name];
      data.push(x.map((_, k) => (s && k < run.samples && Number.isFinite(s[k]) ? s[k] * scale : null)));
    }
  }
  return data;
}

export class SignalPlots {
  constructor(container, runs, plots, colours, onPick) {
    this.cursors = [];
    this.plots = [];
    const width = Math.max(container.clientWidth - 8, 320);
    for (const spec of plots) {
      const series = [{ label: 'time [s]' }];
      runs.forEach((run, r) => spec.signals.forEach((name, i) => series.push({
        label: `${runs.length > 1 ? `run ${run.index} ` : ''}${name}`,
        stroke: colourText(colours[r]),
        dash: LINE_DASH[i % LINE_DASH.length],
        width: 1.4,
        spanGaps: false,
      })));
      const box = document.createElement('div');
      box.className = 'plot';
      container.appendChild(box);
      const u = new uPlot({
        title: `${spec.title} [${spec.unit}]`,
        width, height: 170,
        series,
        scales: { x: { time: false } },
        axes: [{ label: 'time [s]' }, { label: spec.unit, size: 60 }],
        legend: { live: false },
        cursor: { drag: { x: false, y: false } },
      }, plotData(runs, spec.signals, spec.scale ?? 1), box);
      const line = document.createElement('div');
      line.className = 'plot-cursor';
      u.over.appendChild(line);
      u.over.addEventListener('click', (e) => {
        const rect = u.over.getBoundingClientRect();
        onPick(u.posToVal(e.clientX - rect.left, 'x'));
      });
      this.plots.push(u);
      this.cursors.push(line);
    }
  }

  setTime(t) {
    this.plots.forEach((u, i) => {
      this.cursors[i].style.transform = `translateX(${u.valToPos(t, 'x')}px)`;
    });
  }

  resize(width) {
    for (const u of this.plots) u.setSize({ width: Math.max(width - 8, 320), height: 170 });
  }
}
