// The render-farm unit: renders frames of a project without a person, through the studio's own
// core and shaders in headless Chromium (docs/render-farm.md). Usage:
//   scripts/render PROJECT.json --out DIR --format png|webm|gif --frames A-B [--size WxH]
// PNGs are written one file per frame (NAME_0007.png, numbered by the frame, so ranges rendered
// apart join by copying); webm and gif write one file for the range. Each file appears under its
// final name only once it is whole (written beside it, then renamed). Exit codes: 0 done,
// 1 bad arguments, 2 the project cannot be opened or rendered, 3 the browser failed.
import { mkdirSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

import { startServer } from './serve.mjs';

const USAGE = 'usage: scripts/render PROJECT.json --out DIR --format png|webm|gif --frames A-B [--size WxH]';

function fail(code, message) {
  process.stderr.write(`render: ${message}\n`);
  process.exit(code);
}

function parseArgs(argv) {
  const args = { format: 'png', frames: '', size: null };
  const rest = [...argv];
  while (rest.length) {
    const a = rest.shift();
    const value = () => (rest.length ? rest.shift() : fail(1, `${a} needs a value\n${USAGE}`));
    if (a === '--out') args.out = value();
    else if (a === '--format') args.format = value();
    else if (a === '--frames') args.frames = value();
    else if (a === '--size') args.size = value();
    else if (a === '--help' || a === '-h') { process.stdout.write(`${USAGE}\n`); process.exit(0); }
    else if (a.startsWith('--')) fail(1, `unknown option ${a}\n${USAGE}`);
    else if (!args.project) args.project = a;
    else fail(1, `one project at a time (got ${args.project} and ${a})`);
  }
  if (!args.project) fail(1, `no project given\n${USAGE}`);
  if (!args.out) fail(1, `no --out directory given\n${USAGE}`);
  if (!['png', 'webm', 'gif'].includes(args.format)) fail(1, `--format is png, webm or gif, not ${args.format}`);
  if (args.size !== null) {
    const m = /^(\d+)x(\d+)$/.exec(args.size);
    if (!m) fail(1, `--size is WxH in px (e.g. 1920x1080), not ${args.size}`);
    args.size = { width: Number(m[1]), height: Number(m[2]) };
  }
  return args;
}

const args = parseArgs(process.argv.slice(2));
let text;
try {
  text = readFileSync(args.project, 'utf8');
} catch (e) {
  fail(2, `cannot read ${args.project}: ${e.message}`);
}

const server = await startServer(0);
let browser;
let code = 0;
try {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true,
    // As the browser tests run it: software GL, so every machine draws the same pixels.
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const page = await browser.newPage({ viewport: { width: 1000, height: 800 } });
  page.on('pageerror', (e) => process.stderr.write(`render: page error: ${e.message}\n`));
  await page.goto(`http://127.0.0.1:${server.address().port}/`);
  await page.evaluate(() => window.inkbetween.ready);
  const opened = await page.evaluate((t) => window.inkbetween.loadProject(t), text);
  if (!opened.ok) throw Object.assign(new Error(`${args.project} cannot be opened: ${opened.error}`), { exitCode: 2 });
  if (args.size) {
    const r = await page.evaluate((s) => window.inkbetween.setOutput(s), args.size);
    if (!r.ok) throw Object.assign(new Error(`--size ${args.size.width}x${args.size.height}: ${r.error}`), { exitCode: 1 });
  }
  const timeline = await page.evaluate(() => window.inkbetween.timeline());
  const range = /^(\d+)(?:-(\d+))?$/.exec(args.frames.trim());
  const from = range ? Number(range[1]) : 0;
  const to = range ? Number(range[2] ?? range[1]) : timeline.frameCount - 1;
  if (args.frames.trim() && !range) throw Object.assign(new Error(`--frames is A-B or N, not ${args.frames}`), { exitCode: 1 });
  if (from > to) throw Object.assign(new Error(`--frames ${from}-${to} runs backwards`), { exitCode: 1 });
  if (to > timeline.frameCount - 1)
    throw Object.assign(new Error(`frame ${to} is past the last frame (${timeline.frameCount - 1})`), { exitCode: 2 });
  mkdirSync(args.out, { recursive: true });
  // Written beside its final name and renamed when whole: a killed job leaves no file that
  // looks finished (only .partial ones, which a rerun overwrites).
  const put = (name, base64) => {
    const final = join(args.out, name), partial = `${final}.partial`;
    writeFileSync(partial, Buffer.from(base64, 'base64'));
    renameSync(partial, final);
  };
  const exportFile = (options) => page.evaluate((o) => window.inkbetween.exportFile(o), options);
  if (args.format === 'png') {
    for (let f = from; f <= to; ++f) {
      const r = await exportFile({ format: 'png', frames: String(f) });
      if (!r.ok) throw Object.assign(new Error(`frame ${f}: ${r.error}`), { exitCode: 2 });
      put(r.name, r.base64);
      process.stderr.write(`render: ${r.name} (${f - from + 1} of ${to - from + 1})\n`);
    }
  } else {
    const r = await exportFile({ format: args.format, frames: `${from}-${to}` });
    if (!r.ok) throw Object.assign(new Error(r.error), { exitCode: 2 });
    const name = r.name.replace(/\.(webm|gif)$/, `_${String(from).padStart(4, '0')}-${String(to).padStart(4, '0')}.$1`);
    put(name, r.base64);
    process.stderr.write(`render: ${name} (${to - from + 1} frames)\n`);
  }
} catch (e) {
  process.stderr.write(`render: ${e.message}\n`);
  code = e.exitCode ?? 3;
} finally {
  await browser?.close();
  await new Promise((ok) => server.close(ok));
}
process.exit(code);
