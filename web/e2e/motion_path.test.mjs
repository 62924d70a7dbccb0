// Drawn arcs of motion in the real browser: the house example's instance, ✎ Path in the
// timeline, an arch drawn with pen events on the camera's picture; playing and scrubbing put the
// house on the arch; a stroke along part of it corrects that part; save and reload keep it.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';

import { startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const byTestId = (id) => page.locator(`[data-testid="${id}"]`);
const shot = (name) => (process.env.INK_SHOTS ? page.screenshot({ path: `${process.env.INK_SHOTS}/${name}.png` }) : null);

/// An arch on the canvas (CSS px): from the left over the top to the right, `inset` px inside it.
function arch(box, inset = 0, n = 70) {
  const cx = box.width / 2, cy = box.height / 2 + 120, r = Math.min(260, box.width / 3) - inset;
  return Array.from({ length: n + 1 }, (_, k) => {
    const a = Math.PI * (1 - k / n);
    return { x: cx + r * Math.cos(a), y: cy - r * Math.sin(a), pressure: 0.6 };
  });
}

/// The canvas points as scene x, y (camera at rest, the house at depth 0: picture = scene).
let anchor = [0, 0];
const toScene = (v, pts) => pts.map((p) => [(p.x - v.panX) / v.zoom - anchor[0], (p.y - v.panY) / v.zoom - anchor[1]]);

let zoom = 1;  // CSS px per scene px in the camera view (it is fitted on the output)

/// Distance from q to the polyline `pts`, in CSS px on the canvas.
function offLine(pts, q) { return zoom * offLineScene(pts, q); }
function offLineScene(pts, q) {
  let best = Infinity;
  for (let i = 1; i < pts.length; ++i) {
    const [ax, ay] = pts[i - 1], [bx, by] = pts[i];
    const dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((q[0] - ax) * dx + (q[1] - ay) * dy) / len2)) : 0;
    best = Math.min(best, Math.hypot(ax + dx * t - q[0], ay + dy * t - q[1]));
  }
  return best;
}

let drawn, frames;

test('✎ Path draws the house’s path on the camera view; every frame lies on it', async () => {
  await studio.call((ib) => ib.openExample(1));
  await studio.settle();
  frames = (await studio.call((ib) => ib.timeline())).frameCount;
  await studio.call((ib) => ib.goToFrame(0));
  await byTestId('tl-draw-path').click();
  assert.equal(await byTestId('tl-draw-path').getAttribute('aria-pressed'), 'true');
  assert.equal(await studio.call((ib) => ib.cameraView()), true, 'choosing the Path tool shows the camera view');
  assert.equal(await byTestId('tl-remove-path').isDisabled(), true, 'nothing to remove yet');
  const view = await studio.call((ib) => ib.getView());
  zoom = view.zoom;
  assert.equal(view.rotation ?? 0, 0);
  await studio.stroke(arch(studio.box));
  // The pen drew the house's path; the instance's origin travels the same path shifted by the
  // house's anchor, which frame 0's key (the path's start) shows.
  const start = await studio.call((ib) => ib.instancePositionAt('i1000', 0));
  const pen0 = toScene(view, arch(studio.box))[0];
  anchor = [pen0[0] - start[0], pen0[1] - start[1]];
  drawn = toScene(view, arch(studio.box));
  const tl = await studio.call((ib) => ib.timeline());
  assert.deepEqual(tl.motionPaths, ['i1000']);
  assert.equal(await byTestId('tl-remove-path').isDisabled(), false);
  for (const f of [0, 9, 18, 35, 53, frames - 1]) {
    const at = await studio.call((ib, f) => ib.instancePositionAt('i1000', f), f);
    assert.ok(offLine(drawn, at) < 1.5, `frame ${f} at ${at} is ${offLine(drawn, at).toFixed(2)} px off the drawn path`);
  }
  const mid = await studio.call((ib, f) => ib.instancePositionAt('i1000', f), (frames - 1) / 2);
  const top = Math.min(...drawn.map((p) => p[1]));
  assert.ok(zoom * Math.abs(mid[1] - top) < 3, `half way in time the house is at the arch's top (${mid[1]} vs ${top}), not on the chord`);
  await studio.call((ib) => ib.goToFrame(18));
  await studio.settle();
  await shot('motion-path-drawn');
});

test('played and scrubbed, the house stays on the path', async () => {
  await studio.call((ib) => { ib.setLoop(false); ib.goToFrame(0); ib.play(); });
  await page.waitForTimeout(800);
  const f = await studio.call((ib) => ib.pause());
  assert.ok(f > 0, `playback moved (frame ${f})`);
  const at = await studio.call((ib, f) => ib.instancePositionAt('i1000', f), f);
  assert.ok(offLine(drawn, at) < 1.5, `playing, frame ${f} lies on the path`);
  // Scrub on the ruler: the frame under the pointer, the house on the path there.
  const ruler = await byTestId('tl-ruler').boundingBox();
  await page.mouse.click(ruler.x + ruler.width * 0.7, ruler.y + ruler.height / 2);
  await studio.settle();
  const scrubbed = await studio.call((ib) => ib.frame());
  assert.ok(scrubbed > frames / 2, `scrubbed to frame ${scrubbed}`);
  const there = await studio.call((ib, f) => ib.instancePositionAt('i1000', f), scrubbed);
  assert.ok(offLine(drawn, there) < 1.5);
  await shot('motion-path-scrubbed');
});

test('a stroke along part of the path corrects that part, one undo step', async () => {
  await studio.call((ib) => ib.goToFrame(0));
  await studio.settle();
  const view = await studio.call((ib) => ib.getView());
  const part = arch(studio.box, 3).slice(0, 25);  // 3 px inside, along the first third
  await studio.stroke(part);
  const fixedLine = toScene(view, part);
  const tl = await studio.call((ib) => ib.timeline());
  assert.deepEqual(tl.motionPaths, ['i1000'], 'still one path');
  // Early frames run along the corrected part, 3 px inside; the late ones keep the old path.
  const early = await studio.call((ib) => ib.instancePositionAt('i1000', 6));
  assert.ok(offLine(fixedLine, early) < 1.5, `frame 6 is on the correction (${offLine(fixedLine, early).toFixed(2)} px)`);
  assert.ok(offLine(drawn, early) > 1.5, `and no longer on the first stroke (${offLine(drawn, early).toFixed(2)} px from it)`);
  const late = await studio.call((ib, f) => ib.instancePositionAt('i1000', f), frames - 4);
  assert.ok(offLine(drawn, late) < 1.5, 'the rest of the path stayed');
  await studio.call((ib) => ib.goToFrame(6));
  await shot('motion-path-oversketched');
  assert.ok(await studio.call((ib) => ib.undo()));
  const back = await studio.call((ib) => ib.instancePositionAt('i1000', 6));
  assert.ok(offLine(drawn, back) < 1.5, 'one undo puts the first path back');
  assert.ok(await studio.call((ib) => ib.redo()));
});

/// The orange dot of the frame shown, as the centre of its pixels (canvas CSS px), and the box of
/// the drawing the camera shows (the house, turned by the orbiting camera), CSS px.
async function shownDotAndHouse() {
  const img = await studio.pixels();
  const css = studio.box.width / img.width;
  let n = 0, sx = 0, sy = 0;
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      const o = (y * img.width + x) * 4, [r, g, b] = [img.data[o], img.data[o + 1], img.data[o + 2]];
      if (r > 225 && g > 110 && g < 175 && b < 70) n++, sx += x, sy += y;
    }
  }
  const v = await studio.call((ib) => ib.getView());
  const count = (await studio.stats()).shownStrokes;
  const lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  for (let i = 0; i < count; i++) {
    const s = await studio.call((ib, i) => ib.drawingPath(i), i);
    for (let k = 0; k + 1 < (s?.points.length ?? 0); k += 2) {
      const x = v.panX + s.points[k] * v.zoom, y = v.panY + s.points[k + 1] * v.zoom;
      lo[0] = Math.min(lo[0], x), lo[1] = Math.min(lo[1], y), hi[0] = Math.max(hi[0], x), hi[1] = Math.max(hi[1], y);
    }
  }
  return { pixels: n, dot: [sx / n * css, sy / n * css], lo, hi };
}

test('where the orbiting camera turns the house (frame 50), the dot of the frame shown sits on it', async () => {
  await studio.call((ib) => ib.goToFrame(50));
  await studio.settle();
  const { pixels, dot, lo, hi } = await shownDotAndHouse();
  await shot('motion-path-frame50');
  assert.ok(pixels > 10, `the orange dot is drawn (${pixels} px)`);
  const middle = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2], size = Math.hypot(hi[0] - lo[0], hi[1] - lo[1]);
  const off = Math.hypot(dot[0] - middle[0], dot[1] - middle[1]);
  assert.ok(dot[0] > lo[0] && dot[0] < hi[0] && dot[1] > lo[1] && dot[1] < hi[1],
    `the dot ${dot.map(Math.round)} lies inside the house ${lo.map(Math.round)}..${hi.map(Math.round)}`);
  assert.ok(off < size / 4, `and near its middle (${off.toFixed(1)} px off, the house ${size.toFixed(0)} px across)`);
});

test('save and reload keep the path', async () => {
  const before6 = await studio.call((ib) => ib.instancePositionAt('i1000', 6));
  const text = await studio.call((ib) => ib.projectText());
  assert.match(text, /"version":11,/);
  assert.match(text, /"motionPaths":\[/);
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  assert.deepEqual((await studio.call((ib) => ib.timeline())).motionPaths, ['i1000'], 'the autosave keeps it');
  await studio.call((ib) => ib.newProject());
  assert.ok((await studio.call((ib, t) => ib.loadProject(t), text)).ok);
  const after6 = await studio.call((ib) => ib.instancePositionAt('i1000', 6));
  assert.ok(Math.hypot(after6[0] - before6[0], after6[1] - before6[1]) < 0.01, 'the opened file puts it at the same place');
  await byTestId('tl-remove-path').click();
  assert.deepEqual((await studio.call((ib) => ib.timeline())).motionPaths, []);
  assert.ok(await studio.call((ib) => ib.undo()));
  assert.deepEqual((await studio.call((ib) => ib.timeline())).motionPaths, ['i1000']);
  assert.deepEqual(studio.errors, []);
});
