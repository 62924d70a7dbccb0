// The Gas section without a page (web/src/gas_text.js) and every gas binding (wasm/bind_gas.cpp)
// on the built module, as the panel calls them: a new phenomenon, its path drawn with pen records
// into its parts, a component ticked, settings as the file's "gas" object accepted and refused,
// the particle count, and a phenomenon surviving save and open.
import test from 'node:test';
import assert from 'node:assert/strict';

import { componentChoices, drawHint, GAS_GROUPS, GAS_LISTS, gasInView, gasStatusText, numberPatch, tickPatch, typedNumber } from '../src/gas_text.js';
import { Phase, RecordQueue } from '../src/records.js';
import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

const models = [{ id: 'm1', gas: false, tree: false }, { id: 'g1', gas: true }, { id: 't1', tree: true }, { id: 'g2', gas: true }];
const instances = [{ id: 'i1', modelId: 'm1' }, { id: 'i2', modelId: 'g1' }, { id: 'i3', modelId: 'g2' }, { id: 'i4', modelId: 'g2' }];

test('the phenomenon in view: the selected one, else the timeline instance\'s', () => {
  assert.deepEqual(gasInView(models, instances, 'g2', 'i4'), { modelId: 'g2', instanceId: 'i4' });
  assert.deepEqual(gasInView(models, instances, 'g2', 'i1'), { modelId: 'g2', instanceId: 'i3' }, 'its first instance');
  assert.deepEqual(gasInView(models, instances, 'm1', 'i2'), { modelId: 'g1', instanceId: 'i2' });
  assert.equal(gasInView(models, instances, 'm1', 'i1'), null);
  assert.equal(gasInView(models, instances, 't1', ''), null, 'a tree is no phenomenon');
  assert.deepEqual(gasInView(models, [], 'g1', ''), { modelId: 'g1', instanceId: '' });
});

test('components are the ordinary models, never a phenomenon, a tree or itself', () => {
  assert.deepEqual(componentChoices(models, 'g1').map((m) => m.id), ['m1']);
  assert.deepEqual(componentChoices([], 'g1'), []);
});

test('inputs make patches with the file\'s names; a tick adds or removes one id', () => {
  assert.deepEqual(numberPatch('rate', false, 30), { rate: 30 });
  assert.deepEqual(numberPatch('bounce', true, 0.5), { physics: { bounce: 0.5 } });
  const s = { components: ['a'], speedlines: [] };
  assert.deepEqual(tickPatch(s, 'components', 'b', true), { components: ['a', 'b'] });
  assert.deepEqual(tickPatch(s, 'components', 'a', true), { components: ['a'] }, 'never twice');
  assert.deepEqual(tickPatch(s, 'components', 'a', false), { components: [] });
  assert.deepEqual(tickPatch({}, 'afterPhysics', 'f', true), { afterPhysics: ['f'] });
  for (const bad of ['', ' ', 'abc', 'NaN', 'Infinity', '1e999']) assert.equal(typedNumber(bad), null, bad);
  assert.equal(typedNumber(' 2.5 '), 2.5);
  assert.equal(typedNumber('-1'), -1);
});

test('the status line says the count or why it draws nothing', () => {
  assert.equal(gasStatusText(null), '');
  assert.equal(gasStatusText({ seconds: 1.5, particles: 0, alive: 0, problem: 'draw Boundary A and Boundary B in an extreme' }),
    'Draws nothing yet: draw Boundary A and Boundary B in an extreme.');
  assert.equal(gasStatusText({ seconds: 2, particles: 1, alive: 1, problem: '' }), '1 particle at 2 s.');
  assert.equal(gasStatusText({ seconds: 2, particles: 100000, alive: 250000, problem: '' }),
    '100000 particles at 2 s (250000 alive, cut at the bound).');
  assert.match(drawHint('boundaryA'), /Boundary A/);
  assert.match(drawHint('acceleration'), /acceleration curve/);
});

test('every input of the panel is a number of the core\'s rules, and every rule has an input', async () => {
  const core = await loadCore();
  const rules = core.gasRules();
  const inputs = GAS_GROUPS.flatMap((g) => g.fields.map((f) => `${f.physics ? 'physics.' : ''}${f.field}`)).sort();
  assert.deepEqual(rules.map((r) => `${r.physics ? 'physics.' : ''}${r.field}`).sort(), inputs);
  for (const r of rules) assert.ok(r.lo < r.hi && r.step > 0 && r.what.length > 0, r.field);
  assert.deepEqual(GAS_LISTS.map((l) => l.list), ['components', 'speedlines', 'afterPhysics']);
  core.dispose();
});

function drawLine(core, [x0, y0], [x1, y1], n = 30) {
  const q = new RecordQueue();
  for (let i = 0; i <= n; i++) {
    const t = i / n;
    q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, 0.6, 0, 0, i * 8);
  }
  q.push(Phase.Up, 1, 0, x1, y1, 0.6, 0, 0, n * 8 + 8);
  const { data, count } = q.take();
  ok(core.pointer(data, count), 'the line');
  core.frame();
}

/// A phenomenon drawn as the panel's Draw buttons and the pen do it, and a puff model.
function drawnPhenomenon(core) {
  const id = ok(core.newPhenomenon());
  drawLine(core, [380, 500], [340, 150]);
  ok(core.drawGasPart(id, 'boundaryB'));
  drawLine(core, [420, 500], [470, 150]);
  ok(core.drawGasPart(id, 'acceleration'));
  drawLine(core, [100, 560], [400, 500]);
  const puff = ok(core.createModel('puff', false));
  return { id, puff };
}

test('a new phenomenon is drawn with the pen into its parts, and counts particles once it has a component', async () => {
  const core = await loadCore();
  ok(core.resize(800, 600, 1));
  const id = ok(core.newPhenomenon());
  assert.match(id, /^m\d+$/);
  assert.deepEqual(core.models().map((m) => [m.id, m.gas]), [[id, true]]);
  let info = ok(core.gasInfo(id));
  for (const f of ['id', 'name', 'settings', 'parts', 'instances', 'seconds', 'particles', 'alive', 'problem']) assert.ok(f in info, f);
  assert.equal(info.name, 'Phenomenon 1');
  assert.deepEqual(info.parts.map((p) => [p.role, p.name, p.curves]),
    [['boundaryA', 'Boundary A', 0], ['boundaryB', 'Boundary B', 0], ['acceleration', 'Acceleration', 0]]);
  assert.equal(info.problem, 'draw Boundary A and Boundary B in an extreme');
  assert.equal(core.currentPart(), info.parts[0].partId, 'the pen draws Boundary A first');
  const settings = JSON.parse(info.settings);
  assert.equal(settings.rate, 20);
  assert.equal(settings.physics.enabled, false);
  ok(core.undo(), 'New phenomenon is one undo step');
  assert.deepEqual(core.models(), []);
  core.dispose();

  const drawn = await loadCore();
  ok(drawn.resize(800, 600, 1));
  const { id: gas, puff } = drawnPhenomenon(drawn);
  info = ok(drawn.gasInfo(gas));
  assert.deepEqual(info.parts.map((p) => p.curves), [1, 1, 1]);
  assert.equal(info.problem, 'tick a component: a drawn model its particles are drawn with');
  ok(drawn.setGasSettings(gas, JSON.stringify({ components: [puff] })));
  drawn.goToFrame(24);
  info = ok(drawn.gasInfo(gas));
  assert.equal(info.problem, '');
  assert.equal(info.seconds, 1);
  assert.ok(info.particles > 5 && info.particles <= 21, `about 20 a second: ${info.particles}`);
  drawn.dispose();
});

test('bad settings are refused with the field\'s path and change nothing', async () => {
  const core = await loadCore();
  ok(core.resize(800, 600, 1));
  const { id } = drawnPhenomenon(core);
  const before = core.saveProject();
  refused(core.setGasSettings(id, '{"rate": 5000}'), /^rate: 5000 is outside 0\.\.1000$/);
  refused(core.setGasSettings(id, '{"physics": {"friction": -1}}'), /^physics\.friction: -1 is outside 0\.\.1$/);
  refused(core.setGasSettings(id, '{"components": ["nope"]}'), /^components\[0\]: no model nope$/);
  refused(core.setGasSettings(id, `{"components": ["${id}"]}`), /cannot be its own component/);
  refused(core.setGasSettings(id, '{"rate": 1'), /top level|rate/);
  refused(core.setGasSettings(id, ''), /the settings are empty/);
  refused(core.setGasSettings(id, '{"emission": "burst"}'), /expected "rate" or "count"/);
  refused(core.setGasSettings(id, '{"seed": 5}'), /seed: expected a string/);
  refused(core.setGasSettings('m404', '{}'), /no model m404/);
  refused(core.drawGasPart(id, 'tail'), /no path part "tail"/);
  refused(core.clearGasPart('m404', 'boundaryA'), /no model m404/);
  assert.equal(core.saveProject(), before);
  core.dispose();
});

test('a phenomenon and its settings survive save and open', async () => {
  const core = await loadCore();
  ok(core.resize(800, 600, 1));
  const { id, puff } = drawnPhenomenon(core);
  ok(core.setGasSettings(id, JSON.stringify({ components: [puff], outlines: 'each', physics: { enabled: true, groundY: 300 } })));
  const text = core.saveProject();
  assert.match(text, /"version":11,/);
  assert.match(text, /"gas":\{"boundaryA":/);
  const other = await loadCore();
  ok(other.loadProject(text));
  const a = JSON.parse(ok(core.gasInfo(id)).settings), b = JSON.parse(ok(other.gasInfo(id)).settings);
  assert.deepEqual(b, a);
  assert.equal(b.outlines, 'each');
  assert.equal(b.physics.groundY, 300);
  assert.deepEqual(b.components, [puff]);
  core.dispose();
  other.dispose();
});
