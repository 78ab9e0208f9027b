// Frame rate of replay pages in headless Chromium (viewer/tools/browser.mjs:
// SwiftShader WebGL, software compositing), for bench/viewer_fps.sh: each
// page is opened ROUNDS times and played for SECONDS of wall time from its
// start; the frames drawn per second, the median and 95th-percentile frame
// intervals, the time from starting Chromium to the page being ready
// (load_ms), from navigation to the page being ready (ready_ms) and the
// page's own timings are printed as JSON lines.
//   node bench/viewer_fps.mjs [--rounds 3] [--seconds 5] [--layout overlay] PAGE...
import { openReplay } from '../viewer/tools/browser.mjs';

const args = process.argv.slice(2);
const take = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const [, value] = args.splice(i, 2);
  return value;
};
const rounds = Number(take('--rounds', 3));
const seconds = Number(take('--seconds', 5));
const layout = take('--layout', null);
for (const page of args) {
  for (let round = 0; round < rounds; ++round) {
    const began = Date.now();
    const { browser, tab, problems } = await openReplay(page, { width: 1280, height: 900 });
    const load_ms = Date.now() - began;
    try {
      if (problems.length) throw new Error(problems.join('\n'));
      const ready_ms = await tab.evaluate(() => performance.getEntriesByType('navigation')[0].domInteractive);
      const timings = await tab.evaluate(() => window.aquasimReplay.timings);
      if (layout) await tab.evaluate((l) => window.aquasimReplay.setLayout(l), layout);
      const m = await tab.evaluate((s) => window.aquasimReplay.measurePlayback(s), seconds);
      process.stdout.write(JSON.stringify({ page, round, load_ms, ready_ms, timings, layout, ...m }) + '\n');
    } finally {
      await browser.close();
    }
  }
}
