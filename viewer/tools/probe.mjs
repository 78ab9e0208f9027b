// Opens a replay page in headless Chromium and runs a plan of steps on it
// (JSON, a list), printing a JSON list of their results: the browser tests
// (tests/cli/test_viewer.py) drive the page through this.
//   node probe.mjs PAGE PLAN.json [--width W --height H] [--virtual-clock]
// Steps: {"call": NAME, "args": [...]} (window.aquasimReplay[NAME]),
// {"click": SELECTOR}, {"select": [SELECTOR, VALUE]}, {"slider": T},
// {"press": KEY} (its result: the replay time after it),
// {"screenshot": FILE} (the scene), {"page_screenshot": FILE}
// (the whole page), {"eval": EXPRESSION}. With --virtual-clock the page's
// time is Playwright's virtual clock: {"clock": "pause"} stops it (nothing
// then moves by itself, however slow the machine), {"run_for": MS} moves it
// on by MS milliseconds, firing the page's animation frames on the way. No
// step waits for wall-clock time.
import fs from 'node:fs';
import { openReplay } from './browser.mjs';

const [page, planFile, ...rest] = process.argv.slice(2);
const option = (name, fallback) => {
  const i = rest.indexOf(name);
  return i >= 0 ? Number(rest[i + 1]) : fallback;
};
const virtualClock = rest.includes('--virtual-clock');
// Where {"clock": "pause"} stops the virtual clock (installed at 0): a day
// on, later than any page load, so the clock never has to go back.
const PAUSE_AT = 24 * 3600 * 1000;
const plan = JSON.parse(fs.readFileSync(planFile, 'utf8'));
const loadStart = Date.now();
const { browser, tab, problems } = await openReplay(page, { width: option('--width', 1280),
  height: option('--height', 900), clock: virtualClock });
const results = [{ load_ms: Date.now() - loadStart }];
try {
  for (const step of plan) {
    if (step.call) {
      results.push(await tab.evaluate(({ name, args }) => window.aquasimReplay[name](...args),
        { name: step.call, args: step.args || [] }));
    } else if (step.click) {
      await tab.click(step.click);
      results.push(null);
    } else if (step.select) {
      await tab.selectOption(step.select[0], String(step.select[1]));
      results.push(null);
    } else if (step.slider !== undefined) {
      results.push(await tab.$eval('#time-slider', (s, t) => {
        s.value = String(t);
        s.dispatchEvent(new Event('input', { bubbles: true }));
        return window.aquasimReplay.time();
      }, step.slider));
    } else if (step.press) {
      await tab.keyboard.press(step.press);
      results.push(await tab.evaluate(() => window.aquasimReplay.time()));
    } else if (step.clock === 'pause' && virtualClock) {
      await tab.clock.pauseAt(PAUSE_AT);
      results.push(null);
    } else if (step.run_for !== undefined && virtualClock) {
      await tab.clock.runFor(step.run_for);
      results.push(null);
    } else if (step.screenshot) {
      await tab.evaluate(() => window.aquasimReplay.render());
      await tab.locator('#stage canvas').screenshot({ path: step.screenshot });
      results.push(step.screenshot);
    } else if (step.page_screenshot) {
      await tab.evaluate(() => window.aquasimReplay.render());
      await tab.screenshot({ path: step.page_screenshot, fullPage: true });
      results.push(step.page_screenshot);
    } else if (step.eval) {
      results.push(await tab.evaluate(step.eval));
    } else {
      throw new Error(`unknown step ${JSON.stringify(step)}`);
    }
  }
} finally {
  await browser.close();
}
process.stdout.write(JSON.stringify({ results, problems }) + '\n');
