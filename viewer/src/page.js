// The page's markup and style around the scene: a title with the runs'
// legend, the stage, the control bar (play, speed, time slider over the
// event marks, camera presets, layout, what to show) and the plots.
function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

export function pageHtml(payload, videoMode) {
  const runs = payload.runs.map((r, i) => `<span class="run-key" data-run="${i}">` +
    `<i class="swatch"></i>run ${r.index}${r.label ? ` (${escapeHtml(r.label)})` : ''}` +
    `${r.status !== 'ok' ? ` <b class="failed" title="${escapeHtml(r.message)}">${escapeHtml(r.status)}</b>` : ''}` +
    `${r.warnings.length ? ` <b class="warned" title="${escapeHtml(r.warnings.join('\n'))}">⚠ warning</b>` : ''}` +
    '</span>').join('');
  const speeds = [0.25, 0.5, 1, 2, 4].map((s) => `<option value="${s}"${s === 1 ? ' selected' : ''}>${s}×</option>`).join('');
  return `
<header><h1>${escapeHtml(payload.source.name)}</h1>
<span class="source">${escapeHtml(payload.source.file)}</span><div class="runs">${runs}</div></header>
<div id="stage"><div id="clock">t = 0.000 s</div>
<div id="scale-key">force arrows: 1 m = ${Math.round(1 / payload.forceScale)} N ·
<i class="dot pinned"></i>pinned <i class="dot free"></i>free foot</div></div>
<div id="controls"${videoMode ? ' hidden' : ''}>
 <button id="play" title="play / pause (space)">▶</button>
 <select id="speed" title="replay speed">${speeds}</select>
 <div id="timeline"><div id="marks"></div><input id="time-slider" type="range" min="0" max="1" step="any" value="0"></div>
 <span id="time-text">0.000 s</span>
 <span class="group">camera <button data-camera="side">side</button><button data-camera="front">front</button><button data-camera="top">top</button><button data-camera="oblique">oblique</button>
 <label><input type="checkbox" id="follow" checked>follow</label></span>
 <span class="group" id="layout-group">runs <button data-layout="side">side by side</button><button data-layout="overlay">overlaid</button></span>
 <span class="group">show <label><input type="checkbox" data-option="forces" checked>forces</label>
 <label><input type="checkbox" data-option="footprints" checked>footprints</label>
 <label><input type="checkbox" data-option="trail" checked>trail</label></span>
</div>
<div id="plots"${videoMode ? ' hidden' : ''}></div>`;
}

export const pageCss = `
[hidden] { display: none !important; }
body { margin: 0; font: 13px system-ui, sans-serif; color: #222; background: #fafbfc; }
header { padding: 6px 10px; display: flex; gap: 14px; align-items: baseline; flex-wrap: wrap; }
header h1 { font-size: 16px; margin: 0; }
.source { color: #667; }
.runs { display: flex; gap: 10px; flex-wrap: wrap; }
.swatch { display: inline-block; width: 10px; height: 10px; margin-right: 4px; border-radius: 2px; }
.failed { color: #b00; }
.warned { color: #b35900; }
#stage { position: relative; height: 58vh; min-height: 260px; }
#stage canvas { display: block; }
#clock { position: absolute; left: 10px; top: 8px; font: 15px monospace; background: #fffc; padding: 2px 6px; }
#scale-key { position: absolute; right: 10px; top: 8px; background: #fffc; padding: 2px 6px; }
.dot { display: inline-block; width: 10px; height: 10px; border-radius: 5px; margin: 0 3px 0 8px; }
.dot.pinned { background: #00a651; } .dot.free { background: #b8b8b8; }
#controls { display: flex; gap: 10px; align-items: center; padding: 6px 10px; flex-wrap: wrap; border-top: 1px solid #dde; }
#controls button { font: inherit; padding: 2px 8px; }
#controls button.on { background: #cfe3ff; }
#play { width: 40px; }
#timeline { position: relative; flex: 1 1 320px; min-width: 240px; }
#marks { position: relative; }
#marks .mark { position: absolute; width: 2px; margin-left: -1px; cursor: pointer; }
#time-slider { width: 100%; margin: 0; }
#time-text { font-family: monospace; min-width: 80px; }
.group { display: inline-flex; gap: 4px; align-items: center; color: #556; }
#plots { padding: 4px 10px 12px; }
.plot { margin-top: 6px; }
.plot-cursor { position: absolute; left: 0; top: 0; bottom: 0; width: 1px; background: #e0301e; pointer-events: none; will-change: transform; }
body.video header, body.video #scale-key { display: none; }
body.video #stage { height: 100vh; }
.replay-error { color: #b00; padding: 20px; }
`;
