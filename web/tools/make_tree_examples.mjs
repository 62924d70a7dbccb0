// Regenerates the tree examples (dissertation chapter 8) in public/examples/ through the wasm
// core, after building the app module: `node web/tools/make_tree_examples.mjs`.
// Each file holds a repository drawn as an animator would (tree_drawing.mjs: two branches, and
// two foliage clouds where the trees are leafy), trees made from the presets as the Trees
// section makes them (addTree), and their instances keyed:
// - trees-bare: a bare tree seen regular, from the side and from above (fig. 8.8), turning;
// - trees-leafy: a leafy tree seen from below and from behind, in wind that rises and falls;
// - trees-pine-spruce: one skeleton (ABOP's monopodial tree, fig. 8.3(b)) twice, the pine drawn
//   as its global foliage outline and the spruce with every foliage element outlined (fig. 8.11);
// - trees-oak-orbit: an oak (fig. 8.13) with the camera orbiting it once, level, in a light breeze.
import { loadCore } from '../test/support/load_core.mjs';
import { keys, modelProject, rad, write } from './model_drawing.mjs';
import { repository } from './tree_drawing.mjs';

const core = await loadCore();
core.resize(1000, 800, 1);
const FRAMES = 72;
const need = (r, what) => { if (!r.ok) throw new Error(`${what}: ${r.error}`); return r.value; };

/// Opens a project of the repository's models, each given its role (the Models section's
/// Tree repository), the camera's output at 1280 x 720.
function openRepository(name, { leafy }) {
  const repo = repository(core, { leafy });
  const project = modelProject(name, repo.map((r) => r.model), FRAMES);
  need(core.loadProject(JSON.stringify(project)), name);
  for (const { model, role } of repo) need(core.setTreeRole(model.id, role), `${model.id} as ${role}`);
  need(core.setOutput(1280, 720, 'paper', false), 'output');
  return repo;
}

/// A tree of `preset` with `settings` (setTreeSettings), and `count` instances of it (the one
/// addTree makes first). Returns {model, instances}.
function tree(preset, settings, count = 1) {
  const model = need(core.addTree(preset), `tree ${preset}`);
  if (settings) need(core.setTreeSettings(model, settings), `settings of ${preset}`);
  const instances = core.sceneInfo().instances.filter((i) => i.modelId === model).map((i) => i.id);
  // More instances stand where Add tree stood the first (addInstance puts them at the origin).
  const at = core.sceneInfo().instances.find((i) => i.id === instances[0]).position;
  while (instances.length < count) {
    const id = need(core.addInstance(model), `instance of ${preset}`);
    place(id, { 'position.x': at[0], 'position.y': at[1], 'position.z': at[2] });
    instances.push(id);
  }
  return { model, instances };
}

/// Stands instance `id` with its foot at picture px (640 + dx, 480) of the field (a third up from
/// the bottom, dx from the middle), `k` times as deep as Add tree stood it (there the tree is
/// 60% of the field's height), so it looks 1/k as large. For the unturned camera of these files.
function stand(id, k, dx = 0) {
  const cam = core.sceneInfo().camera;
  const at = core.sceneInfo().instances.find((i) => i.id === id).position;
  const depth = (at[2] - cam.position[2]) * k;
  const perPicturePx = depth / (1000 * cam.zoom);
  place(id, { 'position.x': cam.position[0] + (640 + dx) * perPicturePx, 'position.y': cam.position[1] + 480 * perPicturePx,
    'position.z': cam.position[2] + depth });
}

/// Sets each of `values` ({property: value}) of `object`, unkeyed.
function place(object, values) {
  for (const [property, value] of Object.entries(values)) need(core.setProperty(object, property, value), `${object}.${property}`);
}

/// The camera level, turned by `yaw` about the vertical (its Y rotation: it looks along
/// (sin, 0, cos)), `distance` from the tree's foot `foot`
/// (scene px) and seeing it at picture px (640, 480) of the field: the picture's origin is the
/// field's top-left corner, on the optical axis, so the camera stands off the line of sight by
/// the field's 640 x 480 px at that distance (its right (cos, 0, -sin), its down +y).
function cameraAt(foot, distance, yaw) {
  const f = [Math.sin(rad(yaw)), 0, Math.cos(rad(yaw))], right = [Math.cos(rad(yaw)), 0, -Math.sin(rad(yaw))];
  const s = distance / 1000;
  const p = [0, 1, 2].map((i) => foot[i] - distance * f[i] - 640 * s * right[i] - 480 * s * (i === 1 ? 1 : 0));
  return { 'position.x': p[0], 'position.y': p[1], 'position.z': p[2], yaw };
}

/// Keys the camera along `views(t)` (t from 0 to 1) every `every` frames.
function keyCamera(views, every = 6) {
  const track = {};
  for (let f = 0; f < FRAMES; f += every) {
    for (const [p, v] of Object.entries(views(f / (FRAMES - 1)))) (track[p] ??= []).push([f, v, 'linear']);
  }
  for (const [p, v] of Object.entries(views(1))) track[p].push([FRAMES - 1, v, 'linear']);
  for (const [property, list] of Object.entries(track)) keys(core, 'camera', property, list);
}

// Fig. 8.8: one bare tree, three instances: regular, from the side (turned 90°), from above
// (tipped 90°), side by side; all three turn a quarter round over the shot.
{
  openRepository('trees-bare', { leafy: false });
  const { instances } = tree('deciduous', { trunkWidth: 22, tipWidth: 2 }, 3);
  const views = [{ yaw: 0, pitch: 0 }, { yaw: 90, pitch: 0 }, { yaw: 0, pitch: 90 }];
  instances.forEach((id, i) => {
    stand(id, 1.7, (i - 1) * 400);
    place(id, { pitch: views[i].pitch });
    keys(core, id, 'yaw', [[0, views[i].yaw, 'linear'], [FRAMES - 1, views[i].yaw + 90, 'linear']]);
  });
  write(core, 'trees-bare', '(regular, side, from above; turning)');
}

// A leafy tree seen from below (tipped -60°) and from behind (turned 180°), in wind: calm,
// a gust at frame 30, dying down.
{
  openRepository('trees-leafy', { leafy: true });
  const { instances } = tree('deciduous', { depth: 5, foliageOrder: 2, foliageScale: 1.6, trunkWidth: 22, tipWidth: 2, detail: 0, windGusts: 0.9 }, 2);
  stand(instances[0], 1.5, -300);
  stand(instances[1], 1.5, 300);
  place(instances[0], { pitch: -60 });
  place(instances[1], { yaw: 180 });
  for (const id of instances) {
    keys(core, id, 'tree:wind.strength', [[0, 0, 'ease'], [30, 14, 'ease'], [FRAMES - 1, 3, 'ease']]);
    keys(core, id, 'tree:wind.direction', [[0, 0, 'linear'], [FRAMES - 1, 40, 'linear']]);
  }
  write(core, 'trees-leafy', '(from below, from behind; in wind)');
}

// Fig. 8.11: the monopodial skeleton twice with the same foliage: the pine drawn as the global
// outline of its foliage, the spruce with every foliage element outlined.
{
  openRepository('trees-pine-spruce', { leafy: true });
  const { instances } = tree('pine', { foliageOrder: 1, foliageScale: 0.9, trunkWidth: 16, tipWidth: 1.5, windStrength: 3, windGusts: 0.6 }, 2);
  stand(instances[0], 1.3, -280);
  stand(instances[1], 1.3, 280);
  keys(core, instances[0], 'tree:detail', [[0, 0, 'hold']]);  // a tree's look is keyed, as channels are
  keys(core, instances[1], 'tree:detail', [[0, 2, 'hold']]);
  for (const id of instances) keys(core, id, 'yaw', [[0, 0, 'linear'], [FRAMES - 1, 45, 'linear']]);
  write(core, 'trees-pine-spruce', '(pine: global outline; spruce: every element)');
}

// Fig. 8.13: an oak; the camera orbits it once, level, in a light breeze.
{
  openRepository('trees-oak-orbit', { leafy: true });
  const { instances } = tree('oak', { foliageOrder: 3, foliageScale: 1, trunkWidth: 26, tipWidth: 2, detail: 2, windStrength: 4, windGusts: 0.5 });
  const [id] = instances;
  // The foot at the scene's origin, the camera as far as Add tree stood the tree.
  const cam = core.sceneInfo().camera;
  const distance = core.sceneInfo().instances.find((i) => i.id === id).position[2] - cam.position[2];
  place(id, { 'position.x': 0, 'position.y': 0, 'position.z': 0 });
  keyCamera((t) => cameraAt([0, 0, 0], distance, 360 * t));
  write(core, 'trees-oak-orbit', '(camera orbit)');
}
