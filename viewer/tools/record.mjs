// Renders a replay page frame by frame in headless Chromium and encodes the
// frames as an H.264 MP4 with ffmpeg (Debian's). Each frame is the page in
// video mode (the scene and its clock) at replay time start + i·speed/fps;
// frames are rendered one by one, so the video's timing is exact whatever
// the machine's speed.
//   node record.mjs PAGE OUT.mp4 [--fps 30] [--width 1280] [--height 720]
//        [--speed 1] [--start T] [--end T] [--camera oblique|side|front|top]
//        [--layout side|overlay]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { openReplay } from './browser.mjs';

const OPTIONS = ['fps', 'width', 'height', 'speed', 'start', 'end', 'camera', 'layout'];
const TEXT_OPTIONS = ['camera', 'layout'];

function fail(message) {
  throw new Error(`record.mjs: ${message}`);
}

function options(argv) {
  const [page, out, ...rest] = argv;
  if (!page || !out) {
    fail('usage: record.mjs PAGE OUT.mp4 [--fps N] [--width W] [--height H] [--speed S] ' +
      '[--start T] [--end T] [--camera NAME] [--layout side|overlay]');
  }
  const o = { page, out, fps: 30, width: 1280, height: 720, speed: 1, camera: 'oblique' };
  for (let i = 0; i < rest.length; i += 2) {
    const key = rest[i].replace(/^--/, '');
    const value = rest[i + 1];
    if (!OPTIONS.includes(key) || value === undefined) {
      fail(`unknown or incomplete option ${rest[i]}`);
    }
    o[key] = TEXT_OPTIONS.includes(key) ? value : Number(value);
    if (typeof o[key] === 'number' && !Number.isFinite(o[key])) {
      fail(`--${key} ${value}: not a number`);
    }
  }
  if (!(o.fps > 0 && o.fps <= 120)) fail(`--fps ${o.fps}: must be in (0, 120]`);
  if (!(o.speed > 0)) fail(`--speed ${o.speed}: must be > 0`);
  for (const k of ['width', 'height']) {
    if (!(Number.isInteger(o[k]) && o[k] >= 64 && o[k] % 2 === 0)) {
      fail(`--${k} ${o[k]}: an even number of pixels, at least 64`);
    }
  }
  return o;
}

// ffmpeg reading JPEG frames on its standard input, writing H.264 MP4.
function encoder(o, temporary) {
  const args = ['-hide_banner', '-loglevel', 'error', '-y',
    '-f', 'image2pipe', '-framerate', String(o.fps), '-c:v', 'mjpeg', '-i', '-',
    '-c:v', 'libx264', '-preset', 'medium', '-crf', '20', '-pix_fmt', 'yuv420p',
    '-movflags', '+faststart', '-f', 'mp4', temporary];
  const ffmpeg = spawn(process.env.AQUASIM_FFMPEG || 'ffmpeg', args,
    { stdio: ['pipe', 'inherit', 'pipe'] });
  let errors = '';
  ffmpeg.stderr.on('data', (d) => { errors += d; });
  const done = new Promise((resolve, reject) => {
    ffmpeg.on('error', (e) => reject(new Error(
      `ffmpeg: ${e.message} (Debian: apt-get install ffmpeg)`)));
    ffmpeg.on('close', (code) => (code === 0 ? resolve()
      : reject(new Error(`ffmpeg exited ${code}: ${errors.trim()}`))));
  });
  return { ffmpeg, done };
}

async function main() {
  const o = options(process.argv.slice(2));
  const { browser, tab, problems } = await openReplay(o.page,
    { width: o.width, height: o.height, video: true });
  const temporary = path.join(path.dirname(path.resolve(o.out)),
    `.${path.basename(o.out)}.tmp.mp4`);
  try {
    if (problems.length) fail(problems.join('\n'));
    const info = await tab.evaluate(({ camera, layout }) => {
      const a = window.aquasimReplay;
      if (layout) a.setLayout(layout);
      a.setTime(a.info().start);
      a.cameraPreset(camera);
      return a.info();
    }, { camera: o.camera, layout: o.layout });
    const start = o.start ?? info.start, end = Math.min(o.end ?? info.end, info.end);
    if (!(end > start)) fail(`nothing to record between ${start} and ${end} s`);
    const frames = Math.floor(((end - start) * o.fps) / o.speed) + 1;
    const { ffmpeg, done } = encoder(o, temporary);
    for (let i = 0; i < frames; ++i) {
      await tab.evaluate((t) => {
        window.aquasimReplay.setTime(t);
        window.aquasimReplay.render();
      }, Math.min(start + (i * o.speed) / o.fps, end));
      const frame = await tab.screenshot({ type: 'jpeg', quality: 95 });
      if (!ffmpeg.stdin.write(frame)) await new Promise((r) => ffmpeg.stdin.once('drain', r));
    }
    ffmpeg.stdin.end();
    await done;
    fs.renameSync(temporary, o.out);
    process.stderr.write(`${o.out}: ${frames} frames, ${o.width}x${o.height} at ${o.fps} ` +
      `frames/s, ${start.toFixed(2)}-${end.toFixed(2)} s at ${o.speed}x\n`);
  } catch (e) {
    fs.rmSync(temporary, { force: true });
    throw e;
  } finally {
    await browser.close();
  }
}

main().catch((e) => {
  process.stderr.write(`${e.message.startsWith('record.mjs') ? '' : 'record.mjs: '}${e.message}\n`);
  process.exit(1);
});
