// Headless Chromium (Debian's /usr/bin/chromium, or $AQUASIM_CHROMIUM)
// driven by playwright-core, for the page tests and the video recorder:
// software WebGL (SwiftShader) with software compositing (--disable-gpu:
// twice the frame rate of the GPU-process compositor here), no network, a
// fresh profile. $AQUASIM_CHROMIUM_FLAGS adds flags. With `clock`, the page
// runs on Playwright's virtual clock (Date, performance.now, timers and
// animation frames), installed before it loads, for tests that move time
// themselves (probe.mjs's clock steps) instead of waiting for it.
import { chromium } from 'playwright-core';
import { pathToFileURL } from 'node:url';
import path from 'node:path';

export const CHROMIUM = process.env.AQUASIM_CHROMIUM || '/usr/bin/chromium';

const FLAGS = ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
  '--disable-renderer-backgrounding', '--disable-background-timer-throttling'];

export async function openReplay(page,
  { width = 1280, height = 900, video = false, clock = false } = {}) {
  const extra = (process.env.AQUASIM_CHROMIUM_FLAGS || '').split(' ').filter(Boolean);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...FLAGS, ...extra] });
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
  if (clock) await context.clock.install({ time: 0 });
  const tab = await context.newPage();
  const problems = [];
  tab.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  tab.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  // Nothing may be fetched: every request but the page itself fails the test.
  const file = pathToFileURL(path.resolve(page)).href;
  tab.on('request', (r) => {
    if (!r.url().startsWith(file)) problems.push(`fetched ${r.url()}`);
  });
  await tab.goto(file + (video ? '?video' : ''));
  await tab.waitForFunction(
    () => window.aquasimReplay && (window.aquasimReplay.ready || window.aquasimReplay.error),
    null, { timeout: 60000 });
  const error = await tab.evaluate(() => window.aquasimReplay.error);
  if (error) problems.push(`replay error: ${error}`);
  return { browser, tab, problems };
}
