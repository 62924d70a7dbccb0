// The page's cold start-up (navigation to ready in a fresh browser context: no HTTP cache) of two
// checkouts of the studio, alternated round by round so the machine's drift falls on both:
//   node bench/startup_ab.mjs BEFORE_TREE AFTER_TREE   (each built: public/build/inkbetween.*)
// Used for issue 12's "the export adds nothing to start-up" (docs/performance.md).
import { chromium } from 'playwright-core';
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const [beforeTree, afterTree] = process.argv.slice(2);
if (!beforeTree || !afterTree) throw new Error('usage: node bench/startup_ab.mjs BEFORE_TREE AFTER_TREE');
const trees = { before: beforeTree, after: afterTree };
const servers = {};
for (const [k, root] of Object.entries(trees)) servers[k] = await (await import(`${root}/scripts/serve.mjs`)).startServer(0);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS, headless: true });
const times = { before: [], after: [] };
for (let round = 0; round < 13; ++round) {
  for (const k of round % 2 ? ['after', 'before'] : ['before', 'after']) {
    const ctx = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await ctx.newPage();
    await page.goto(`http://127.0.0.1:${servers[k].address().port}/`);
    const t = await page.evaluate(async () => { await window.inkbetween.ready; return performance.now(); });
    if (round > 0) times[k].push(t);  // round 0 warms the HTTP cache and V8's code cache
    await ctx.close();
  }
}
const med = (a) => a.sort((x, y) => x - y)[Math.floor(a.length / 2)];
console.log(JSON.stringify({ before: med(times.before), after: med(times.after), runs: times }));
await browser.close();
for (const s of Object.values(servers)) s.close();
