// The autosave's main-thread cost per committed edit, in the real browser (headless Chromium),
// in a 10,000-stroke document: the time from the core's changed records to the IndexedDB
// transaction issued (autosaveState().lastCommitMs, measured in the page around
// Autosave's taking of a change), for pen strokes drawn with real pen events, undo, recolour and
// delete. Budget (issue 12): under 2 ms per commit. Also the one-off cost of writing every record
// after an Open. Run by `scripts/bench browser-autosave`; figures as JSON lines like the other kernels.
import { bigSheetText } from './big_sheet.mjs';
import { line, startStudio } from '../web/e2e/support/studio_page.mjs';

const text = await bigSheetText();
const run = await startStudio({ width: 1400, height: 900 });
const { studio } = run;
const figure = (name, value, unit, note) => console.log(JSON.stringify({ kernel: 'browser', name, value: +value.toFixed(4), unit, note }));
const stats = () => studio.call((ib) => ib.autosaveState());
const stored = () => studio.call((ib) => ib.autosaveNow());

const t0 = Date.now();
await studio.call((ib, t) => ib.loadProject(t), text);
await stored();
const opened = await stats();
figure('autosave.open_10k', opened.lastCommitMs, 'ms', `every record taken after opening ${(text.length / 1e6).toFixed(1)} MB (10,000 strokes of 200 samples; one-off), ${Date.now() - t0} ms until stored`);

/// `n` commits made by `step(i)`, each stored before the next: the per-commit figures.
async function commits(name, n, step, note) {
  const ms = [];
  for (let i = 0; i < n; i++) {
    const before = (await stats()).commits;
    await step(i);
    await stored();
    const s = await stats();
    if (s.commits !== before + 1) throw new Error(`${name}: ${s.commits - before} changes taken for one commit`);
    ms.push(s.lastCommitMs);
  }
  ms.sort((a, b) => a - b);
  figure(`autosave.${name}.median`, ms[Math.floor(n / 2)], 'ms', `${note}: median of ${n}`);
  figure(`autosave.${name}.max`, ms.at(-1), 'ms', `${note}: longest of ${n}`);
}

await studio.call((ib) => { ib.setTool('pen'); ib.setView({ panX: 0, panY: 0, zoom: 1 }); });
await commits('pen_up', 30, (i) => studio.stroke(line([200 + i * 20, 300], [300 + i * 20, 400], 40, 0.6)),
  'a pen stroke (real pen events) on the 10,000-stroke sheet: its record, the last chunk of the drawing order, the head');
await commits('undo', 15, () => studio.call((ib) => ib.undo()), 'undo of a pen stroke: the last chunk of the order and the head written, the stroke deleted');
await studio.call((ib) => { ib.setTool('select'); });
await studio.stroke([{ x: 250, y: 350 }, { x: 250, y: 350 }], { pointerType: 'mouse' });
if (await studio.call((ib) => ib.selectionCount()) !== 1) throw new Error('the tap selected no stroke to recolour');
await commits('recolour', 15, (i) => studio.page.getByTestId('selection-color').fill(i % 2 ? '#d02020' : '#2020d0'),
  'a selected stroke recoloured from the panel: its record and the head');
await commits('delete', 10, async (i) => {
  await studio.call((ib) => ib.clearSelection());
  await studio.stroke([{ x: 270 + 20 * i, y: 350 }, { x: 270 + 20 * i, y: 350 }], { pointerType: 'mouse' });
  if (await studio.call((ib) => ib.selectionCount()) !== 1) throw new Error('the tap selected no stroke to delete');
  await studio.call((ib) => ib.deleteSelection());
}, 'a selected stroke deleted: its record deleted, every chunk of the order from its place on, the head');
const done = await stats();
figure('autosave.failures', done.failures, 'count', 'failed transactions over the run');
await run.close();
