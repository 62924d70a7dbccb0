// Two tabs of the studio on one browser profile: the first writes the autosave, the second says
// that another tab holds it and that its own edits are not autosaved; Take over makes the second
// the one that writes, and the first says so and stops writing.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { line, startStudio } from './support/studio_page.mjs';

let run, first, second;
before(async () => { run = await startStudio(); first = run.studio; });
after(async () => { await run?.close(); });

const text = (tab) => tab.call((ib) => ib.projectText());
const stored = (tab) => tab.call(async (ib) => { await ib.autosaveNow(); return ib.autosavedText(); });
const note = (tab) => tab.page.getByTestId('autosave-state');
const owner = (tab) => tab.call((ib) => ib.autosaveState().owner);

test('the second tab says another tab holds the autosave, and its edits do not overwrite it', async () => {
  await first.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await first.stroke(line([100, 100], [400, 140], 30, 0.6));
  assert.equal(await owner(first), 'owner');
  assert.equal(await note(first).isVisible(), false);

  second = await run.openTab();
  await second.page.waitForFunction(() => window.inkbetween.autosaveState().owner !== 'waiting', null, { timeout: 10000 });
  assert.equal(await owner(second), 'elsewhere');
  assert.match(await note(second).textContent(), /Another tab of Inkbetween holds the autosave: what you do here is not autosaved/);
  assert.equal(await second.page.getByTestId('autosave-take-over').isVisible(), true);
  assert.equal(JSON.parse(await text(second)).strokes.length, 1, 'it opened what the first tab autosaved');

  await second.call((ib) => ib.setTool('pen'));
  await second.stroke(line([100, 300], [400, 340], 30, 0.6));
  await second.stroke(line([100, 400], [400, 440], 30, 0.6));
  await first.stroke(line([100, 200], [400, 240], 30, 0.6));
  assert.equal(await stored(first), await text(first), 'the first tab’s drawing is what is stored');
  assert.notEqual(await stored(second), await text(second));
});

test('Take over makes the second tab write its drawing, and the first says it no longer autosaves', async () => {
  await second.page.getByTestId('autosave-take-over').click();
  await second.page.waitForFunction(() => window.inkbetween.autosaveState().owner === 'owner', null, { timeout: 5000 });
  assert.equal(await note(second).isVisible(), false);
  assert.equal(await stored(second), await text(second), 'the second tab’s whole drawing replaced the autosave');

  await first.page.waitForFunction(() => window.inkbetween.autosaveState().owner === 'taken', null, { timeout: 5000 });
  assert.match(await note(first).textContent(), /Another tab of Inkbetween took over the autosave: what you do here is no longer autosaved/);
  await first.stroke(line([100, 500], [400, 540], 30, 0.6));
  assert.equal(JSON.parse(await text(first)).strokes.length, 3);
  assert.equal(await stored(first), await text(second), 'the first tab’s new stroke did not reach the autosave');

  await second.call((ib) => { ib.selectAll(); ib.deleteSelection(); });
  assert.equal(await stored(second), await text(second), 'the second tab keeps writing');
  assert.deepEqual(first.errors, []);
});
