// Canvas rotation in the real browser, driven by keys, R+drag, two-finger touch and pen events
// through the DevTools protocol: a stroke drawn on a turned paper lands under the pen and is
// saved in scene px; the selection frame, the Group tool's lasso, a paint brush and onion skins
// work turned; exports never turn. Screenshots at 0, 30 and 90 degrees go to $SHOTS (if set).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { line, rgbAt, startStudio } from './support/studio_page.mjs';

let run, studio, page, C;
before(async () => {
  run = await startStudio({ width: 1200, height: 1000 });
  studio = run.studio;
  page = studio.page;
  const v = await studio.call((ib) => ib.getView());
  C = { x: v.widthCss / 2, y: v.heightCss / 2 };  // everything is drawn near the centre, so it stays on the canvas turned
});
/// The canvas point (dx, dy) from the canvas centre, as [x, y].
const at = (dx, dy) => [C.x + dx, C.y + dy];
after(async () => { await run?.close(); });

const view = () => studio.call((ib) => ib.getView());
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} is not ${b} (±${tol})`);

// Scene -> canvas CSS px and back for a view (screen = R(rotation) * scene * zoom + pan).
function toScreen(v, p) {
  const a = (v.rotation * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return { x: (c * p.x - s * p.y) * v.zoom + v.panX, y: (s * p.x + c * p.y) * v.zoom + v.panY };
}
function toScene(v, p) {
  const a = (v.rotation * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  const dx = (p.x - v.panX) / v.zoom, dy = (p.y - v.panY) / v.zoom;
  return { x: c * dx + s * dy, y: -s * dx + c * dy };
}

async function shot(name) {
  const dir = process.env.SHOTS;
  if (!dir) return;
  writeFileSync(join(dir, `${name}.png`), await page.screenshot());
}

/// The paper upright, unzoomed, unpanned, then turned about the canvas centre by `degrees` with
/// the keyboard's 15-degree steps.
async function turnTo(degrees) {
  await studio.call((ib) => ib.setView({ panX: 0, panY: 0, zoom: 1, rotation: 0 }));
  for (let d = 0; d < degrees; d += 15) await page.keyboard.press('6');
  await studio.settle();
  near((await view()).rotation, degrees, 1e-9, 'rotation');
}

const samplesOf = (stroke) => {
  const out = [];
  for (let i = 0; i + 5 < stroke.samples.length; i += 6) {
    out.push({ x: stroke.samples[i], y: stroke.samples[i + 1], tiltX: stroke.samples[i + 3], tiltY: stroke.samples[i + 4] });
  }
  return out;
};

/// A pen path with a bend, on screen, leaning right (tiltX 30).
const penPath = () => [...line(at(-150, -60), at(100, -10), 30, 0.7), ...line(at(100, -10), at(150, 130), 20, 0.7).slice(1)]
  .map((p) => ({ ...p, tiltX: 30, tiltY: 0 }));

/// A drag through canvas points with keyboard modifiers on its pointer events (CDP: 8 = Shift).
async function dragWith(points, modifiers, pointerType = 'mouse') {
  const send = (type, p, buttons) => studio.cdp.send('Input.dispatchMouseEvent', {
    type, x: studio.box.x + p.x, y: studio.box.y + p.y, button: 'left', buttons, clickCount: 1, pointerType, modifiers,
  });
  await send('mousePressed', points[0], 1);
  for (const p of points.slice(1)) await send('mouseMoved', p, 1);
  await send('mouseReleased', points.at(-1), 0);
  await studio.settle();
}

test('4, 6, 5, the readout, R+drag, Shift+Space+drag and two fingers turn the paper', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setView({ panX: 0, panY: 0, zoom: 1, rotation: 0 }); });
  const v0 = await view();
  const cx = v0.widthCss / 2, cy = v0.heightCss / 2;
  const centreScene = toScene(v0, { x: cx, y: cy });
  await page.keyboard.press('6');
  await page.keyboard.press('6');
  assert.equal((await view()).rotation, 30);
  assert.equal(await studio.textMatching('rotation-reset', /^30°$/), '30°');
  await page.keyboard.press('4');
  assert.equal((await view()).rotation, 15);
  const c1 = toScene(await view(), { x: cx, y: cy });
  near(c1.x, centreScene.x, 1e-6, 'the canvas centre stays put');
  near(c1.y, centreScene.y, 1e-6, 'the canvas centre stays put');
  await page.keyboard.press('5');
  assert.equal((await view()).rotation, 0);
  await page.keyboard.press('6');
  await page.getByTestId('rotation-reset').click();
  assert.equal((await view()).rotation, 0, 'the readout straightens the paper');
  assert.equal(await studio.textMatching('rotation-reset', /^0°$/), '0°');

  // R held: a mouse drag a quarter turn round the centre turns the paper a quarter, draws nothing.
  await page.keyboard.down('r');
  const arc = Array.from({ length: 19 }, (_, i) => ({ x: cx + 200 * Math.cos(i * Math.PI / 36), y: cy + 200 * Math.sin(i * Math.PI / 36) }));
  await studio.stroke(arc, { pointerType: 'mouse' });
  await page.keyboard.up('r');
  near((await view()).rotation, 90, 0.01, 'R+drag');
  // ... and with the pen, back a quarter.
  await page.keyboard.down('r');
  await studio.stroke([...arc].reverse());
  await page.keyboard.up('r');
  near((await view()).rotation, 0, 0.01, 'R+pen drag');
  // Shift+Space: the same (nothing focused, so Space does not press the last button clicked).
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.down('Shift');
  await page.keyboard.down('Space');
  await dragWith(arc.slice(0, 7), 8);
  await page.keyboard.up('Space');
  await page.keyboard.up('Shift');
  near((await view()).rotation, 30, 0.01, 'Shift+Space+drag');
  assert.equal((await studio.call((ib) => ib.getProject())).strokes.length, 0, 'turning drew nothing');

  // Two fingers turning 60 degrees about their midpoint (a dead zone first, then the paper follows).
  await page.keyboard.press('5');
  const before = await view();
  const touch = (type, deg) => studio.cdp.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: type === 'touchEnd' ? [] : [0, 180].map((o, id) => {
      const a = ((deg + o) * Math.PI) / 180;
      return { x: studio.box.x + cx + 150 * Math.cos(a), y: studio.box.y + cy + 150 * Math.sin(a), id };
    }),
  });
  await touch('touchStart', 0);
  for (let d = 3; d <= 60; d += 3) await touch('touchMove', d);
  await touch('touchEnd', 60);
  await studio.settle();
  const after = await view();
  assert.ok(after.rotation > 40 && after.rotation <= 60, `two fingers turned the paper ${after.rotation} degrees`);
  near(after.zoom, before.zoom, 1e-6, 'same finger distance: same zoom');
  const mid = toScene(after, { x: cx, y: cy });
  near(mid.x, centreScene.x, 0.5, 'the paper stays under the fingers');
  near(mid.y, centreScene.y, 0.5, 'the paper stays under the fingers');
  assert.equal((await studio.call((ib) => ib.getProject())).strokes.length, 0, 'the fingers drew nothing');
});

test('a pen stroke on a paper turned 30 and 90 degrees lands under the pen, saved in scene px', async () => {
  // Upright first: the same screen path, for comparison.
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 4, maxWidth: 4, stabiliser: 0, color: '#000000' }); });
  await turnTo(0);
  await studio.stroke(penPath());
  const upright = samplesOf((await studio.call((ib) => ib.getProject())).strokes[0]);
  await shot('rotation-0');
  for (const degrees of [30, 90]) {
    await studio.call((ib) => ib.newProject());
    await turnTo(degrees);
    const v = await view();
    await studio.stroke(penPath());
    await shot(`rotation-${degrees}`);
    // Ink under the pen's path on screen.
    const img = await studio.pixels();
    const path = penPath();
    let inked = 0;
    for (const p of path) if (rgbAt(img, p.x, p.y)[0] < 100) inked++;
    assert.ok(inked >= path.length - 2, `${inked} of ${path.length} pen positions inked at ${degrees} degrees`);
    // Saved: the upright drawing's samples turned back by the view, the tilt turned with them.
    const project = await studio.call((ib) => ib.getProject());
    const turned = samplesOf(project.strokes[0]);
    assert.equal(turned.length, upright.length);
    for (let i = 0; i < turned.length; i++) {
      const want = toScene(v, upright[i]);
      near(turned[i].x, want.x, 0.02, `sample ${i} x at ${degrees}`);
      near(turned[i].y, want.y, 0.02, `sample ${i} y at ${degrees}`);
    }
    // Leaning right on screen: along the turned paper's x axis turned back.
    const a = (degrees * Math.PI) / 180, t = Math.tan(Math.PI / 6);
    near(turned[3].tiltX, Math.atan(Math.cos(a) * t) * 180 / Math.PI, 0.2, `tiltX at ${degrees}`);
    near(turned[3].tiltY, Math.atan(-Math.sin(a) * t) * 180 / Math.PI, 0.2, `tiltY at ${degrees}`);
    // Saved and opened again: the same strokes, drawn in the same place.
    const r = await studio.call((ib, p) => ib.loadProject(p), project);
    assert.ok(r.ok, r.error);
    await turnTo(degrees);
    assert.deepEqual((await studio.call((ib) => ib.getProject())).strokes, project.strokes);
    const again = await studio.pixels();
    let same = 0;
    for (const p of path) if (rgbAt(again, p.x, p.y)[0] < 100) same++;
    assert.ok(same >= path.length - 2, `reloaded: ${same} of ${path.length} inked`);
  }
});

test('the selection frame is grabbed where it is drawn on a paper turned 45 degrees', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await turnTo(0);
  await studio.stroke(line(at(-90, -60), at(90, 60), 40, 0.6), { pointerType: 'mouse' });
  await turnTo(45);
  await page.keyboard.press('Control+a');
  const v = await view();
  const was = await studio.call((ib) => ib.strokePath(0));
  const first = { x: was.points[0], y: was.points[1] }, last = { x: was.points.at(-2), y: was.points.at(-1) };
  // The frame's box is the line's box; its bottom-right corner handle is the line's end.
  const lo = { x: Math.min(first.x, last.x), y: Math.min(first.y, last.y) };
  const hi = { x: Math.max(first.x, last.x), y: Math.max(first.y, last.y) };
  const pivot = { x: (lo.x + hi.x) / 2, y: (lo.y + hi.y) / 2 };
  const to = { x: pivot.x + 1.5 * (hi.x - pivot.x), y: pivot.y + 1.5 * (hi.y - pivot.y) };
  await studio.stroke(line(Object.values(toScreen(v, hi)), Object.values(toScreen(v, to)), 20), { pointerType: 'mouse' });
  const scaled = await studio.call((ib) => ib.strokePath(0));
  for (const [k, p] of [[0, first], [scaled.points.length / 2 - 1, last]]) {
    near(scaled.points[2 * k], pivot.x + 1.5 * (p.x - pivot.x), 0.6, `scaled point ${k} x`);
    near(scaled.points[2 * k + 1], pivot.y + 1.5 * (p.y - pivot.y), 0.6, `scaled point ${k} y`);
  }
  // The rotation handle, 24 CSS px above the box's top edge (along the paper), turned a quarter.
  const handle = { x: pivot.x, y: pivot.y - 1.5 * (hi.y - lo.y) / 2 - 24 / v.zoom };
  const quarter = { x: pivot.x + (pivot.y - handle.y), y: pivot.y };
  await studio.stroke(line(Object.values(toScreen(v, handle)), Object.values(toScreen(v, quarter)), 30), { pointerType: 'mouse' });
  const rotated = await studio.call((ib) => ib.strokePath(0));
  const s0 = { x: scaled.points[0] - pivot.x, y: scaled.points[1] - pivot.y };
  near(rotated.points[0], pivot.x - s0.y, 0.8, 'turned a quarter: x');
  near(rotated.points[1], pivot.y + s0.x, 0.8, 'turned a quarter: y');
  await shot('rotation-45-selection');
});

test('the Group tool lassos on a turned paper what the lasso encloses on screen', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 3, maxWidth: 6 }); });
  await turnTo(0);
  await studio.stroke(line(at(-150, -100), at(70, -80), 40, 0.6));
  await studio.stroke(line(at(-100, 100), at(160, 100), 60, 0.6));
  const strokes = (await studio.call((ib) => ib.getProject())).strokes;
  await turnTo(90);
  const v = await view();
  await page.keyboard.press('g');
  // A loop on screen round where the second line's right end is drawn now.
  const [ex, ey] = at(160, 100);
  const end = toScreen(v, { x: ex, y: ey });
  const loop = [[-60, -60], [60, -60], [60, 60], [-60, 60], [-60, -60]].map(([dx, dy]) => [end.x + dx, end.y + dy]);
  await studio.stroke(loop.slice(1).flatMap((p, i) => line(loop[i], p, 16).slice(i === 0 ? 0 : 1)));
  const picked = await studio.call((ib) => ib.pointPick());
  assert.deepEqual(picked.map((p) => p.curveId), [strokes[1].id], 'only the second line has points in the loop');
  const path = await studio.call((ib) => ib.strokePath(1));
  for (const i of picked[0].indices) {
    const on = toScreen(v, { x: path.points[2 * i], y: path.points[2 * i + 1] });
    assert.ok(Math.abs(on.x - end.x) < 60 && Math.abs(on.y - end.y) < 60, `picked point ${i} is inside the loop on screen`);
  }
  await shot('rotation-90-group');
  await page.keyboard.press('Escape');
  await page.keyboard.press('p');
});

test('a paint brush stroke and onion skins are drawn on the turned paper as upright, turned', async () => {
  // A paint stroke drawn on a paper turned 30 degrees: ink under the pen.
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 12, maxWidth: 12 }); ib.setBrushStyle({ kind: 'paint', opacity: 1, softness: 0.4 }); });
  // Masks at half the frame's resolution: their scissor boxes are the turned stroke's bound at that scale.
  assert.equal(await studio.call((ib) => ib.setRenderQuality('balanced')), true);
  await turnTo(30);
  await studio.stroke(penPath());
  assert.equal((await studio.stats()).brushStrokes, 1);
  const img = await studio.pixels();
  const path = penPath();
  let inked = 0;
  for (const p of path) if (rgbAt(img, p.x, p.y)[0] < 140) inked++;
  assert.ok(inked >= path.length - 2, `paint: ${inked} of ${path.length} pen positions inked`);
  await shot('rotation-30-paint');
  await studio.call((ib) => { ib.setBrushStyle({ kind: 'solid' }); ib.setRenderQuality('high'); });

  // The house with onion skins, upright and a quarter turned about the canvas centre: the turned
  // picture is the upright one turned (compared in 16 px blocks of mean darkness).
  const r = await studio.call((ib) => ib.openExample(1));
  assert.ok(r.ok, r.error);
  await studio.call((ib) => ib.goToFrame(20));
  await page.getByTestId('onion-toggle').click();
  await studio.settle();
  const fainter = await studio.call((ib) => { ib.renderNow(); const o = []; for (let i = 0; ; i++) { const p = ib.drawingPath(i); if (!p) return o; o.push(p.opacity); } });
  assert.ok(fainter.some((o) => o < 1), 'onion skins are shown');
  await page.keyboard.press('5');  // straightened about the canvas centre
  const v = await view();
  assert.equal(v.rotation, 0);
  const up = await studio.pixels();
  for (let i = 0; i < 6; i++) await page.keyboard.press('6');
  const q = await studio.pixels();
  await shot('rotation-90-onion');
  const cx = v.widthCss / 2, cy = v.heightCss / 2, B = 16;
  let blocks = 0, off = 0;
  for (let by = cy - 160; by < cy + 160; by += B) {
    for (let bx = cx - 160; bx < cx + 160; bx += B) {
      let a = 0, b = 0;
      for (let y = by; y < by + B; y++) {
        for (let x = bx; x < bx + B; x++) {
          a += rgbAt(up, x, y)[1];
          // (x, y) on the turned screen shows what (x', y') showed upright: a quarter back.
          b += rgbAt(q, cx - (y - cy), cy + (x - cx))[1];
        }
      }
      blocks++;
      if (Math.abs(a - b) / (B * B) > 12) off++;
    }
  }
  assert.ok(off <= blocks * 0.03, `${off} of ${blocks} blocks differ`);
  const drawn = await studio.call((ib) => ib.exportFile({ format: 'png', frames: '20' }));
  await page.keyboard.press('5');
  const straight = await studio.call((ib) => ib.exportFile({ format: 'png', frames: '20' }));
  assert.ok(drawn.ok && straight.ok, drawn.error ?? straight.error);
  assert.equal(drawn.base64, straight.base64, 'the exported frame is the same whatever the view\'s rotation');
  assert.deepEqual(run.studio.errors, []);
});
