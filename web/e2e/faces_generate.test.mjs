// Expressions generated for new viewpoints (docs/faces.md), in the page: a face opened from
// JSON (the neutral and two emotional versions at the front, one neutral hint at Y 90), the
// Models section's Generate expressions, the generated versions marked in the extremes list,
// the generated shapes shown as yaw is scrubbed with an emotion on, an edited version kept on
// regenerating (the status line says so), and the marks kept by saving and opening again.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';

import { startStudio } from './support/studio_page.mjs';

const SHOTS = process.env.E2E_SHOTS ?? '/tmp/inkbetween-e2e';
mkdirSync(SHOTS, { recursive: true });

// The face: a head outline (a sphere's silhouette), lips and brows lying on its front, seen
// from yaw Y by projecting their 3D points; the smile lifts and widens the mouth's corners, the
// surprise raises the brows.
const R = 100;
const onHead = (x, y) => [x, y, Math.sqrt(Math.max(0, R * R - x * x - y * y))];
const seen = ([x, y, z], yaw) => { const a = yaw * Math.PI / 180; return [x * Math.cos(a) + z * Math.sin(a), y]; };
const smile = ([x, y]) => onHead(x * 1.15, y - 14 * (x / 40) ** 2);
const surprise = ([x, y, z]) => (y < 0 ? onHead(x, y - 12) : [x, y, z]);

function stroke(id, joints, { closed = false, width = 3 } = {}) {
  const points = [], widths = [], samples = [];
  joints.forEach((p, i) => {
    if (i > 0) {
      const a = joints[i - 1];
      points.push(a[0] + (p[0] - a[0]) / 3, a[1] + (p[1] - a[1]) / 3, p[0] - (p[0] - a[0]) / 3, p[1] - (p[1] - a[1]) / 3);
      widths.push(width, width);
    }
    points.push(p[0], p[1]);
    widths.push(width);
    samples.push(p[0], p[1], 0.5, 0, 0, i * 8);
  });
  return {
    id, device: 'pen', closed,
    style: { color: [0.1, 0.1, 0.12, 1], pressure: { enabled: true, minWidth: 1, maxWidth: width, gamma: 1, drivesOpacity: false, minOpacity: 0.2 } },
    fit: { tolerance: 1, cornerAngle: 70, stabiliser: 0, fitterVersion: 2 },
    path: { points: points.map((v) => Math.round(v * 1000) / 1000), widths, alphas: widths.map(() => 1) },
    samples: samples.map((v) => Math.round(v * 1000) / 1000),
  };
}

function faceCurves(yaw, emotion = (p) => p) {
  const outline = Array.from({ length: 9 }, (_, k) => [R * Math.cos(2 * Math.PI * k / 8), R * Math.sin(2 * Math.PI * k / 8)]);
  const through = (id, pts) => stroke(id, pts.map((p) => seen(emotion(p), yaw)));
  const xs = [-40, -20, 0, 20, 40];
  return [
    stroke('head', outline, { closed: true, width: 4 }),
    through('lipUp', xs.map((x) => onHead(x, 50))),
    through('lipLow', xs.map((x) => onHead(x, 50 + 12 * (1 - (x / 40) ** 2)))),
    through('browL', [-55, -35, -15].map((x) => onHead(x, -40 - 4 * (1 - Math.abs(x + 35) / 20)))),
    through('browR', [15, 35, 55].map((x) => onHead(x, -40 - 4 * (1 - Math.abs(x - 35) / 20)))),
  ];
}

const project = {
  format: 'inkbetween', version: 9, name: 'face', paper: [1, 1, 1, 1], nextId: 100,
  sampleLayout: ['x', 'y', 'pressure', 'tiltX', 'tiltY', 'timeMs'], strokes: [],
  models: [{
    id: 'face', name: 'face', blend: 'linear',
    channels: [
      { id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
      { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 },
      { id: 'smile', name: 'smile', kind: 'custom', min: 0, max: 100, default: 0, parts: ['mouth'] },
      { id: 'surprise', name: 'surprise', kind: 'custom', min: 0, max: 100, default: 0, parts: ['brows'] },
    ],
    parts: [{ id: 'head', name: 'head', curves: ['head'] }, { id: 'mouth', name: 'mouth', curves: ['lipUp', 'lipLow'] },
      { id: 'brows', name: 'brows', curves: ['browL', 'browR'] }],
    groups: [],
    extremes: [
      { id: 'e1', coords: [0, 0, 0, 0], curves: faceCurves(0) },
      { id: 'e2', coords: [0, 0, 100, 0], curves: faceCurves(0, smile) },
      { id: 'e3', coords: [0, 0, 0, 100], curves: faceCurves(0, surprise) },
      { id: 'e4', coords: [90, 0, 0, 0], curves: faceCurves(90) },
    ],
  }],
};

let studio, close;
before(async () => {
  ({ studio, close } = await startStudio({ width: 1100, height: 900 }));
  const opened = await studio.call((ib, p) => ib.loadProject(p), project);
  assert.equal(opened.ok, true, opened.error);
  await studio.call((ib) => ib.selectModel('face'));
  await studio.openSection('models');
  await studio.settle();
});
after(() => close());

const info = () => studio.call((ib) => ib.modelInfo('face'));
const at = (m, coords) => m.extremes.find((e) => e.coords.every((v, i) => v === coords[i]));
// The shown drawing's path of curve `id` (the extreme edited or the in-between at the sliders).
const shownPath = (id) => studio.call((ib, id) => {
  ib.renderNow();
  for (let i = 0; ; i++) {
    const p = ib.drawingPath(i);
    if (!p) return null;
    if (p.id === id) return p.points;
  }
}, id);
const curveOf = (project, extremeId, id) => project.models[0].extremes.find((e) => e.id === extremeId).curves.find((c) => c.id === id).path.points;

test('Generate expressions makes the smile and the surprise at Y 90, marked in the extremes list', async () => {
  await studio.page.getByTestId('faces-generate-method').selectOption('robust');
  await studio.page.getByTestId('faces-generate').click();
  assert.match(await studio.textMatching('status', /Generated 2 expressions/), /Generated 2 expressions/);
  const m = await info();
  assert.equal(m.extremes.length, 6);
  const smileAt90 = at(m, [90, 0, 100, 0]), surpriseAt90 = at(m, [90, 0, 0, 100]);
  assert.equal(smileAt90.generated, 'smile');
  assert.equal(surpriseAt90.generated, 'surprise');
  for (const e of [smileAt90, surpriseAt90]) {
    assert.equal(await studio.page.getByTestId(`extreme-generated-${e.id}`).textContent(), 'generated');
  }
  assert.equal(await studio.page.getByTestId('extreme-generated-e2').count(), 0, 'a drawn version is not marked');
  await studio.page.getByTestId('extreme-list').scrollIntoViewIfNeeded();
  await studio.page.getByTestId('pose-section').screenshot({ path: `${SHOTS}/faces_generate_list.png` });
});

test('scrubbing yaw with the smile on shows the generated smile, and the in-betweens toward it', async () => {
  const saved = await studio.call((ib) => ib.getProject());
  const smileAt90 = at(await info(), [90, 0, 100, 0]).id;
  await studio.call((ib) => { ib.setChannel('smile', 100); ib.setChannel('yaw', 90); ib.fitToDrawing(); });
  const at90 = await shownPath('lipUp');
  const generated = curveOf(saved, smileAt90, 'lipUp');  // as the file keeps it: to 1/1000 px
  assert.equal(at90.length, generated.length);
  at90.forEach((v, i) => assert.ok(Math.abs(v - generated[i]) <= 0.0005, `at Y 90 the generated version is shown: ${v} vs ${generated[i]}`));
  await studio.page.screenshot({ path: `${SHOTS}/faces_generate_smile_90.png` });
  // Part way round, the smile is still on: the in-between of the drawn and the generated smile.
  await studio.call((ib) => ib.setChannel('yaw', 45));
  const smiling = await shownPath('lipUp');
  await studio.call((ib) => ib.setChannel('smile', 0));
  const neutral = await shownPath('lipUp');
  const front = curveOf(saved, 'e2', 'lipUp');
  for (let i = 0; i < smiling.length; i += 2) {
    const want = (front[i] + at90[i]) / 2, wantY = (front[i + 1] + at90[i + 1]) / 2;
    assert.ok(Math.abs(smiling[i] - want) < 0.01 && Math.abs(smiling[i + 1] - wantY) < 0.01,
      `point ${i / 2}: (${smiling[i]}, ${smiling[i + 1]}) is the smile's in-between (${want}, ${wantY})`);
  }
  // The corners are lifted against the neutral turned there (smaller y is higher).
  assert.ok(smiling[1] < neutral[1] - 5, `left corner ${smiling[1]} above the neutral's ${neutral[1]}`);
  await studio.call((ib) => ib.setChannel('smile', 100));
  await studio.page.screenshot({ path: `${SHOTS}/faces_generate_smile_45.png` });
});

test('an edited version is kept by regenerating, and the status line says so', async () => {
  const smileAt90 = at(await info(), [90, 0, 100, 0]).id;
  await studio.call((ib, id) => { ib.editExtreme(id); ib.selectAll(); ib.transformSelection({ dy: 6 }); }, smileAt90);
  await studio.settle();
  assert.equal(at(await info(), [90, 0, 100, 0]).edited, true);
  assert.equal(await studio.page.getByTestId(`extreme-generated-${smileAt90}`).textContent(), 'edited');
  const edited = await shownPath('lipUp');
  await studio.page.getByTestId('faces-generate-method').selectOption('ratio');
  await studio.page.getByTestId('faces-generate').click();
  const status = await studio.textMatching('status', /edited, kept/);
  assert.match(status, /mouth smile 100 % at Y 90°, X 0°: edited, kept/);
  assert.match(status, /Regenerated 1/);
  await studio.call((ib, id) => ib.editExtreme(id), smileAt90);
  assert.deepEqual(await shownPath('lipUp'), edited, 'the edit is still there');
  await studio.page.getByTestId('extreme-list').scrollIntoViewIfNeeded();
  await studio.page.screenshot({ path: `${SHOTS}/faces_generate_kept.png` });
});

test('saving and opening again keeps the marks', async () => {
  const text = await studio.call((ib) => ib.projectText());
  await studio.call((ib) => ib.newProject());
  const opened = await studio.call((ib, t) => ib.loadProject(t), text);
  assert.equal(opened.ok, true, opened.error);
  await studio.call((ib) => ib.selectModel('face'));
  await studio.settle();
  const m = await info();
  const smileAt90 = at(m, [90, 0, 100, 0]), surpriseAt90 = at(m, [90, 0, 0, 100]);
  assert.equal(smileAt90.generated, 'smile');
  assert.equal(smileAt90.edited, true);
  assert.equal(surpriseAt90.generated, 'surprise');
  assert.equal(surpriseAt90.edited, false, 'an untouched version is still the generator\'s own');
  assert.equal(await studio.page.getByTestId(`extreme-generated-${smileAt90.id}`).textContent(), 'edited');
  assert.equal(await studio.page.getByTestId(`extreme-generated-${surpriseAt90.id}`).textContent(), 'generated');
  assert.deepEqual(studio.errors, []);
});
