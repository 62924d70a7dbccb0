// docs/automation.md says what window.inkbetween has and returns: every member it documents
// exists on the page and every member the page has is documented; every object shape it
// documents (`{id, points, ...}`, `[{boneId, ...}]`) is what the member returns, field for
// field, in a studio where each member has something to return; the brush settings table lists
// exactly the keys getBrush() gives.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { line, startStudio } from './support/studio_page.mjs';

const doc = readFileSync(new URL('../../docs/automation.md', import.meta.url), 'utf8');
// The page's surface: everything before the wasm module's section.
const surface = doc.slice(0, doc.indexOf('## The wasm module'));

/// The rows of the surface's member tables (headed "| member | returns | ..."): [member cell, returns cell].
function rows() {
  const out = [];
  let inMembers = false;
  for (const l of surface.split('\n')) {
    if (!l.startsWith('|')) { inMembers = false; continue; }
    const cells = l.split(/(?<!\\)\|/).slice(1, -1).map((c) => c.trim());
    if (cells[0] === 'member') { inMembers = true; continue; }
    if (inMembers && cells[0].startsWith('`')) out.push([cells[0], cells[1] ?? '']);
  }
  return out;
}

/// Members named in a first cell: `name(` or a bare `ready` / `canvas`.
function membersIn(cell) {
  const names = [...cell.matchAll(/`(\w+)\(/g)].map((m) => m[1]);
  const bare = /^`(\w+)`$/.exec(cell);
  return bare ? [bare[1]] : names;
}

const memberRows = rows().filter(([first]) => membersIn(first).length > 0);
const documented = new Set(memberRows.flatMap(([first]) => membersIn(first)));

/// A documented shape: {keys: {name: shape|null}} for objects, {of: shape} for lists of objects.
function parseShape(text) {
  let i = 0;
  const space = () => { while (/\s/.test(text[i])) i++; };
  const value = () => {
    space();
    if (text[i] === '{') return object();
    if (text[i] === '[') {
      i++;
      space();
      const inner = text[i] === '{' ? object() : (skipUntil(']'), null);
      space();
      if (text[i] === ']') i++;
      return inner ? { of: inner } : null;
    }
    skipUntil(',}]');
    return null;
  };
  const skipUntil = (stops) => {
    let depth = 0;
    while (i < text.length && !(depth === 0 && stops.includes(text[i]))) {
      if ('[{'.includes(text[i])) depth++;
      if (']}'.includes(text[i])) depth--;
      i++;
    }
  };
  const object = () => {
    i++;  // {
    const keys = {};
    for (;;) {
      space();
      if (text[i] === '}') { i++; return { keys }; }
      const key = /^\w+/.exec(text.slice(i))[0];
      i += key.length;
      const optional = text[i] === '?';
      if (optional) i++;
      space();
      keys[key] = { shape: null, optional };
      if (text[i] === ':') { i++; keys[key].shape = value(); }
      space();
      if (text[i] === ',') i++;
    }
  };
  return value();
}

/// The shapes written in a returns cell, in order (`{...}` and `[{...}]` in backticks).
function shapesIn(cell) {
  return [...cell.matchAll(/`(\[?\{[^`]*\}\]?)`/g)].map((m) => parseShape(m[1])).filter(Boolean);
}

/// Where `value` differs from `shape` ("" when it matches): the same keys at every level shown.
function mismatch(value, shape, path) {
  if (shape.of) {
    if (!Array.isArray(value) || value.length === 0) return `${path}: expected a non-empty list to check, got ${JSON.stringify(value)}`;
    for (let i = 0; i < value.length; i++) {
      const m = mismatch(value[i], shape.of, `${path}[${i}]`);
      if (m) return m;
    }
    return '';
  }
  if (value === null || typeof value !== 'object' || Array.isArray(value)) return `${path}: expected an object, got ${JSON.stringify(value)}`;
  const got = Object.keys(value);
  const undocumented = got.filter((k) => !(k in shape.keys));
  const absent = Object.entries(shape.keys).filter(([k, d]) => !d.optional && !got.includes(k)).map(([k]) => k);
  if (undocumented.length || absent.length) {
    return `${path}: documented {${Object.keys(shape.keys)}} but the page returns {${got}}` +
      (undocumented.length ? `; not documented: ${undocumented}` : '') + (absent.length ? `; missing: ${absent}` : '');
  }
  for (const [k, d] of Object.entries(shape.keys)) {
    if (!d.shape || !(k in value)) continue;
    const m = mismatch(value[k], d.shape, `${path}.${k}`);
    if (m) return m;
  }
  return '';
}

// For each documented shape: the member it is of, and a call that returns a value of it.
// `shape` picks the row's shape when the returns cell has several.
const PROBES = {
  loadProject: { call: (ib) => ib.loadProject(ib.getProject()), refused: (ib) => ib.loadProject('{') },
  stats: { call: (ib) => ib.stats() },
  inkLatency: { call: (ib) => ib.inkLatency() },
  snapshot: { call: (ib) => ib.snapshot() },
  getView: { call: (ib) => ib.getView() },
  output: { call: (ib) => ib.output() },
  setOutput: { call: (ib) => ib.setOutput({}), refused: (ib) => ib.setOutput({ width: 3 }) },
  exportFile: { call: (ib) => ib.exportFile({ format: 'svg', frames: '0' }), refused: (ib) => ib.exportFile({ format: 'svg', frames: '0-99999' }) },
  strokePath: { call: (ib) => ib.strokePath(0) },
  oversketchPreview: { call: (ib) => ib.oversketchPreview() },
  message: { call: (ib) => ib.message() },
  setBrushStyle: { call: (ib) => ib.setBrushStyle({}), refused: (ib) => ib.setBrushStyle({ kind: 'crayon' }) },
  getBrushStyle: { call: (ib) => ib.getBrushStyle() },
  strokeColourAt: { call: (ib) => ib.strokeColourAt(250, 140) },  // on the probes' stroke
  dabs: { call: (ib) => ib.dabs(0) },
  models: { call: (ib) => ib.models() },
  modelInfo: { call: (ib) => ib.modelInfo() },
  sliders: { call: (ib) => ib.sliders() },
  sortingOrder: { call: (ib) => ib.sortingOrder() },
  drawingPath: { call: (ib) => ib.drawingPath(0) },
  scene: { call: (ib) => ib.scene() },
  timeline: { call: (ib) => ib.timeline() },
  pointPick: { call: (ib) => ib.pointPick() },
  groups: { call: (ib) => ib.groups() },
  deformSettings: { call: (ib) => ib.deformSettings() },
  brushTips: { call: (ib) => ib.brushTips() },
  skeleton: { call: (ib) => ib.skeleton(), rigged: true },
  bonePose: { call: (ib) => ib.bonePose(ib.skeleton().bones[0].id), rigged: true },
  copyPose: { call: (ib) => ib.copyPose(), rigged: true },
  screenBones: { call: (ib) => ib.screenBones(), rigged: true },
  autosaveState: { call: (ib) => ib.autosaveState() },
  layoutState: { call: (ib) => ib.layoutState() },
};

/// The documented shapes and the member each belongs to.
function documentedShapes() {
  const out = [];
  for (const [first, returns] of memberRows) {
    const shapes = shapesIn(returns);
    if (shapes.length === 0) continue;
    const members = membersIn(first);
    // A row of one member: its shapes (alternatives such as ok / refused; the first is the
    // success). A row of several: the shapes belong to the members in order of appearance
    // among those that have a probe.
    const probed = members.filter((m) => PROBES[m]);
    if (probed.length === 0) { out.push({ member: members.join(', '), shape: shapes[0], probe: null }); continue; }
    if (members.length === 1) {
      const probe = PROBES[members[0]];
      out.push({ member: members[0], shape: shapes[0], probe });
      // A second shape of one member is its refusal ({ok: false, error}): checked when probed.
      if (shapes[1]) out.push({ member: members[0], shape: shapes[1], probe: probe.refused ? { call: probe.refused } : null });
      continue;
    }
    probed.forEach((m, k) => out.push({ member: m, shape: shapes[Math.min(k, shapes.length - 1)], probe: PROBES[m] }));
  }
  return out;
}

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

test('every member the docs name is on window.inkbetween, and every member it has is documented', async () => {
  const members = await studio.call((ib) => Object.keys(ib));
  const missing = [...documented].filter((m) => !members.includes(m));
  const undocumented = members.filter((m) => !documented.has(m));
  assert.deepEqual(missing, [], 'documented but not on the page');
  assert.deepEqual(undocumented, [], 'on the page but not documented');
});

test('every documented shape is what the page returns, field for field', async () => {
  const shapes = documentedShapes();
  assert.ok(shapes.length >= 20, `found ${shapes.length} shapes in the docs`);
  const unprobed = shapes.filter((s) => !s.probe).map((s) => s.member);
  assert.deepEqual(unprobed, [], 'each documented shape has a probe here');

  // A sketch stroke painted with dabs, made a model; a group of its points; an instance with a key.
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrushStyle({ kind: 'paint' }); });
  await studio.stroke(line([100, 100], [400, 180], 40, 0.6));
  const results = [];
  const check = async (member) => {
    const s = shapes.filter((x) => x.member === member);
    for (const { shape, probe } of s) {
      const value = await studio.call(`(ib) => (${probe.call})(ib)`);
      const m = mismatch(value, shape, member);
      if (m) results.push(m);
    }
  };
  const png = [...readFileSync(new URL('../../native_tests/data/tips/grey1.png', import.meta.url))];
  assert.ok(await studio.call((ib, bytes) => ib.loadBrushTip('grain.png', bytes), png));
  for (const member of ['stats', 'inkLatency', 'getView', 'strokePath', 'message', 'setBrushStyle', 'getBrushStyle', 'dabs', 'brushTips', 'autosaveState', 'strokeColourAt', 'oversketchPreview', 'layoutState']) await check(member);
  await studio.call((ib) => { ib.selectAll(); ib.createModel('box'); });
  await studio.openSection('models');
  await studio.page.getByTestId('part-add').click();
  for (const member of ['models', 'sliders', 'sortingOrder', 'drawingPath']) await check(member);
  await studio.call((ib) => ib.setTool('group'));
  await studio.stroke([{ x: 60, y: 60 }, { x: 460, y: 60 }, { x: 460, y: 260 }, { x: 60, y: 260 }, { x: 60, y: 61 }], { pointerType: 'mouse' });
  await studio.call((ib) => ib.saveGroup('all'));
  for (const member of ['pointPick', 'groups', 'modelInfo', 'deformSettings']) await check(member);
  await studio.call((ib) => { ib.addInstance(); ib.setKey({ object: ib.scene().instances[0].id, property: 'yaw', frame: 3, value: 20 }); });
  for (const member of ['scene', 'timeline', 'snapshot', 'loadProject', 'output', 'setOutput', 'exportFile']) await check(member);
  const hand = readFileSync(new URL('../../public/examples/hand.inkbetween.json', import.meta.url), 'utf8');
  assert.deepEqual(await studio.call((ib, text) => ib.loadProject(text), hand), { ok: true });
  const parts = await studio.call((ib) => ib.modelInfo(ib.models()[0].id).parts.map((p) => p.id));
  assert.ok(await studio.call((ib, p) => ib.addOrderOverride({ kind: 'inFront', frontPart: p[2], backPart: p[1],
    rangeChannel: '', from: 0, to: 10 }), parts));
  for (const member of ['skeleton', 'bonePose', 'copyPose', 'screenBones']) await check(member);
  const checked = new Set(['stats', 'inkLatency', 'getView', 'strokePath', 'message', 'setBrushStyle', 'getBrushStyle', 'dabs', 'brushTips', 'strokeColourAt', 'models',
    'modelInfo', 'sliders', 'sortingOrder', 'drawingPath', 'pointPick', 'groups', 'deformSettings', 'scene', 'timeline',
    'snapshot', 'loadProject', 'output', 'setOutput', 'exportFile', 'skeleton', 'bonePose', 'copyPose', 'screenBones', 'autosaveState',
    'oversketchPreview', 'layoutState']);
  assert.deepEqual(shapes.map((s) => s.member).filter((m) => !checked.has(m)), [], 'every shape was checked');
  assert.deepEqual(results, []);
  assert.deepEqual(studio.errors, []);
});

test('the brush settings table lists exactly the keys getBrush() returns', async () => {
  const table = surface.slice(surface.indexOf('Brush settings (`setBrush`)'));
  const keys = table.split('\n').filter((l) => l.startsWith('| `')).flatMap((l) => [...l.split('|')[1].matchAll(/`(\w+)`/g)].map((m) => m[1]));
  const brush = await studio.call((ib) => Object.keys(ib.getBrush()));
  assert.deepEqual([...keys].sort(), [...brush].sort());
});
