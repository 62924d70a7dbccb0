// The page's cold start-up in the real browser (headless Chromium, software GL): from the
// navigation's start to ready (module loaded, autosave restored, first frame drawn: the page's
// measure "inkbetween-ready"), each load in a fresh browser context (nothing in the HTTP cache or
// V8's code cache). Two cases: a new visitor (nothing stored) and an animator coming back to an
// autosaved drawing (the house example in IndexedDB, the HTTP cache and the service worker
// cleared first). The page's own marks say where the time went (web/src/startup_marks.js).
// Budget (issue 19): <= 1 s. Run by `scripts/bench ready`; figures as JSON lines.
//   node bench/page_ready_bench.mjs [--runs N] [--against TREE]
// --against TREE alternates every load with the checkout in TREE (built: public/build), served
// beside this one, so the machine's drift falls on both.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';

import { startServer } from '../scripts/serve.mjs';
import { STARTUP_STEPS } from '../web/src/startup_marks.js';

const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const arg = (name, fallback) => { const i = process.argv.indexOf(name); return i > 0 ? process.argv[i + 1] : fallback; };
const RUNS = Number(arg('--runs', 15));
const against = arg('--against', null);

const trees = { this: resolve(new URL('..', import.meta.url).pathname) };
if (against) trees.against = resolve(against);
const servers = {};
for (const [k, root] of Object.entries(trees)) {
  const { startServer: start } = k === 'this' ? { startServer } : await import(`${root}/scripts/serve.mjs`);
  servers[k] = await start(0);
}
const url = (k) => `http://127.0.0.1:${servers[k].address().port}/`;
const house = readFileSync(new URL('../public/examples/house.inkbetween.json', import.meta.url), 'utf8');

const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: FLAGS, headless: true });

/// What the page says about its start-up: ready (the measure, or ready's time where the page has
/// no such measure), the first frame shown, its marks, the HTML's arrival, the first paint and
/// the core's file fetched.
async function readStartup(page) {
  return page.evaluate(async () => {
    await window.inkbetween.ready;
    const readyAt = performance.getEntriesByName('inkbetween-ready')[0]?.duration ?? performance.now();
    // The first frame is on screen once the rendering update after ready has been committed:
    // a task queued from its animation frame callback runs after that commit.
    const shown = await new Promise((ok) => requestAnimationFrame(() => setTimeout(() => ok(performance.now()), 0)));
    const marks = Object.fromEntries(performance.getEntriesByType('mark')
      .filter((m) => m.name.startsWith('inkbetween-')).map((m) => [m.name.slice('inkbetween-'.length), m.startTime]));
    const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm'));
    return {
      ready: readyAt, shown, marks, restored: window.inkbetween.message().text,
      html: performance.getEntriesByType('navigation')[0].responseEnd,
      firstPaint: performance.getEntriesByType('paint')[0]?.startTime ?? NaN,
      wasmFetched: wasm?.responseEnd ?? NaN,
      strokes: window.inkbetween.stats().shownStrokes,
    };
  });
}

/// One cold load of `which` tree; `withAutosave`: the house example autosaved in that context
/// first, then the HTTP cache, the code cache and the service worker cleared.
async function coldLoad(which, withAutosave) {
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
  try {
    if (withAutosave) {
      const first = await context.newPage();
      await first.goto(url(which));
      await first.evaluate(async (text) => {
        await window.inkbetween.ready;
        window.inkbetween.loadProject(text);
        await window.inkbetween.autosaveNow();
        await window.inkbetween.offlineReady();  // then nothing registers the worker after this
        for (const r of await navigator.serviceWorker?.getRegistrations?.() ?? []) await r.unregister();
        for (const key of await caches.keys()) await caches.delete(key);
      }, house);
      const cdp = await context.newCDPSession(first);
      await cdp.send('Network.clearBrowserCache');
      await first.close();
    }
    const page = await context.newPage();
    await page.goto(url(which));
    const r = await readStartup(page);
    if (withAutosave && !/Restored/.test(r.restored)) throw new Error(`the autosave was not restored: ${r.restored}`);
    return r;
  } finally {
    await context.close();
  }
}

const quantile = (a, q) => { const s = [...a].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.floor(q * s.length))]; };
const figure = (name, value, unit, note) => console.log(JSON.stringify({ kernel: 'browser-ready', name, value: +value.toFixed(1), unit, note }));

for (const [label, withAutosave] of [['new visitor', false], ['autosaved house', true]]) {
  const loads = Object.fromEntries(Object.keys(trees).map((k) => [k, []]));
  await coldLoad('this', withAutosave);  // warms the browser's own processes (GPU, network), not the page's caches
  for (let i = 0; i < RUNS; ++i) {
    for (const k of i % 2 ? Object.keys(trees).reverse() : Object.keys(trees)) loads[k].push(await coldLoad(k, withAutosave));
  }
  for (const [k, rs] of Object.entries(loads)) {
    const who = against ? ` (${k === 'this' ? 'this checkout' : trees.against})` : '';
    const ready = rs.map((r) => r.ready);
    figure(`${label}${who}: ready`, quantile(ready, 0.5), 'ms', `median of ${rs.length} cold loads; p90 ${quantile(ready, 0.9).toFixed(0)} ms, fastest ${Math.min(...ready).toFixed(0)} ms`);
    const shown = rs.map((r) => r.shown);
    figure(`${label}${who}: first frame shown`, quantile(shown, 0.5), 'ms', `median; p90 ${quantile(shown, 0.9).toFixed(0)} ms (ready, then the browser's rendering update that puts the frame on screen)`);
    const at = (f) => quantile(rs.map(f), 0.5);
    const steps = [`html ${at((r) => r.html).toFixed(0)}`, `first paint ${at((r) => r.firstPaint).toFixed(0)}`,
      `core's file fetched ${at((r) => r.wasmFetched).toFixed(0)}`,
      ...STARTUP_STEPS.filter((s) => rs[0].marks[s] !== undefined).map((s) => `${s} ${at((r) => r.marks[s]).toFixed(0)}`)];
    figure(`${label}${who}: steps`, at((r) => r.ready), 'ms', `median time of each step from navigation: ${steps.join(', ')}`);
  }
}

await browser.close();
for (const s of Object.values(servers)) s.close();
