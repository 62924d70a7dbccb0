// One stroke of a big drawing edited in the real browser. The document mesh rewrites only that
// stroke's data and the GL backend uploads only its ranges (docs/rendering.md, "Caching and dirty
// ranges"); after the edits the canvas must show exactly what the same strokes show laid out
// afresh (the view zoomed away and back re-tessellates every stroke into a fresh layout), pixel
// for pixel, within the draw calls the layout allows.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { differingPixels, line, startStudio } from './support/studio_page.mjs';

let run, studio;
const view = { panX: 0, panY: 0, zoom: 1, rotation: 0 };

before(async () => {
  run = await startStudio();
  studio = run.studio;
});
after(async () => { await run?.close(); });

// `project` with its strokes copied over a grid of `cols` x `rows` cells `step` px apart, fresh
// ids, each copy's line colour a little different so the drawing order shows where they cross.
function spread(project, cols, rows, step) {
  const strokes = [];
  let next = project.nextId;
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      for (const s of project.strokes) {
        const t = structuredClone(s);
        t.id = `s${next++}`;
        const dx = c * step[0], dy = r * step[1];
        for (let i = 0; i < t.path.points.length; i += 2) { t.path.points[i] += dx; t.path.points[i + 1] += dy; }
        for (let i = 0; i < t.samples.length; i += 6) { t.samples[i] += dx; t.samples[i + 1] += dy; }
        t.style = { ...(t.style ?? {}), color: [(c * 37 % 100) / 120, (r * 53 % 100) / 120, 0.3, 0.85] };
        strokes.push(t);
      }
    }
  }
  return { ...project, strokes, nextId: next };
}

// The canvas after the edits so far, then after every stroke was laid out afresh (zoomed away
// past the zoom bucket and back), and the draw calls of the edited frame. The selection and the
// tool's cursor are put away first: they are drawn over the ink.
async function expectAsLaidOutAfresh(what) {
  await studio.call((ib) => { ib.clearSelection(); ib.setTool('pen'); });
  const edited = await studio.pixels();
  const stats = await studio.stats();
  await studio.call((ib, v) => ib.setView({ ...v, zoom: 0.4 }), view);
  await studio.settle();
  await studio.call((ib, v) => ib.setView(v), view);
  const fresh = await studio.pixels();
  assert.equal(differingPixels(edited, fresh, 0), 0, `${what}: the canvas shows what a fresh layout shows`);
  assert.ok(stats.drawCalls <= 8, `${what}: ${stats.drawCalls} draw calls`);
  return edited;
}

async function tapAt(p) {
  await studio.stroke([p, p], { pointerType: 'pen' });
}

test('a thousand strokes, then one of them moved, grown, recoloured, deleted, erased and drawn over', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 2, maxWidth: 7 }); });
  await studio.call((ib, v) => ib.setView(v), view);
  await studio.stroke(line([20, 20], [70, 45], 20, 0.3, 0.9));
  await studio.stroke(line([20, 50], [75, 25], 20, 0.8, 0.4));
  await studio.stroke(line([30, 15], [40, 60], 12, 0.6));
  await studio.stroke(line([15, 35], [80, 38], 16, 0.5));
  const small = await studio.call((ib) => ib.getProject());
  assert.equal(small.strokes.length, 4);
  // Copies filling the canvas (what lies off it would not show in the comparison).
  const step = [Math.floor((studio.box.width - 90) / 16), Math.floor((studio.box.height - 70) / 16)];
  const big = spread(small, 16, 16, step);
  assert.deepEqual(await studio.call((ib, p) => ib.loadProject(p), big), { ok: true });
  await studio.call((ib, v) => ib.setView(v), view);
  assert.equal((await studio.stats()).strokes, 1024);
  const opened = await expectAsLaidOutAfresh('opened');

  // A stroke in the middle tapped and dragged with the select tool, by real pen events.
  await studio.call((ib) => ib.setTool('select'));
  const middle = big.strokes[4 * (8 * 16 + 8)];
  const at = { x: middle.path.points[0] + 1, y: middle.path.points[1] };
  await tapAt(at);
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1);
  await studio.stroke(line([at.x, at.y], [at.x + 35, at.y + 20], 12, 0.5));
  const dragged = await expectAsLaidOutAfresh('dragged');
  at.x += 35;
  at.y += 20;
  assert.ok(differingPixels(dragged, opened, 0) > 50, 'the drag moved ink');

  // Grown past the room its data has, one stroke after another across the sheet: each goes to the
  // end of the index array, until the array is laid out afresh.
  for (let k = 0; k < 9; k++) {
    const s = big.strokes[4 * (k * 29 % 256) + 1];
    await studio.call((ib) => ib.setTool('select'));
    await tapAt({ x: s.path.points[0], y: s.path.points[1] });
    assert.equal(await studio.call((ib) => ib.selectionCount()), 1, `grown ${k}: a stroke tapped`);
    await studio.call((ib) => ib.transformSelection({ dx: 0, dy: 0, rotate: 25, scaleX: 1.7, scaleY: 1.7 }));
    const stats = await studio.stats();
    assert.ok(stats.drawCalls <= 8, `grown ${k}: ${stats.drawCalls} draw calls`);
    if (k === 3 || k === 8) await expectAsLaidOutAfresh(`grown ${k}`);
  }

  // Recoloured through the Selection panel's colour.
  await studio.call((ib) => ib.setTool('select'));
  await tapAt(at);
  await studio.openSection('selection');
  await studio.page.getByTestId('selection-color').evaluate((e) => { e.value = '#d02020'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  await expectAsLaidOutAfresh('recoloured');

  // Deleted, undone, redone.
  await studio.call((ib) => ib.setTool('select'));
  await tapAt(at);
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1);
  await studio.call((ib) => ib.deleteSelection());
  await expectAsLaidOutAfresh('deleted');
  await studio.call((ib) => ib.undo());
  await expectAsLaidOutAfresh('undone');
  await studio.call((ib) => ib.redo());
  await expectAsLaidOutAfresh('redone');

  // Partial erasing cuts strokes in two where the eraser crosses them.
  await studio.call((ib) => { ib.setTool('eraser'); ib.setBrush({ eraserMode: 'partial', eraserSize: 6 }); });
  await studio.stroke(line([0.3 * studio.box.width, 0.3 * studio.box.height], [0.6 * studio.box.width, 0.34 * studio.box.height], 40, 0.5));
  await expectAsLaidOutAfresh('erased');

  // A new stroke drawn over the middle, then taken back.
  await studio.call((ib) => ib.setTool('pen'));
  await studio.stroke(line([0.25 * studio.box.width, 0.55 * studio.box.height], [0.7 * studio.box.width, 0.47 * studio.box.height], 50, 0.7));
  await expectAsLaidOutAfresh('drawn');
  await studio.call((ib) => ib.undo());
  await expectAsLaidOutAfresh('drawing undone');
  assert.deepEqual(studio.errors, []);
});
