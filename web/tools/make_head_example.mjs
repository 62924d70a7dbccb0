// Regenerates public/examples/head.inkbetween.json through the wasm core (after building the
// app module): `node web/tools/make_head_example.mjs`.
// A head turning from the front to profile both ways, through extremes at Y = 0 (front), 45 and
// 315 (three-quarter views) and 90 and 270 (profiles), drawn with synthetic pen strokes along
// the head of head_drawing.mjs as seen from there. The instance stands on the camera's axis (its
// drawing is centred in the camera's frame), so the camera sees it square on: its Y rotation is
// the extreme's angle.
import { loadCore } from '../test/support/load_core.mjs';
import { headCurves } from './head_drawing.mjs';
import { CHANNELS, extreme, keys, modelProject, open, write } from './model_drawing.mjs';

const core = await loadCore();
core.resize(1000, 700, 1);

export const HEAD_YAWS = [0, 45, 90, 270, 315];
const extremes = HEAD_YAWS.map((yaw, i) => extreme(core, `e${i + 1}`, [yaw, 0], headCurves(yaw).curves));
const part = (id, curves) => ({ id, name: id, curves });
const parts = [
  part('head', ['head', 'neck', 'collar', 'hair', 'nose', 'mouth']),
  part('eyes', ['eye-left', 'eye-right', 'iris-left', 'iris-right', 'brow-left', 'brow-right']),
  part('ears', ['ear-left', 'ear-right', 'ear-left-inner', 'ear-right-inner']),
];
const [inst] = open(core, modelProject('head', [{ id: 'head', name: 'head', blend: 'linear', channels: CHANNELS, parts, extremes }]));
// Front, a turn to the profile on our right (held), back through the front to the other profile
// (held), and home: each turn eases out of and into its hold.
keys(core, inst, 'yaw', [[0, 0, 'hold'], [6, 0], [18, 90, 'hold'], [28, 90], [40, 0, 'hold'], [44, 0], [56, -90, 'hold'], [64, -90], [71, 0]]);
write(core, 'head', '(turns to both profiles)');
