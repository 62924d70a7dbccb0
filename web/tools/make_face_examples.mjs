// Regenerates the facial-emotion examples (dissertation chapter 6) in public/examples/ through
// the wasm core, after building the app module: `node web/tools/make_face_examples.mjs`.
// The faces are face_drawing.mjs's, drawn with synthetic pen strokes (fitted by the core as a
// hand-drawn curve is). Each model has emotion channels (custom channels 0..100 % that list the
// parts they change); its emotional versions are whole-model extremes drawn at the front, copied
// from the neutral with only those parts re-drawn; its hints are neutral extremes at other
// viewpoints (the whole head turned); the studio's generator makes the rest (docs/faces.md).
// - faces-girl (fig. 6.4): eyes, pupils, mouth; laughing (with a smile drawn at 40 %), troubled,
//   surprised; hints at Y = 45 and 90; she turns from the front to profile while her expression
//   changes.
// - faces-boy (fig. 6.5): eyes, pupils, eyebrows, nose, mouth; happy, troubled, surprised; one
//   hint at Y = 45; he turns to it, laughing, then worried, then astonished.
// - faces-mixed (fig. 6.2d): both, side by side: each takes on a mixed expression through an
//   emotion group of its model, keyed by the studio's Apply with an amount; the boy turns to her.
import { loadCore } from '../test/support/load_core.mjs';
import { BOY_PARTS, boyCurves, GIRL_PARTS, girlCurves } from './face_drawing.mjs';
import { CHANNELS, drawStrokes, keys, modelProject, write } from './model_drawing.mjs';

const core = await loadCore();
core.resize(1400, 1200, 1);  // every pen sample on the paper (the shoulders go below the picture)
const need = (r, what) => { if (!r.ok) throw new Error(`${what}: ${r.error}`); return r.value; };

/// An emotion channel: a custom channel 0..100 % (its degree), listing the parts it changes.
const emotion = (id, parts) => ({ id, name: id, kind: 'custom', min: 0, max: 100, default: 0, parts });

/// A face model: `curvesAt(yaw, design)` draws it; `emotions` [{channel, design, parts, degrees}]
/// are drawn at the front at 100 % (and at each of `degrees` {degree: design}); `hints` are the yaws of the neutral hints. Ids get `prefix` so
/// that two faces can share a project. Returns the model (format 9 fields included).
function faceModel({ id, name, prefix, curvesAt, parts, emotions, hints }) {
  const rename = (c) => ({ ...c, id: `${prefix}${c.id}` });
  const drawn = (yaw, design) => {
    const curves = curvesAt(yaw, design).map(rename);
    const strokes = drawStrokes(core, curves, [0, 0], 8);  // a pen sample every 8 px: 15 extremes in a file
    return curves.map((c, i) => ({ c, s: { ...strokes[i], id: c.id, ...(c.visible === false ? { visible: false } : {}) } }));
  };
  const ordered = (entries) => [...entries].sort((a, b) => b.c.depth - a.c.depth).map((e) => e.s);
  const channels = [...CHANNELS, ...emotions.map((e) => emotion(e.channel, e.parts.map((p) => `${prefix}${p}`)))];
  const at = (yaw, degrees = {}) => [yaw, 0, ...emotions.map((e) => degrees[e.channel] ?? 0)];
  const front = drawn(0, 'neutral');
  const extremes = [{ id: `${prefix}neutral`, coords: at(0), curves: ordered(front) }];
  for (const e of emotions) {
    // Copied from the neutral, the channel's parts re-drawn (copy and re-edit), at 100 % and at
    // any intermediate degree the animator wants drawn rather than blended.
    const mine = new Set(e.parts.flatMap((p) => parts[p]).map((c) => `${prefix}${c}`));
    for (const [degree, design] of [[100, e.design], ...Object.entries(e.degrees ?? {}).map(([d, x]) => [Number(d), x])]) {
      const redrawn = new Map(drawn(0, design).filter((x) => mine.has(x.c.id)).map((x) => [x.c.id, x]));
      extremes.push({ id: `${prefix}${e.channel}${degree === 100 ? '' : `-${degree}`}`, coords: at(0, { [e.channel]: degree }),
        curves: ordered(front.map((x) => redrawn.get(x.c.id) ?? x)) });
    }
  }
  for (const yaw of hints) extremes.push({ id: `${prefix}hint-${yaw}`, coords: at(yaw), curves: ordered(drawn(yaw, 'neutral')) });
  return {
    id, name, blend: 'linear', channels,
    parts: Object.entries(parts).map(([p, curves]) => ({ id: `${prefix}${p}`, name: p, curves: curves.map((c) => `${prefix}${c}`) })),
    extremes,
  };
}

const girl = (centre, scale = 1) => faceModel({
  id: 'girl', name: 'girl', prefix: 'g-', curvesAt: (yaw, design) => girlCurves(yaw, design, centre, scale), parts: GIRL_PARTS,
  emotions: ['laughing', 'troubled', 'surprised'].map((c) => ({ channel: c, design: c, parts: ['eyes', 'pupils', 'mouth'], ...(c === 'laughing' ? { degrees: { 40: 'smiling' } } : {}) })),
  hints: [45, 90],
});
const boy = (centre, scale = 1) => faceModel({
  id: 'boy', name: 'boy', prefix: 'b-', curvesAt: (yaw, design) => boyCurves(yaw, design, centre, scale), parts: BOY_PARTS,
  emotions: [
    { channel: 'happy', design: 'laughing', parts: ['eyes', 'pupils', 'eyebrows', 'nose', 'mouth'] },
    { channel: 'troubled', design: 'troubled', parts: ['eyes', 'pupils', 'eyebrows', 'mouth'] },
    { channel: 'surprised', design: 'surprised', parts: ['eyes', 'pupils', 'eyebrows', 'mouth'] },
  ],
  hints: [45],
});

/// Opens `models` as a project (an instance of each), returns the instance ids. The models carry
/// format 9's fields (a channel's `parts`, a model's `emotionGroups`), so the skeleton project is
/// given that version.
function openProject(name, models, frameCount) {
  need(core.loadProject(JSON.stringify({ ...modelProject(name, models, frameCount), version: 9 })), name);
  need(core.setOutput(1280, 720, 'paper', false), 'output');
  return models.map((m) => need(core.addInstance(m.id), `instance of ${m.id}`));
}

/// Models -> Generate expressions (robust) on each model: every version of its drawn ones at
/// every hint, marked generated.
function generate(modelIds) {
  for (const m of modelIds) {
    const report = need(core.generateExpressions(m, 'robust'), `generate ${m}`);
    if (report.problems.length) throw new Error(`generate ${m}: ${report.problems.join('; ')}`);
    console.log(`  ${m}: ${report.message}`);
  }
}

/// Models -> Emotion groups -> Apply on `instance` at `frame` with the amount at `amount` %.
function applyGroup(instance, group, frame, amount) {
  core.goToFrame(frame);
  need(core.applyEmotionGroup(instance, group.id, amount), `apply ${group.name} at ${frame}`);
}

// Fig. 6.4: the girl turns from the front to profile; she laughs at the front, grows troubled
// as she turns, and is surprised in profile, then turns back a little.
{
  const model = girl([640, 330], 1.4);
  const [inst] = openProject('faces-girl', [model], 84);
  generate(['girl']);
  keys(core, inst, 'yaw', [[0, 0, 'hold'], [20, 0], [40, 45], [54, 90, 'hold'], [70, 90], [83, 45]]);
  keys(core, inst, 'channel:laughing', [[0, 0], [8, 40], [16, 100, 'hold'], [26, 100], [40, 0]]);
  keys(core, inst, 'channel:troubled', [[0, 0, 'hold'], [28, 0], [44, 100, 'hold'], [52, 100], [60, 0]]);
  keys(core, inst, 'channel:surprised', [[0, 0, 'hold'], [54, 0], [62, 100, 'hold'], [74, 100], [83, 30]]);
  write(core, 'faces-girl', '(laughing, troubled, surprised; turning to profile)');
}

// Fig. 6.5: the boy, one hint at three-quarter view: he laughs, turns to it, worries, is astonished.
{
  const model = boy([640, 330], 1.4);
  const [inst] = openProject('faces-boy', [model], 72);
  generate(['boy']);
  keys(core, inst, 'yaw', [[0, 0, 'hold'], [18, 0], [34, 45, 'hold']]);
  keys(core, inst, 'channel:happy', [[0, 0], [10, 100, 'hold'], [22, 100], [36, 0]]);
  keys(core, inst, 'channel:troubled', [[0, 0, 'hold'], [30, 0], [42, 100, 'hold'], [50, 100], [56, 0]]);
  keys(core, inst, 'channel:surprised', [[0, 0, 'hold'], [52, 0], [60, 100, 'hold'], [71, 100]]);
  write(core, 'faces-boy', '(happy, troubled, surprised; turning to three-quarter view)');
}

// Fig. 6.2d: mixed emotions from emotion groups. The girl's "bittersweet" (half laughing, half
// troubled) fades in with the group's amount; the boy's "cheeky" (happy with a little surprise)
// comes on at once, then at half strength, and he turns to her.
{
  const b = boy([370, 320]), g = girl([910, 320]);
  g.emotionGroups = [{ id: 'g-bittersweet', name: 'bittersweet', members: [{ channel: 'laughing', degree: 50 }, { channel: 'troubled', degree: 50 }] }];
  b.emotionGroups = [{ id: 'b-cheeky', name: 'cheeky', members: [{ channel: 'happy', degree: 70 }, { channel: 'surprised', degree: 40 }] }];
  const [bi, gi] = openProject('faces-mixed', [b, g], 72);
  generate(['boy', 'girl']);
  for (const [f, amount] of [[8, 0], [28, 100]]) applyGroup(gi, g.emotionGroups[0], f, amount);
  for (const [f, amount] of [[20, 0], [24, 100], [44, 100], [56, 50]]) applyGroup(bi, b.emotionGroups[0], f, amount);
  keys(core, bi, 'yaw', [[0, 0, 'hold'], [44, 0], [60, 45, 'hold']]);
  write(core, 'faces-mixed', '(emotion groups: bittersweet, cheeky)');
}
