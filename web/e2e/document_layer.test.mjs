// The GL backend keeps the document layer's pixels while only the live stroke and the overlay
// change, and puts back and redraws only what those touched (docs/rendering.md, "The document
// layer kept"). Mid-stroke, the canvas must show exactly what a frame drawn from scratch shows:
// the view is zoomed away and back while the pen is still down, which draws everything afresh.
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

function sendPen(type, p, buttons) {
  return studio.cdp.send('Input.dispatchMouseEvent', {
    type, x: studio.box.x + p.x, y: studio.box.y + p.y, button: 'left', buttons, clickCount: 1,
    pointerType: 'pen', force: p.pressure ?? 0.5, tiltX: 0, tiltY: 0,
  });
}

// The canvas now, then drawn afresh (zoomed away past the tessellation bucket and back), with
// the pen held down all along.
async function expectAsDrawnAfresh(what) {
  const kept = await studio.pixels();
  await studio.call((ib, v) => ib.setView({ ...v, zoom: 0.4 }), view);
  await studio.settle();
  await studio.call((ib, v) => ib.setView(v), view);
  const fresh = await studio.pixels();
  assert.equal(differingPixels(kept, fresh, 0), 0, `${what}: the canvas shows what a frame drawn afresh shows`);
  return kept;
}

async function drawHeld(points, what) {
  await sendPen('mousePressed', points[0], 1);
  const chunks = 4;
  const per = Math.ceil((points.length - 1) / chunks);
  let before = null;
  for (let k = 0; k < chunks; k++) {
    // Each chunk arrives over several frames: the layer is kept from the second of them on.
    const part = points.slice(1 + k * per, 1 + (k + 1) * per);
    for (let i = 0; i < part.length; i++) {
      await sendPen('mouseMoved', part[i], 1);
      if (i % 4 === 3) await studio.settle();
    }
    await studio.settle();
    const stats = await studio.call((ib) => ib.stats());
    assert.equal(stats.layer, 'kept', `${what}, part ${k + 1}: the frame was drawn over the kept layer`);
    const now = await expectAsDrawnAfresh(`${what}, part ${k + 1} of ${chunks}`);
    if (before) assert.ok(differingPixels(before, now, 0) > 0, `${what}: part ${k + 1} inked something new`);
    before = now;
  }
  await sendPen('mouseReleased', points.at(-1), 0);
  await studio.settle();
  const stats = await studio.call((ib) => ib.stats());
  await expectAsDrawnAfresh(`${what}, the pen lifted`);
  return stats.layer;
}

test('strokes drawn over a full sheet, with the pen, the paint brush and a selection shown', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 2, maxWidth: 8 }); });
  await studio.call((ib, v) => ib.setView(v), view);
  const w = studio.box.width, h = studio.box.height;
  // A sheet of crossing strokes under everything.
  for (let k = 0; k < 12; k++) {
    await studio.stroke(line([0.05 * w, (0.06 + 0.075 * k) * h], [0.95 * w, (0.1 + 0.07 * k) * h], 24, 0.4, 0.9));
  }
  for (let k = 0; k < 8; k++) {
    await studio.stroke(line([(0.1 + 0.11 * k) * w, 0.04 * h], [(0.12 + 0.1 * k) * w, 0.95 * h], 24, 0.8, 0.3));
  }
  assert.equal((await studio.stats()).strokes, 20);

  // A pen stroke winding across the sheet, checked four times before the pen lifts.
  const wind = [];
  for (let i = 0; i <= 80; i++) {
    const t = i / 80;
    wind.push({ x: (0.15 + 0.7 * t) * w, y: (0.5 + 0.3 * Math.sin(t * 9)) * h, pressure: 0.3 + 0.6 * t });
  }
  assert.equal(await drawHeld(wind, 'pen'), 'laid-on-top', 'the pen-up drew the new stroke over the kept layer');
  assert.equal((await studio.stats()).strokes, 21);

  // The paint brush: its live dabs go through the coverage target onto the frame.
  await studio.call((ib) => { ib.setBrushStyle({ kind: 'paint' }); ib.setBrush({ minWidth: 6, maxWidth: 18 }); });
  const loop = [];
  for (let i = 0; i <= 60; i++) {
    const a = (i / 60) * Math.PI * 1.8;
    loop.push({ x: 0.5 * w + 0.3 * w * Math.cos(a), y: 0.45 * h + 0.3 * h * Math.sin(a), pressure: 0.7 });
  }
  await drawHeld(loop, 'paint brush');

  // A stroke drawn while another is selected (its handles are in the overlay).
  await studio.call((ib) => { ib.setBrushStyle({ kind: 'solid' }); ib.setTool('select'); });
  await studio.stroke([{ x: wind[40].x, y: wind[40].y }, { x: wind[40].x, y: wind[40].y }]);
  await studio.call((ib) => ib.setTool('pen'));
  await drawHeld(line([0.1 * w, 0.9 * h], [0.9 * w, 0.15 * h], 40, 0.9, 0.2), 'pen, a stroke selected');
  // Undone: the stroke on top taken away again, the layer drawn whole.
  await studio.call((ib) => ib.undo());
  await expectAsDrawnAfresh('undone');
  assert.deepEqual(studio.errors, []);
});
