// The gas examples of the File menu (web/tools/make_gas_examples.mjs made them), opened through
// the wasm module as the studio opens them: each is listed, small, in the current format and
// unchanged by save -> load; its phenomena are sound (their parts hold a boundary each and an
// acceleration curve in every extreme, their components are models of the file that are not
// phenomena); its frames show particles (more strokes than the scenery alone, changing from
// frame to frame) drawn with the components' own drawings; a frame reached by playing equals
// the same frame evaluated cold (scrub = play). Then what each example is for.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';
import { checkShippedExample } from './support/shipped_example.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(1000, 700, 1); });

const path = (name) => `${root}public/examples/${name}.inkbetween.json`;
export const GAS_EXAMPLES = ['gas-chimney', 'gas-barbecue', 'gas-hose', 'gas-cartoon'];
const file = (name) => JSON.parse(readFileSync(path(name), 'utf8'));
const phenomenaOf = (project) => project.models.filter((m) => m.gas);

/// What the camera draws at frame f (the playhead moved there): [{id, points}] in drawing order.
function drawnAt(f) {
  core.setCameraView(true);
  core.goToFrame(f);
  core.frame();
  const out = [];
  for (let i = 0, p; (p = core.drawingPath(i)); i++) out.push({ id: p.id, points: p.points });
  return out;
}
/// The scenery's curves alone: how many curves the non-phenomenon, non-component models draw.
function sceneryCount(project) {
  const used = new Set(phenomenaOf(project).flatMap((m) => [...m.gas.components ?? [], ...m.gas.speedlines ?? [], ...m.gas.afterPhysics ?? []]));
  const scenery = project.models.filter((m) => !m.gas && !used.has(m.id));
  const placed = new Set(project.scene.instances.map((i) => i.model));
  return scenery.filter((m) => placed.has(m.id)).reduce((n, m) => n + m.extremes[0].curves.length, 0);
}

for (const name of GAS_EXAMPLES) {
  test(`${name}: in the File menu, under 1 MB, current format, unchanged by save -> load`, () => checkShippedExample(core, name));

  test(`${name}: its phenomena are sound`, () => {
    const project = file(name);
    const ids = new Map(project.models.map((m) => [m.id, m]));
    const phenomena = phenomenaOf(project);
    assert.ok(phenomena.length >= 1, 'has a phenomenon');
    for (const m of phenomena) {
      const parts = new Map(m.parts.map((p) => [p.id, p]));
      assert.ok(m.channels.some((c) => c.id === 'age' && c.kind === 'custom' && c.min === 0 && c.max === 100), `${m.id} has the channel age`);
      for (const role of ['boundaryA', 'boundaryB', 'acceleration']) {
        const part = parts.get(m.gas[role]);
        assert.ok(part, `${m.id}.gas.${role} names a part`);
        assert.equal(part.curves.length, 1, `${m.id}: ${part.name} holds one curve`);
        for (const e of m.extremes) {
          const curve = e.curves.find((c) => c.id === part.curves[0]);
          assert.ok(curve && !curve.closed && curve.path.points.length >= 8, `${m.id} ${e.id}: ${part.name} is an open drawn stroke`);
        }
      }
      const lists = [...m.gas.components, ...m.gas.speedlines, ...m.gas.afterPhysics];
      assert.ok(m.gas.components.length >= 1, `${m.id} has components`);
      for (const c of lists) {
        const component = ids.get(c);
        assert.ok(component && !component.gas && component.id !== m.id, `${m.id}: component ${c} is a model, not a phenomenon`);
        assert.ok(component.extremes.every((e) => e.curves.length >= 1), `${c} is drawn`);
      }
      assert.ok(project.scene.instances.some((i) => i.model === m.id), `${m.id} is placed`);
    }
    // The studio agrees: nothing to draw first, particles alive at the middle of the shot.
    ok(core.loadProject(readFileSync(path(name), 'utf8')));
    core.goToFrame(Math.floor(core.timelineInfo().frameCount / 2));
    for (const m of phenomena) {
      const info = ok(core.gasInfo(m.id));
      assert.equal(info.problem, '', `${m.id}: ${info.problem}`);
      assert.ok(info.particles >= 5 && info.particles <= 400, `${m.id}: ${info.particles} particles alive (modest, yet some)`);
      assert.equal(info.particles, info.alive, `${m.id}: none cut by the bound`);
    }
  });

  test(`${name}: plays with particles drawn, and a frame scrubbed to equals it played to`, () => {
    const project = file(name);
    ok(core.loadProject(readFileSync(path(name), 'utf8')));
    const frames = core.timelineInfo().frameCount;
    const scenery = sceneryCount(project);
    const sample = [Math.floor(frames / 3), Math.floor((2 * frames) / 3), frames - 1];
    // Played: every frame from 0 in turn, as playback steps through them.
    const played = new Map();
    for (let f = 0; f < frames; f++) {
      const d = drawnAt(f);
      if (sample.includes(f)) played.set(f, d);
    }
    // The path is the phenomenon's extremes, never drawn in the frame: what is drawn beyond the
    // scenery is particles.
    const pathCurves = new Set(phenomenaOf(project).flatMap((m) => m.parts.flatMap((p) => p.curves)));
    for (const f of sample) {
      const drawn = played.get(f);
      assert.deepEqual(drawn.filter((c) => pathCurves.has(c.id)).map((c) => c.id), [], `frame ${f}: no path curve drawn`);
      assert.ok(drawn.length > scenery + 5, `frame ${f}: ${drawn.length} curves drawn, the scenery alone has ${scenery}`);
    }
    assert.notDeepEqual(played.get(sample[0]), played.get(sample[1]), 'the particles move');
    // Cold: the project opened afresh and the playhead put straight on the frame, latest first.
    ok(core.loadProject(readFileSync(path(name), 'utf8')));
    for (const f of [...sample].reverse()) assert.deepEqual(drawnAt(f), played.get(f), `frame ${f}: scrubbed = played`);
  });
}

test('gas-chimney: the view turns round the cottage, the smoke puffs grow and fade with age', () => {
  const project = file('gas-chimney');
  const [smoke] = phenomenaOf(project);
  const yaws = new Set(smoke.extremes.map((e) => e.coords[0]));
  const ages = new Set(smoke.extremes.map((e) => e.coords[2]));
  assert.ok(yaws.size >= 4 && ages.size >= 3, `the path drawn from ${yaws.size} sides at ${ages.size} ages`);
  ok(core.loadProject(readFileSync(path('gas-chimney'), 'utf8')));
  const instances = core.sceneInfo().instances;
  const yawAt = (f) => { core.goToFrame(f); return instances.map((i) => ok(core.propertyValue(i.id, 'yaw'))); };
  const [a, b] = [yawAt(0), yawAt(143)];
  assert.ok(b.every((y, i) => Math.abs(y - a[i]) >= 90), `the cottage and its smoke turn together: ${a} -> ${b}`);
  for (const id of smoke.gas.components) {
    const puff = project.models.find((m) => m.id === id);
    const byAge = [...puff.extremes].filter((e) => e.coords[0] === 0).sort((p, q) => p.coords[2] - q.coords[2]);
    const width = (e) => { const xs = e.curves[0].path.points.filter((_, k) => k % 2 === 0); return Math.max(...xs) - Math.min(...xs); };
    assert.ok(width(byAge.at(-1)) > 2 * width(byAge[0]), `${id} grows with age`);
    assert.ok(byAge.at(-1).curves[0].style.color[3] < 0.1 && byAge[0].curves[0].style.color[3] > 0.9, `${id} fades out`);
  }
  assert.equal(smoke.gas.outlines, 'common', 'the puffs share one outline');
});

test('gas-barbecue: fire and smoke, two phenomena drawn as one block, flames drawn through their life', () => {
  const project = file('gas-barbecue');
  const phenomena = phenomenaOf(project);
  assert.equal(phenomena.length, 2);
  const fire = phenomena.find((m) => m.id === 'bbq-fire');
  for (const id of fire.gas.components) {
    const ages = project.models.find((m) => m.id === id).extremes.map((e) => e.coords[2]);
    assert.ok(ages.length >= 3 && Math.min(...ages) === 0 && Math.max(...ages) === 100, `${id}: drawn at ages ${ages}`);
  }
  // Consecutive in depth (no scenery instance between them): their particles are sorted together.
  const z = (id) => project.scene.instances.find((i) => i.model === id).position[2];
  assert.ok(z('bbq-fire') < z('barbecue') && z('bbq-smoke') < z('barbecue'), 'both in front of the barbecue');
});

test('gas-hose: drops turned along the flow, speedlines, physics at the end of the arc with foam', () => {
  const [jet] = phenomenaOf(file('gas-hose'));
  const g = jet.gas;
  assert.equal(g.alignToFlow, true);
  assert.ok(g.speedlines.length === 1 && g.speedlineShare > 0, 'speedlines');
  assert.ok(g.physics.enabled && g.afterPhysics.length === 1 && g.physics.bounce > 0, 'physics takes over, drops become foam');
  const drop = file('gas-hose').models.find((m) => m.id === g.components[0]);
  assert.ok(new Set(drop.extremes.map((e) => e.coords[0])).size >= 4, 'the drop is drawn from four sides');
  // The arc ends above the lawn physics bounces on.
  const a = jet.extremes[0].curves.find((c) => c.id === jet.parts.find((p) => p.id === g.boundaryA).curves[0]).path.points;
  assert.ok(a.at(-1) < g.physics.groundY, `the path ends at y ${a.at(-1)}, above the ground at ${g.physics.groundY}`);
});

test('gas-cartoon: seven letters, seven phenomena, each with its own components', () => {
  const project = file('gas-cartoon');
  const phenomena = phenomenaOf(project);
  assert.equal(phenomena.length, 7);
  const all = phenomena.flatMap((m) => m.gas.components);
  assert.equal(new Set(all).size, all.length, 'no component shared between letters');
  // Styles differ: the cartoon letters' flames have thick outlines, the bluish one is blue.
  const bodyOf = (m) => project.models.find((c) => c.id === m.gas.components[0]).extremes[1].curves.find((c) => c.id.endsWith('-body'));
  const widths = phenomena.map((m) => bodyOf(m).style.pressure.maxWidth);
  assert.ok(widths[1] > 2 * widths[0] && widths[4] > 2 * widths[6], `A and the first O drawn with thick outlines: ${widths}`);
  const [r, , b] = bodyOf(phenomena[3]).style.fill;
  assert.ok(b > r, 'T burns blue');
  // The letters catch fire one after another.
  const starts = phenomena.map((m) => m.gas.startSeconds);
  assert.ok(starts.every((s, i) => i === 0 || s > starts[i - 1]), `starts ${starts}`);
});
