// The facial-emotion examples of the File menu (web/tools/make_face_examples.mjs made them),
// opened through the wasm module as the studio opens them: each face's parts have the emotion
// channels the example is about, its emotional versions are drawn at the front (copied from the
// neutral, only the channel's parts re-drawn), its hints turn the whole head, the studio's
// generator made one version per hint and emotion (marked), the shot keys the emotions, and
// every frame draws each curve of the faces once, with the features inside the head.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, statSync } from 'node:fs';

import { EXAMPLES } from '../src/project_files.js';
import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(1000, 700, 1); });

const path = (name) => `${root}public/examples/${name}.inkbetween.json`;
const GIRL = { prefix: 'g-', parts: { 'g-eyes': ['laughing', 'troubled', 'surprised'], 'g-pupils': ['laughing', 'troubled', 'surprised'], 'g-mouth': ['laughing', 'troubled', 'surprised'] }, hints: [45, 90] };
const BOY = {
  prefix: 'b-', hints: [45],
  parts: { 'b-eyes': ['happy', 'troubled', 'surprised'], 'b-pupils': ['happy', 'troubled', 'surprised'], 'b-eyebrows': ['happy', 'troubled', 'surprised'], 'b-nose': ['happy'], 'b-mouth': ['happy', 'troubled', 'surprised'] },
};
const FACE_EXAMPLES = { 'faces-girl': { girl: GIRL }, 'faces-boy': { boy: BOY }, 'faces-mixed': { boy: BOY, girl: GIRL } };
/// Curves of the faces that are not features: kept out of the "inside the head" check.
const NOT_FEATURES = /-(head|hair|hair-back|neck|shoulders|ear-left|ear-right|lash-left|lash-right)$/;

const fileOf = (name) => JSON.parse(readFileSync(path(name), 'utf8'));
const emotionChannels = (model) => model.channels.filter((c) => c.parts?.length);
/// The degree of every emotion channel at an extreme, and its (yaw, pitch).
const at = (model, e) => ({ yaw: e.coords[0], pitch: e.coords[1], degrees: Object.fromEntries(model.channels.map((c, i) => [c.id, e.coords[i]]).filter(([id]) => emotionChannels(model).some((c) => c.id === id))) });
const neutralAt = (model, e) => Object.values(at(model, e).degrees).every((d) => d === 0);

/// What the camera draws at frame f: {curve id: [x, y, ...]}, and the ids in order.
function drawnAt(f) {
  core.setCameraView(true);
  core.goToFrame(f);
  core.frame();
  const out = new Map();
  for (let i = 0, p; (p = core.drawingPath(i)); i++) {
    assert.ok(!out.has(p.id), `frame ${f}: ${p.id} drawn once`);
    out.set(p.id, p.points);
  }
  return out;
}
const box = (pts) => {
  const xs = pts.filter((_, i) => i % 2 === 0), ys = pts.filter((_, i) => i % 2 === 1);
  return { x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys) };
};

for (const [name, faces] of Object.entries(FACE_EXAMPLES)) {
  test(`${name}: in the File menu, under 1 MB, opens in the wasm module`, () => {
    assert.ok(EXAMPLES.some((e) => e.url === `examples/${name}.inkbetween.json`), 'listed');
    assert.ok(statSync(path(name)).size < 1_000_000, `${statSync(path(name)).size} bytes`);
    const file = readFileSync(path(name), 'utf8');
    ok(core.loadProject(file), name);
    assert.deepEqual(core.models().map((m) => m.id).sort(), Object.keys(faces).sort());
    // The file is what the studio saves: unchanged by save -> load.
    assert.deepEqual(JSON.parse(core.saveProject()), JSON.parse(file));
  });

  test(`${name}: each facial part has its own emotion channels (0..100 %, neutral at 0), as the studio reads them`, () => {
    const project = fileOf(name);
    ok(core.loadProject(JSON.stringify(project)));
    for (const [id, face] of Object.entries(faces)) {
      const model = project.models.find((m) => m.id === id);
      const info = core.modelInfo(id);
      for (const [part, channels] of Object.entries(face.parts)) {
        assert.ok(model.parts.some((p) => p.id === part), `${id} has part ${part}`);
        const of = emotionChannels(model).filter((c) => c.parts.includes(part)).map((c) => c.id);
        assert.deepEqual(of.sort(), [...channels].sort(), `${id}: the emotion channels of ${part}`);
      }
      for (const c of emotionChannels(model)) {
        assert.deepEqual([c.min, c.max, c.default], [0, 100, 0], `${id}.${c.id}: a degree 0..100 %`);
        const read = info.channels.find((x) => x.id === c.id);
        assert.deepEqual([...(read.parts ?? [])].sort(), [...c.parts].sort(), `${id}.${c.id}: the studio reads its parts`);
      }
      // The whole model's curves (head outline, hair) are in no part with emotions.
      const inParts = new Set(model.parts.filter((p) => face.parts[p.id]).flatMap((p) => p.curves));
      assert.ok(!inParts.has(`${face.prefix}head`) && !inParts.has(`${face.prefix}hair`), `${id}: the head outline and hair are the whole model's`);
    }
  });

  test(`${name}: emotions drawn at the front from copies of the neutral, neutral hints turning the whole head, one generated version per hint and drawn version`, () => {
    const project = fileOf(name);
    for (const [id, face] of Object.entries(faces)) {
      const model = project.models.find((m) => m.id === id);
      const emotions = emotionChannels(model);
      const drawn = model.extremes.filter((e) => !e.generated);
      const front = drawn.find((e) => neutralAt(model, e) && e.coords[0] === 0 && e.coords[1] === 0);
      assert.ok(front, `${id}: a neutral at the front`);
      const curve = (e, c) => JSON.stringify(e.curves.find((s) => s.id === c));
      /// The one emotion channel above 0 % at an extreme, with its degree (none: neutral or mixed).
      const single = (e) => { const up = Object.entries(at(model, e).degrees).filter(([, d]) => d > 0); return up.length === 1 ? up[0] : null; };
      const versions = drawn.filter((e) => e.coords[0] === 0 && e.coords[1] === 0 && single(e));
      for (const c of emotions) {
        const mine = versions.filter((e) => single(e)[0] === c.id);
        assert.ok(mine.some((e) => single(e)[1] === 100), `${id}: ${c.id} at 100 % drawn at the front`);
        // Only the channel's parts were re-drawn: every other curve is the neutral's, exactly.
        const curves = new Set(model.parts.filter((p) => c.parts.includes(p.id)).flatMap((p) => p.curves));
        for (const version of mine) {
          let changed = 0;
          for (const s of front.curves) {
            if (curves.has(s.id)) changed += curve(version, s.id) !== curve(front, s.id);
            else assert.equal(curve(version, s.id), curve(front, s.id), `${id}.${c.id} ${single(version)[1]} %: ${s.id} is the neutral's`);
          }
          assert.ok(changed >= c.parts.length, `${id}.${c.id} ${single(version)[1]} %: its parts re-drawn (${changed} curves)`);
        }
      }
      assert.ok(versions.length > emotions.length || name !== 'faces-girl', 'the girl has a drawn intermediate degree');
      for (const yaw of face.hints) {
        const hint = drawn.filter((e) => neutralAt(model, e) && e.coords[0] === yaw);
        assert.equal(hint.length, 1, `${id}: a neutral hint at Y ${yaw}`);
        assert.notEqual(curve(hint[0], `${face.prefix}head`), curve(front, `${face.prefix}head`), `${id}: the head outline turns at Y ${yaw}`);
        // One generated version per drawn version: the same channel at the same degree.
        for (const v of versions) {
          const [c, degree] = single(v);
          const made = model.extremes.filter((e) => e.coords[0] === yaw && e.coords[1] === 0 && single(e)?.[0] === c && single(e)[1] === degree);
          assert.equal(made.length, 1, `${id}: ${c} ${degree} % at Y ${yaw}`);
          assert.equal(made[0].generated?.channel, c, `${id}: ${c} ${degree} % at Y ${yaw} is marked generated for its channel`);
          assert.match(made[0].generated.fingerprint, /^[0-9a-f]{16}$/);
        }
      }
      assert.equal(model.extremes.length, 1 + versions.length * (1 + face.hints.length) + face.hints.length,
        `${id}: drawn ${drawn.length}, generated ${model.extremes.length - drawn.length}`);
    }
  });

  test(`${name}: the shot keys the emotions and the turn; every frame draws each curve once inside the camera's frame, features inside the head`, () => {
    const project = fileOf(name);
    ok(core.loadProject(JSON.stringify(project)));
    const tracks = core.timelineInfo().tracks;
    const instances = core.sceneInfo().instances;
    for (const [id, face] of Object.entries(faces)) {
      const model = project.models.find((m) => m.id === id);
      const inst = instances.find((i) => i.modelId === id).id;
      const keyed = tracks.filter((t) => t.object === inst);
      const emotions = emotionChannels(model).map((c) => c.id);
      const peak = (p) => Math.max(...(keyed.find((t) => t.property === p)?.keys.map((k) => k.value) ?? [-1]));
      if (project.models.some((m) => m.emotionGroups?.length)) {
        // Mixed: keyed as applying the model's group does, every member at degree x amount.
        const [group] = model.emotionGroups;
        for (const m of group.members) assert.equal(peak(`channel:${m.channel}`), m.degree, `${id}: ${group.name}'s ${m.channel} at full amount`);
        assert.ok(group.members.length >= 2, `${id}: ${group.name} mixes emotions`);
        assert.ok(emotions.includes(group.members[0].channel));
      } else {
        for (const c of emotions) assert.equal(peak(`channel:${c}`), 100, `${id}: ${c} keyed up to 100 %`);
        assert.equal(peak('yaw'), Math.max(...face.hints), `${id}: turns as far as its last hint`);
      }
    }
    const frameCount = core.timelineInfo().frameCount;
    const first = drawnAt(0);
    for (let f = 0; f < frameCount; f += 3) {
      const shown = f === 0 ? first : drawnAt(f);
      for (const [id, face] of Object.entries(faces)) {
        const model = project.models.find((m) => m.id === id);
        const all = model.extremes[0].curves.map((s) => s.id);
        const everywhere = all.filter((c) => model.extremes.every((e) => e.curves.find((s) => s.id === c).visible !== false));
        const mine = [...shown.keys()].filter((c) => c.startsWith(face.prefix));
        assert.ok(mine.length >= everywhere.length && mine.length <= all.length, `frame ${f}: ${id} draws ${mine.length} curves (${everywhere.length}..${all.length})`);
        for (const c of mine) assert.ok(shown.get(c).every(Number.isFinite), `frame ${f}: ${c} finite`);
        const head = box(shown.get(`${face.prefix}head`));
        for (const c of mine) {
          const b = box(shown.get(c));
          assert.ok(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= 1280 && b.y1 <= 720, `frame ${f}: ${c} inside the camera's 1280 x 720 frame`);
        }
        for (const c of mine.filter((k) => !NOT_FEATURES.test(k))) {
          const b = box(shown.get(c));
          assert.ok(b.x0 >= head.x0 - 2 && b.x1 <= head.x1 + 2 && b.y0 >= head.y0 - 2 && b.y1 <= head.y1 + 2, `frame ${f}: ${c} inside the head`);
        }
      }
    }
  });
}

test('faces-girl: her expressions change only her features; the turn changes her outline and carries her nose to the front edge', () => {
  ok(core.loadProject(readFileSync(path('faces-girl'), 'utf8')));
  const inst = core.sceneInfo().instances[0].id;
  const value = (p, f) => { core.goToFrame(f); return ok(core.propertyValue(inst, p)); };
  assert.equal(value('channel:laughing', 20), 100);
  assert.equal(value('yaw', 20), 0);
  const neutral = drawnAt(0), laughing = drawnAt(20), profile = drawnAt(60);
  assert.deepEqual(laughing.get('g-head'), neutral.get('g-head'), 'laughing at the front: the same head outline');
  const mouth = (d) => box(d.get('g-mouth'));
  assert.ok(mouth(laughing).y1 - mouth(laughing).y0 > 2 * (mouth(neutral).y1 - mouth(neutral).y0), 'the laughing mouth opens');
  // In profile the outline is another drawing, and the nose has gone to its front edge.
  assert.notDeepEqual(profile.get('g-head'), neutral.get('g-head'), 'the outline turns');
  const middle = (d, c) => { const b = box(d.get(c)); return (b.x0 + b.x1) / 2; };
  assert.ok(middle(profile, 'g-nose') - middle(neutral, 'g-nose') > 80, `the nose moves ${(middle(profile, 'g-nose') - middle(neutral, 'g-nose')).toFixed(0)} px to the face's front edge`);
});

test("faces-mixed: the group's keys mix two emotions on the girl's mouth", () => {
  ok(core.loadProject(readFileSync(path('faces-mixed'), 'utf8')));
  // The groups as the studio reads them from the file.
  const groups = ok(core.emotionGroups('girl'));
  assert.deepEqual(groups.map((g) => [g.name, g.members.map((m) => [m.channelId, m.degree])]), [['bittersweet', [['laughing', 50], ['troubled', 50]]]]);
  const girl = core.sceneInfo().instances.find((i) => i.modelId === 'girl').id;
  core.goToFrame(40);
  assert.equal(ok(core.propertyValue(girl, 'channel:laughing')), 50);
  assert.equal(ok(core.propertyValue(girl, 'channel:troubled')), 50);
  const neutral = drawnAt(0).get('g-mouth'), mixed = drawnAt(40).get('g-mouth');
  assert.notDeepEqual(mixed, neutral, 'the mixed mouth is not the neutral one');
  // Half laughing, half troubled: wider and more open than the neutral mouth.
  assert.ok(box(mixed).x1 - box(mixed).x0 > box(neutral).x1 - box(neutral).x0, 'wider than the neutral');
});
