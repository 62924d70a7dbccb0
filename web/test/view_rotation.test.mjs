// The turned view's arithmetic (web/src/view.js), the two-finger turn (gesture.js) and the
// R+drag and Shift+Space+drag turns (pointer_router.js), driven without a browser.
import test from 'node:test';
import assert from 'node:assert/strict';

import { ROTATE_DEAD_ZONE, TwoFingerGesture } from '../src/gesture.js';
import { PointerRouter } from '../src/pointer_router.js';
import { commandForKey } from '../src/shortcuts.js';
import { angleAround, normalisedDegrees, rotateAbout, toScene, toScreen, ViewController, zoomAbout } from '../src/view.js';
import { at, pointer } from './support/fake_events.mjs';

const near = (a, b, tol = 1e-9) => assert.ok(Math.abs(a - b) <= tol, `${a} is not ${b}`);
const nearPoint = (p, q, tol = 1e-9) => { near(p.x, q.x, tol); near(p.y, q.y, tol); };

/// A ViewController over a core that keeps the view as the real one does (rotation normalised).
function controller(view = {}) {
  const core = {
    v: { panX: 0, panY: 0, zoom: 1, rotation: 0, widthCss: 800, heightCss: 600, devicePixelRatio: 1, ...view },
    getView() { return { ...this.v }; },
    setView(panX, panY, zoom, rotation) {
      if (![panX, panY, zoom, rotation].every(Number.isFinite)) return { ok: false, error: 'not a view' };
      Object.assign(this.v, { panX, panY, zoom, rotation: normalisedDegrees(rotation) });
      return { ok: true };
    },
  };
  return new ViewController(core, () => {});
}

test('scene to screen and back is the identity at any rotation, and a turn is clockwise on screen', () => {
  for (const rotation of [0, 30, 90, -135, 179]) {
    const v = { panX: 40, panY: -25, zoom: 2.5, rotation };
    const s = toScene(v, 123, 456);
    nearPoint(toScreen(v, s.x, s.y), { x: 123, y: 456 });
  }
  // A quarter turn sends the scene's +x down the screen (y grows downwards).
  nearPoint(toScreen({ panX: 0, panY: 0, zoom: 1, rotation: 90 }, 10, 0), { x: 0, y: 10 });
});

test('turning about a point keeps the scene point under it, and zooming there still does', () => {
  const v = { panX: 30, panY: -12, zoom: 1.5, rotation: 20 };
  const under = toScene(v, 200, 120);
  const turned = rotateAbout(v, 200, 120, 35);
  near(turned.rotation, 55);
  nearPoint(toScene(turned, 200, 120), under);
  const zoomed = zoomAbout(turned, 200, 120, 3);
  near(zoomed.rotation, 55, 0);
  nearPoint(toScene(zoomed, 200, 120), under);
  // Another scene point turned round it by 35 degrees.
  const other = toScene(v, 300, 120), moved = toScene(turned, 300, 120);
  near(Math.hypot(moved.x - under.x, moved.y - under.y), Math.hypot(other.x - under.x, other.y - under.y));
});

test('rotation stays within a half turn either way', () => {
  assert.equal(normalisedDegrees(180), -180);
  assert.equal(normalisedDegrees(-195), 165);
  assert.equal(normalisedDegrees(720 + 15), 15);
  assert.equal(normalisedDegrees(NaN), 0);
  near(angleAround(0, 0, { x: 1, y: 0 }, { x: 0, y: 1 }), 90);
  near(angleAround(0, 0, { x: -1, y: 0.01 }, { x: -1, y: -0.01 }), 2 * Math.atan2(0.01, 1) * 180 / Math.PI, 1e-9);
});

test('4, 6 and 5 turn the paper by 15 degrees about the canvas centre and straighten it', () => {
  assert.equal(commandForKey({ key: '4' }), 'view.rotateLeft');
  assert.equal(commandForKey({ key: '6' }), 'view.rotateRight');
  assert.equal(commandForKey({ key: '5' }), 'view.resetRotation');
  const view = controller({ panX: 50, panY: 70, zoom: 2 });
  const centre = toScene(view.get(), 400, 300);
  view.rotateBy(15);
  view.rotateBy(15);
  near(view.get().rotation, 30);
  view.rotateBy(-15);
  near(view.get().rotation, 15);
  nearPoint(toScene(view.get(), 400, 300), centre, 1e-9);
  view.resetRotation();
  assert.equal(view.get().rotation, 0);
  nearPoint(toScene(view.get(), 400, 300), centre, 1e-9);
  assert.equal(view.set({ ...view.get(), rotation: NaN }).ok, false, 'a rotation that is no number is refused');
  assert.equal(view.get().rotation, 0);
});

test('two fingers turning together turn the paper about their midpoint, after a dead zone', () => {
  const view = controller({ zoom: 1.5, panX: 20, panY: 10 });
  const a = { x: 300, y: 300 }, r = 100;
  const finger = (deg) => ({ x: a.x + r * Math.cos(deg * Math.PI / 180), y: a.y + r * Math.sin(deg * Math.PI / 180) });
  const g = new TwoFingerGesture(new Map([[1, finger(180)], [2, finger(0)]]));
  const under = toScene(view.get(), a.x, a.y);
  // Both fingers circle the midpoint: 2 degrees a step, one finger after the other.
  let turned = 0;
  while (turned < ROTATE_DEAD_ZONE - 2) {
    turned += 2;
    g.move(1, finger(180 + turned), view);
    g.move(2, finger(turned), view);
  }
  assert.equal(view.get().rotation, 0, 'inside the dead zone the paper keeps its angle');
  while (turned < 60) {
    turned += 2;
    g.move(1, finger(180 + turned), view);
    g.move(2, finger(turned), view);
  }
  const rotation = view.get().rotation;
  assert.ok(rotation > 60 - ROTATE_DEAD_ZONE - 3 && rotation <= 60 - ROTATE_DEAD_ZONE, `turned ${rotation}`);
  // The midpoint never moved and the turn was about it: the same scene point is under it.
  nearPoint(toScene(view.get(), a.x, a.y), under, 1e-6);
  near(view.get().zoom, 1.5, 1e-9);
});

test('a pinch that wobbles a few degrees zooms without turning, and pans with the midpoint', () => {
  const view = controller();
  const g = new TwoFingerGesture(new Map([[1, { x: 100, y: 300 }], [2, { x: 300, y: 300 }]]));
  const under = toScene(view.get(), 200, 300);
  g.move(2, { x: 400, y: 310 }, view);  // wider, and about 2 degrees off
  g.move(1, { x: 50, y: 290 }, view);
  g.move(2, { x: 420, y: 300 }, view);
  assert.equal(view.get().rotation, 0);
  near(view.get().zoom, Math.hypot(370, 10) / 200, 1e-9);
  nearPoint(toScene(view.get(), 235, 295), under, 1e-9);  // the paper stays under the fingers
});

test('R held (or Shift+Space) turns the paper with a pen or mouse drag instead of drawing', () => {
  const view = controller();
  const router = new PointerRouter(view);
  router.rotateHeld = true;
  assert.equal(router.down(pointer('pen', { x: 600, y: 300 }), at), 'rotate');
  assert.equal(router.move(pointer('pen', { x: 400, y: 500 }), at), 'rotate');  // a quarter turn round the centre
  assert.equal(router.up(pointer('pen', { x: 400, y: 500, buttons: 0 }), at), 'pan');
  near(view.get().rotation, 90, 1e-9);
  assert.equal(router.take().count, 0, 'nothing was drawn');
  router.rotateHeld = false;
  router.spaceHeld = true;
  const shifted = { ...pointer('mouse', { x: 400, y: 500 }), shiftKey: true };
  assert.equal(router.down(shifted, at), 'rotate');
  router.move(pointer('mouse', { x: 200, y: 300 }), at);
  near(view.get().rotation, -180, 1e-9);
  router.up(pointer('mouse', { x: 200, y: 300, buttons: 0 }), at);
  router.spaceHeld = false;
  assert.equal(router.down(pointer('pen', { x: 10, y: 10 }), at), 'draw', 'without the keys the pen draws');
});
