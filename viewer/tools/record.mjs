// Renders a replay page frame by frame in headless Chromium and encodes the
// frames as an H.264 MP4 with ffmpeg (Debian's). Each frame is the page in
// video mode (the scene and its clock) at replay time start + i·speed/fps;
// frames are rendered one by one, so the video's timing is exact whatever
// the machine's speed.
//   node record.mjs PAGE OUT.mp4 [--fps 30] [--width 1280] [--height 720]
//        [--speed 1] [--start T] [--end T] [--camera oblique|side|front|top]
//        [--layout side|overlay] [--input FILE]...
// OUT follows aquasim's rules for outputs (src/io/output_paths.h), checked
// before the browser starts: it may not be PAGE or an --input (the results
// file the page was made from), by device and inode when it exists, by
// normalised path otherwise, so also through hard and symbolic links; an
// existing OUT must be a regular file (never a directory, device such as
// /dev/null, FIFO or socket); ffmpeg encodes into a temporary file next to
// OUT's final target, renamed over it when complete (through a symbolic
// link, the link stays and its target is replaced).
import { spawn } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';

const OPTIONS = ['fps', 'width', 'height', 'speed', 'start', 'end', 'camera', 'layout', 'input'];
const TEXT_OPTIONS = ['camera', 'layout'];
const NAME_MAX = 255;

function fail(message) {
  throw new Error(`record.mjs: ${message}`);
}

function statOrNull(file) {
  try {
    return fs.statSync(file, { bigint: true });
  } catch {
    return null;
  }
}

function kind(info) {
  if (info.isDirectory()) return 'a directory';
  if (info.isCharacterDevice()) return 'a character device';
  if (info.isBlockDevice()) return 'a block device';
  if (info.isFIFO()) return 'a FIFO (named pipe)';
  if (info.isSocket()) return 'a socket';
  return 'not a regular file';
}

// The absolute form of a path that may not exist yet, its directory's links
// resolved.
function normal(file) {
  try {
    return fs.realpathSync(file);
  } catch {
    let directory = path.resolve(path.dirname(file));
    try {
      directory = fs.realpathSync(directory);
    } catch { /* a missing directory: compared as written */ }
    return path.join(directory, path.basename(file));
  }
}

// `out` with every symbolic link at its end followed (a dangling one too:
// its target is where the file will be made).
function followLinks(option, out) {
  let current = out;
  for (let hop = 0; hop < 40; ++hop) {
    let info;
    try {
      info = fs.lstatSync(current);
    } catch {
      return current;
    }
    if (!info.isSymbolicLink()) return current;
    const target = fs.readlinkSync(current);
    current = path.isAbsolute(target) ? target : path.join(path.dirname(current), target);
  }
  return fail(`${option}: '${out}': too many levels of symbolic links`);
}

// Checks the output path (given as `option`) and returns where it is written.
function claimOutput(option, out, inputs) {
  if (!out) fail(`${option}: the path is empty: name the file to write`);
  const notRegular = (info) => fail(`${option}: '${out}' is ${kind(info)}: record.mjs writes a ` +
    'complete file and renames it into place, and never replaces a directory, device, FIFO or ' +
    "socket; give a regular file's path");
  // What the path reaches as the system follows its links (/dev/stdout on a
  // pipe ends at a pipe with no name to follow by hand).
  const reached = statOrNull(out);
  if (reached && !reached.isFile()) notRegular(reached);
  const target = followLinks(option, out);
  const directory = path.dirname(target);
  if (!statOrNull(directory)?.isDirectory()) {
    fail(`${option}: cannot write '${out}': directory '${directory}' does not exist`);
  }
  const info = statOrNull(target);
  if (info && !info.isFile()) notRegular(info);
  const name = path.basename(target);
  if (Buffer.byteLength(name) > NAME_MAX) {
    fail(`${option}: the file name '${name}' is ${Buffer.byteLength(name)} bytes long; this ` +
      `file system allows ${NAME_MAX}: choose a shorter name`);
  }
  for (const input of inputs) {
    const other = statOrNull(input);
    const same = info ? other !== null && other.dev === info.dev && other.ino === info.ino
      : normal(input) === normal(target);
    if (same) {
      fail(`${option}: '${out}' is the input file '${input}': writing there would destroy it; ` +
        'choose another output');
    }
  }
  return target;
}

// A new, empty temporary file next to `target` (".NAME.tmp-PID-RANDOM", the
// name shortened with a hash of it when it would be too long), made here
// so that no other file of that name is written through.
function temporaryFile(target) {
  const suffix = `.tmp-${process.pid}-${crypto.randomBytes(4).toString('hex')}`;
  let name = path.basename(target);
  const room = NAME_MAX - 1 - suffix.length;
  if (Buffer.byteLength(name) > room) {
    const hash = `~${crypto.createHash('sha1').update(name).digest('hex').slice(0, 16)}`;
    name = Buffer.from(name).subarray(0, room - hash.length).toString().replace(/\uFFFD$/, '');
    name += hash;
  }
  const temporary = path.join(path.dirname(target), `.${name}${suffix}`);
  fs.closeSync(fs.openSync(temporary, 'wx', 0o666));
  return temporary;
}

function options(argv) {
  const [page, out, ...rest] = argv;
  if (!page || !out) {
    fail('usage: record.mjs PAGE OUT.mp4 [--fps N] [--width W] [--height H] [--speed S] ' +
      '[--start T] [--end T] [--camera NAME] [--layout side|overlay]');
  }
  const o = { page, out, fps: 30, width: 1280, height: 720, speed: 1, camera: 'oblique',
    inputs: [page] };
  for (let i = 0; i < rest.length; i += 2) {
    const key = rest[i].replace(/^--/, '');
    const value = rest[i + 1];
    if (!OPTIONS.includes(key) || value === undefined) {
      fail(`unknown or incomplete option ${rest[i]}`);
    }
    if (key === 'input') {
      o.inputs.push(value);
      continue;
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
  claimOutput('OUT', o.out, o.inputs);
  // Loaded once OUT is known to be writable: a refusal costs no browser.
  const { openReplay } = await import('./browser.mjs');
  const { browser, tab, problems } = await openReplay(o.page,
    { width: o.width, height: o.height, video: true });
  let temporary = null;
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
    temporary = temporaryFile(claimOutput('OUT', o.out, o.inputs));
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
    fs.renameSync(temporary, claimOutput('OUT', o.out, o.inputs));
    temporary = null;
    process.stderr.write(`${o.out}: ${frames} frames, ${o.width}x${o.height} at ${o.fps} ` +
      `frames/s, ${start.toFixed(2)}-${end.toFixed(2)} s at ${o.speed}x\n`);
  } catch (e) {
    if (temporary) fs.rmSync(temporary, { force: true });
    throw e;
  } finally {
    await browser.close();
  }
}

main().catch((e) => {
  process.stderr.write(`${e.message.startsWith('record.mjs') ? '' : 'record.mjs: '}${e.message}\n`);
  process.exit(1);
});
