// Every committed edit survives a reload: a pen stroke reloaded over at any moment from 0 to
// 600 ms after pen-up is there after the reload (100 tries, none lost); undo, delete and
// recolour survive; the autosave of a project reads back as exactly the text Save writes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { line, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

const strokeCount = () => studio.call((ib) => JSON.parse(ib.projectText()).strokes.length);
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

/// A pen stroke sent as the tablet would, returning right after the pen-up event (no frame awaited).
async function penStroke(points) {
  const send = (type, p, buttons) => studio.cdp.send('Input.dispatchMouseEvent', {
    type, x: studio.box.x + p.x, y: studio.box.y + p.y, button: 'left', buttons, clickCount: 1,
    pointerType: 'pen', force: p.pressure, tiltX: 0, tiltY: 0,
  });
  await send('mousePressed', points[0], 1);
  await Promise.all(points.slice(1).map((p) => send('mouseMoved', p, 1)));
  await send('mouseReleased', points.at(-1), 0);
}

// A small seeded generator, so a failing run can be repeated (the seed is in the message).
function random(seed) {
  let s = seed >>> 0;
  return () => { s = (s * 1664525 + 1013904223) >>> 0; return s / 2 ** 32; };
}

test('a stroke reloaded over at a random moment 0..600 ms after pen-up is never lost (100 tries)', async () => {
  await studio.call((ib) => ib.newProject());
  await studio.call((ib) => ib.autosaveNow());
  const seed = Number(process.env.SEED ?? Date.now() % 100000);
  const next = random(seed);
  const lost = [];
  const started = Date.now();
  const tries = Number(process.env.TRIES ?? 100);  // fewer only to try the test itself out
  for (let i = 0; i < tries; i++) {
    // Stratified: try i reloads somewhere in [6i, 6i + 6) ms, so the whole 0..600 ms is covered.
    const delay = 6 * (i + next());
    const y = 30 + (i % 25) * 24;
    const x = 60 + Math.floor(i / 25) * 200;
    await penStroke(line([x, y], [x + 150, y + 8], 12, 0.6));
    await sleep(delay);
    await studio.reload();
    const n = await strokeCount();
    if (n !== i + 1) lost.push({ try: i, delayMs: +delay.toFixed(1), strokes: n });
    if (n !== i + 1) await studio.call((ib, k) => { while (JSON.parse(ib.projectText()).strokes.length < k) ib.undo(); }, i + 1);
  }
  const seconds = (Date.now() - started) / 1000;
  console.log(`# ${tries} reloads in ${seconds.toFixed(1)} s, seed ${seed}: ${lost.length} lost`);
  assert.deepEqual(lost, [], `strokes lost (seed ${seed})`);
  assert.deepEqual(studio.errors, []);
});

test('undo, delete and recolour each survive an immediate reload', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  for (let i = 0; i < 3; i++) await studio.stroke(line([100, 100 + 60 * i], [400, 120 + 60 * i], 30, 0.7));
  // The text before the reload, for the one after (the history itself is not kept: a new page).
  const reloaded = async () => { const text = await studio.call((ib) => ib.projectText()); await studio.reload(); return text; };

  assert.equal(await studio.call((ib) => ib.undo()), true);
  let before = await reloaded();
  assert.equal(await strokeCount(), 2, 'the undone stroke stays undone');
  assert.equal(await studio.call((ib) => ib.projectText()), before, 'after undo');

  await studio.call((ib) => { ib.setTool('select'); });
  await studio.stroke([{ x: 250, y: 110, pressure: 0.5 }, { x: 250, y: 110, pressure: 0.5 }], { pointerType: 'mouse' });
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1, 'the first stroke is selected');
  await studio.page.getByTestId('selection-color').fill('#d02020');
  before = await reloaded();
  const colour = await studio.call((ib) => ib.getProject().strokes[0].style.color);
  assert.ok(colour[0] > 0.5 && colour[1] < 0.3, `recoloured red: ${colour}`);
  assert.equal(await studio.call((ib) => ib.projectText()), before, 'after recolour');

  await studio.call((ib) => { ib.setTool('select'); });
  await studio.stroke([{ x: 250, y: 110, pressure: 0.5 }, { x: 250, y: 110, pressure: 0.5 }], { pointerType: 'mouse' });
  await studio.call((ib) => ib.deleteSelection());
  before = await reloaded();
  assert.equal(await strokeCount(), 1, 'the deleted stroke stays deleted');
  assert.equal(await studio.call((ib) => ib.projectText()), before, 'after delete');

  // Delete, then undo the delete: the stroke's record comes back.
  await studio.call((ib) => { ib.selectAll(); ib.deleteSelection(); });
  assert.equal(await strokeCount(), 0);
  assert.equal(await studio.call((ib) => ib.undo()), true);
  before = await reloaded();
  assert.equal(await strokeCount(), 1, 'the stroke whose delete was undone is back');
  assert.equal(await studio.call((ib) => ib.projectText()), before, 'after undoing a delete');
});

test('a 2-stroke project reloads as exactly the text Save writes, and the store assembles into it', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.stroke(line([100, 100], [400, 140], 40, 0.7));
  await studio.stroke(line([100, 300], [400, 260], 40, 0.3));
  const saved = await studio.call((ib) => ib.projectText());
  await studio.call((ib) => ib.autosaveNow());
  assert.equal(await studio.call((ib) => ib.autosavedText()), saved);
  await studio.reload();
  assert.equal(await studio.call((ib) => ib.projectText()), saved);
  assert.match((await studio.call((ib) => ib.message())).text, /Restored/);
});

test('a commit writes only the records it changed, and says what it cost', async () => {
  const state = await studio.call((ib) => ib.autosaveState());
  assert.equal(state.owner, 'owner');
  await studio.stroke(line([100, 500], [400, 520], 20, 0.5));
  await studio.call((ib) => ib.autosaveNow());
  const after = await studio.call((ib) => ib.autosaveState());
  assert.equal(after.commits, state.commits + 1, 'one change taken for the pen-up');
  assert.equal(after.transactions, state.transactions + 1, 'in one transaction');
  assert.ok(after.lastCommitMs < 50, `${after.lastCommitMs} ms`);
});
