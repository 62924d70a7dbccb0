// The level 3 tools in the browser, driven by real pen events through the DevTools protocol and
// the Groups, Deform and Pose controls: lasso part of a drawing, turn it with the numeric field,
// bend it with two strokes, and check on screen and in the saved project that only that part
// changed; a named group survives a reload and restores in another extreme; a hierarchy turned
// in the pose panel carries its child.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { differingPixels, line, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

/// A closed pen loop through the corners of a box.
function boxLoop(x0, y0, x1, y1) {
  const c = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]];
  return c.slice(1).flatMap((p, i) => line(c[i], p, 16).slice(i === 0 ? 0 : 1));
}

const curvesById = (strokes) => Object.fromEntries(strokes.map((s) => [s.id, s]));

/// The path of curve `id` in the picture shown now (an extreme, an in-between, the camera's).
const shownPath = (id) => studio.page.evaluate((curve) => {
  const ib = window.inkbetween;
  ib.renderNow();
  for (let i = 0; ; i++) {
    const p = ib.drawingPath(i);
    if (!p || p.id.endsWith(curve)) return p;
  }
}, id);

async function drawThree() {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 3, maxWidth: 6, stabiliser: 0 }); });
  await studio.stroke(line([80, 120], [300, 140], 40, 0.6));   // far away, top left
  // Wavy, so it fits to many segments and its far part keeps its own control points.
  await studio.stroke(line([300, 320], [720, 320], 120, 0.6).map((p, i) => ({ ...p, y: p.y + 14 * Math.sin(i / 3) })));
  await studio.stroke(line([80, 560], [300, 540], 40, 0.6));   // far away, bottom left
  return studio.call((ib) => ib.getProject().strokes);
}

async function clickApply(fields) {
  for (const [id, v] of Object.entries(fields)) await studio.page.getByTestId(id).fill(String(v));
  await studio.page.getByTestId('point-apply').click();
  await studio.settle();
}

test('lasso the end of a line with the pen, turn it, bend it with two strokes: only that part changes', async () => {
  const before = await drawThree();
  const shot0 = await studio.pixels();
  await studio.page.keyboard.press('g');
  assert.equal(await studio.call((ib) => ib.getTool()), 'group');
  await studio.stroke(boxLoop(560, 260, 760, 380));
  const picked = await studio.call((ib) => ib.pointPick());
  assert.deepEqual(picked.map((p) => p.curveId), [before[1].id], 'only the long line has points in the loop');
  assert.match(await studio.textMatching('group-pick-count', /\d+ points picked/), /\d+ points picked/);

  await clickApply({ 'point-rotate': 30 });
  const turned = await studio.call((ib) => ib.getProject().strokes);
  assert.deepEqual(turned[0], before[0]);
  assert.deepEqual(turned[2], before[2]);
  assert.notDeepEqual(turned[1].path.points, before[1].path.points);
  assert.equal(await studio.page.getByTestId('point-rotate').inputValue(), '0', 'the field is ready for the next turn');

  await studio.page.keyboard.press('d');
  await studio.page.getByTestId('deform-global').click();
  assert.equal(await studio.call((ib) => ib.deformSettings().local), false);
  const ends = turned[1].path.points;
  const [ex, ey] = [ends.at(-2), ends.at(-1)];
  const src = line([600, 320], [ex, ey], 30);
  await studio.stroke(src);
  assert.ok(await studio.call((ib) => ib.deformSourceReady()), 'the first stroke is the source');
  assert.match(await studio.textMatching('deform-state', /bend/), /bend/);
  await studio.stroke(src.map((p, i) => ({ ...p, y: p.y - 40 * Math.sin((i / 30) * Math.PI) })));
  assert.equal(await studio.call((ib) => ib.toolMessage()), '');
  const bent = await studio.call((ib) => ib.getProject().strokes);
  assert.notDeepEqual(bent[1].path.points, turned[1].path.points, 'the deformation bent the picked part');
  // Unpicked control points of the long line never moved.
  const pickedSet = new Set(picked[0].indices);
  for (let k = 0; k < before[1].path.points.length / 2; k++) {
    if (pickedSet.has(k)) continue;
    assert.deepEqual(bent[1].path.points.slice(2 * k, 2 * k + 2), before[1].path.points.slice(2 * k, 2 * k + 2), `point ${k}`);
  }

  await studio.call((ib) => { ib.clearPointPick(); ib.setTool('pen'); });
  const shot2 = await studio.pixels();
  const far = (img) => ({ ...img, data: cropped(img, 0, 0, 440, img.height) });
  assert.equal(differingPixels(far(shot0), far(shot2), 0), 0, 'pixels far from the part are identical');
  const near = (img) => ({ ...img, data: cropped(img, 540, 200, 800, 420) });
  assert.ok(differingPixels(near(shot0), near(shot2)) > 50, 'the part itself looks different');

  // Saved and read back: the grouped line alone differs from the drawing as first drawn.
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  const reloaded = curvesById(await studio.call((ib) => ib.getProject().strokes));
  assert.deepEqual(Object.keys(reloaded), before.map((s) => s.id));
  assert.deepEqual(reloaded[before[0].id], before[0]);
  assert.deepEqual(reloaded[before[2].id], before[2]);
  assert.deepEqual(reloaded[before[1].id].path.points, bent[1].path.points);
});

/// The RGBA bytes of a rectangle of an image (same for both images compared).
function cropped(img, x0, y0, x1, y1) {
  const out = [];
  for (let y = y0; y < Math.min(y1, img.height); y++) {
    for (let x = x0; x < Math.min(x1, img.width); x++) {
      const o = (y * img.width + x) * 4;
      out.push(img.data[o], img.data[o + 1], img.data[o + 2], img.data[o + 3]);
    }
  }
  return out;
}

test('a named group survives save and reload and restores in another extreme of its model', async () => {
  await drawThree();
  await studio.call((ib) => { ib.selectAll(); ib.createModel('arm'); ib.setTool('group'); });
  await studio.stroke(boxLoop(560, 260, 760, 380));
  const pick = await studio.call((ib) => ib.pointPick());
  await studio.page.getByTestId('group-name').fill('hand');
  await studio.page.getByTestId('group-save').click();
  await studio.settle();
  const [group] = await studio.call((ib) => ib.groups());
  assert.equal(group.name, 'hand');

  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.call((ib) => { ib.selectModel(ib.models()[0].id); ib.setTool('group'); });
  assert.deepEqual((await studio.call((ib) => ib.modelGroups())).map((g) => g.name), ['hand']);
  const first = await studio.call((ib) => ib.sliders().editing);
  await studio.call((ib) => ib.setChannel('yaw', 90));
  await studio.page.getByTestId('extreme-create').click();
  await studio.settle();
  const second = await studio.call((ib) => ib.sliders().editing);
  assert.notEqual(second, first);
  await studio.page.getByTestId(`group-${group.id}`).locator('.name').click();
  await studio.settle();
  assert.deepEqual(await studio.call((ib) => ib.pointPick()), pick, 'the same points, found by curve and place');
  await clickApply({ 'point-dx': 40, 'point-dy': 0 });
  const extremes = await studio.call((ib) => ib.getProject().models[0].extremes);
  const [a, b] = [extremes.find((e) => e.id === first), extremes.find((e) => e.id === second)];
  for (let i = 0; i < a.curves.length; i++) {
    const picked = new Set(pick.find((p) => p.curveId === a.curves[i].id)?.indices ?? []);
    const pa = a.curves[i].path.points, pb = b.curves[i].path.points;
    for (let k = 0; k < pa.length / 2; k++) {
      const dx = picked.has(k) ? 40 : 0;
      assert.ok(Math.abs(pb[2 * k] - pa[2 * k] - dx) < 2e-3 && Math.abs(pb[2 * k + 1] - pa[2 * k + 1]) < 2e-3, `curve ${i} point ${k}`);
    }
  }
});

test('a refused transform shows the core\'s reason in the status line and changes nothing', async () => {
  await drawThree();
  await studio.call((ib) => ib.setTool('group'));
  await studio.stroke(boxLoop(560, 260, 760, 380));
  const before = await studio.call((ib) => ib.getProject());
  await clickApply({ 'point-sx': 0 });
  const message = await studio.call((ib) => ib.message());
  assert.equal(message.kind, 'error');
  assert.match(message.text, /scale of 0/);
  assert.deepEqual(await studio.call((ib) => ib.getProject()), before);
});

test('a hierarchy turned in the pose panel carries its child, keyed at the frame', async () => {
  await drawThree();
  await studio.call((ib) => { ib.selectAll(); ib.createModel('arm'); ib.setTool('group'); });
  await studio.stroke(boxLoop(440, 260, 760, 380));
  const upper = await studio.call((ib) => ib.saveGroup('upper arm', { exclusive: true }));
  await studio.stroke(boxLoop(620, 260, 760, 380));
  const fore = await studio.call((ib) => ib.saveGroup('forearm', { exclusive: true }));
  await studio.page.getByTestId(`group-parent-${fore}`).selectOption(upper);
  await studio.settle();
  assert.equal((await studio.call((ib) => ib.groups())).find((g) => g.id === fore).parentId, upper);
  await studio.page.getByTestId('scene-add-instance').click();
  const inst = await studio.call((ib) => ib.scene().instances[0].id);
  await studio.call((ib) => { ib.goToFrame(0); });
  const longLine = await studio.call((ib) => ib.getProject().models[0].extremes[0].curves[1].id);
  const still = await shownPath(longLine);
  assert.ok(still, 'the long line is in the camera picture');
  await studio.textMatching('group-angles', /upper arm/);
  await studio.page.getByTestId(`group-angle-${upper}`).evaluate((el) => {
    el.value = '45';
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await studio.settle();
  const track = (await studio.call((ib) => ib.timeline())).tracks.find((t) => t.object === inst && t.property === `group:${upper}`);
  assert.deepEqual(track.keys.map((k) => [k.frame, k.value]), [[0, 45]]);
  const posed = await shownPath(longLine);
  const n = still.points.length;
  assert.ok(Math.hypot(posed.points[0] - still.points[0], posed.points[1] - still.points[1]) < 1e-6, 'the line\'s start is in no group and stays');
  const moved = Math.hypot(posed.points[n - 2] - still.points[n - 2], posed.points[n - 1] - still.points[n - 1]);
  assert.ok(moved > 20, `the forearm's end turned with the upper arm (${moved.toFixed(1)} px)`);
  // The timeline lists each group's turn as a track of the instance, by name, with its keys.
  const row = (g) => studio.page.locator(`[data-testid="tl-rows"] .tl-row[data-object="${inst}"][data-property="group:${g}"]`);
  assert.equal(await row(upper).locator('.tl-label').textContent(), 'upper arm');
  assert.equal(await row(fore).locator('.tl-label').textContent(), 'forearm');
  assert.equal(await row(upper).getByTestId(`key-${inst}-group:${upper}-0`).count(), 1, 'the key is a diamond at frame 0');
  assert.equal(await row(fore).locator('.key').count(), 0, 'the forearm is not keyed');
  assert.equal(await row(upper).locator('.tl-value').inputValue(), '45');
});
