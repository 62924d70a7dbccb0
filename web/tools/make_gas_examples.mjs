// Regenerates the gas examples (dissertation chapter 9, section 9.4) in public/examples/ through
// the wasm core, after building the app module: `node web/tools/make_gas_examples.mjs`.
// Each file holds scenery (gas_scenery.mjs), a repository of components drawn as an animator
// would (gas_components.mjs) and phenomena (gas_paths.mjs: a model whose extremes are the
// animation path and acceleration curve, with its GasSpec), their instances placed and keyed:
// - gas-chimney: a cottage turning round with smoke from its chimney (fig. 9.4); the smoke's
//   path drawn from four sides and at three ages (the plume grows and bends in the wind), its
//   puffs grow and fade as they rise and merge under one common outline;
// - gas-barbecue: a kettle barbecue with fire (flames through their life) and smoke, the two
//   phenomena sorted together (figs. 9.5-9.6);
// - gas-hose: a garden hose's water jet, drops seen from several sides turned along the flow,
//   speedlines on top, and physics at the end of the arc: drops bounce on the lawn as foam
//   (fig. 9.7);
// - gas-cartoon: the word CARTOON, its letters catching fire one after another, each in its own
//   style with its own components (fig. 9.8: C traditional, A cartoon with thick outlines,
//   R smokey, T bluish, O cartoon, O smokey, N traditional).
import { writeFileSync } from 'node:fs';

import { loadCore, root } from '../test/support/load_core.mjs';
import { keys, modelProject, write } from './model_drawing.mjs';
import { flameComponent, foam, smokePuff, speedline, waterDrop } from './gas_components.mjs';
import { accelerationCurve, along, boundariesAbout, gasSpec, phenomenonModel } from './gas_paths.mjs';
import { CHIMNEY_TOP, GRILL, LAWN_Y, NOZZLE, WORD, barbecueCurves, hoseCurves, houseModel, housePoint, stillModel, wordCurves } from './gas_scenery.mjs';

const core = await loadCore();
core.resize(2000, 1400, 1);  // room on the screen for every curve of the field while it is drawn
const need = (r, what) => { if (!r.ok) throw new Error(`${what}: ${r.error}`); return r.value; };
const ACCELERATION_AT = [60, 690];  // where the acceleration curves are drawn (never shown in the frame)

/// Opens `models` as a project of `frames` frames (the camera's output 1280 x 720), adds an
/// instance of each of `instances` ([{model, z}]: z px behind the scenery's plane, negative in
/// front) and returns their ids in order.
function openProject(name, models, frames, instances) {
  need(core.loadProject(JSON.stringify(modelProject(name, models, frames))), name);
  need(core.setOutput(1280, 720, 'paper', false), 'output');
  return instances.map(({ model, z = 0 }) => {
    const id = need(core.addInstance(model), `instance of ${model}`);
    for (const [p, v] of [['position.x', 0], ['position.y', 0], ['position.z', z]]) need(core.setProperty(id, p, v), `${id}.${p}`);
    return id;
  });
}

/// Gives the open project's phenomenon models their specs (`specs`: {modelId: gas}) and writes
/// it. The specs go into the saved form (file format 10); read back through the core, so the
/// file is exactly what the studio saves.
function writeWithGas(name, specs, extra) {
  const project = JSON.parse(core.saveProject());
  for (const m of project.models) if (specs[m.id]) m.gas = specs[m.id];
  project.version = Math.max(project.version, 10);
  const read = core.loadProject(JSON.stringify(project));
  if (!read.ok && process.env.INK_GAS_RAW) {
    // A core without format 10 yet: the saved form as the format describes it, unchecked.
    writeFileSync(`${root}public/examples/${name}.inkbetween.json`, `${JSON.stringify(project)}\n`);
    console.log(`wrote ${name} raw (the core refused it: ${read.error})`);
    return;
  }
  need(read, `${name} with its phenomena`);
  const back = JSON.parse(core.saveProject());
  const lost = Object.keys(specs).filter((id) => !back.models.find((m) => m.id === id)?.gas);
  if (lost.length) throw new Error(`${name}: the core does not keep the gas of ${lost} (format ${back.version})`);
  write(core, name, extra);
}

// ---- Chimney smoke seen from several angles (fig. 9.4) ----
{
  const house = houseModel(core);
  const puffs = [
    smokePuff(core, 'puff-light', 'smoke puff (light)', { line: '#6f6f78', fill: '#f1f1f3' }),
    smokePuff(core, 'puff-grey', 'smoke puff (grey)', { line: '#5c5c66', fill: '#d4d4da' }, { R: [11, 24, 38], alpha: [0.95, 0.7, 0] }),
  ];
  // The plume at three ages (fig. 9.1): a short straight wisp, a column leaning with the wind
  // (+x of the house), a long plume bent over; drawn from four sides (the wind seen across,
  // coming at the viewer, from behind, going away).
  const plume = (age) => {
    const k = age / 100, height = 200 + 100 * k, drift = 20 + 240 * k;
    return (u) => [CHIMNEY_TOP[0] + drift * u ** 1.7 + 12 * Math.sin(2 * Math.PI * 1.1 * u) * k,
      CHIMNEY_TOP[1] - 6 - height * u, CHIMNEY_TOP[2] + 0.3 * drift * Math.sin(Math.PI * u)];
  };
  const views = [];
  for (const yaw of [0, 90, 180, 270]) {
    for (const age of [0, 50, 100]) {
      const centre = along((u) => housePoint(plume(age)(u), yaw).slice(0, 2));
      const { a, b } = boundariesAbout(centre, (u) => (9 + 58 * u ** 0.85) * (0.75 + 0.25 * age / 100));
      const acceleration = accelerationCurve(ACCELERATION_AT, 200, (s) => -60 * s ** 0.6 * (0.6 + 0.4 * age / 100));
      views.push({ yaw, pitch: 0, age, a, b, acceleration });
    }
  }
  const smoke = phenomenonModel(core, 'chimney-smoke', 'chimney smoke', views);
  const frames = 144;
  const [cottage, plumeId] = openProject('gas-chimney', [house, ...puffs, smoke], frames, [{ model: 'cottage' }, { model: 'chimney-smoke', z: -2 }]);
  // The view turns from the front round to behind the house; the plume grows over the shot.
  for (const id of [cottage, plumeId]) keys(core, id, 'yaw', [[0, 0, 'hold'], [12, 0, 'ease'], [66, 90, 'ease'], [120, 180, 'hold']]);
  keys(core, plumeId, 'channel:age', [[0, 0, 'linear'], [frames - 1, 100, 'linear']]);
  writeWithGas('gas-chimney', {
    'chimney-smoke': gasSpec('chimney-smoke', { rate: 7, speed: 95, startSeconds: -8, speedDeviation: 0.25, orientationDeviation: 30,
      depthScale: 0.8, size: 1.15, components: puffs.map((p) => p.id), outlines: 'common', bucketDepth: 60, seed: 41 }),
  }, '(cottage turning, smoke growing)');
}

// ---- A barbecue with fire and smoke (figs. 9.5-9.6) ----
{
  const grill = stillModel(core, 'barbecue', 'barbecue', barbecueCurves());
  const flames = [0, 1, 2].map((v) => flameComponent(core, `bbq-flame-${v}`, `flame ${v + 1}`, 'traditional', v));
  const puff = smokePuff(core, 'bbq-puff', 'smoke puff', { line: '#55555e', fill: '#c9c9cf' }, { R: [10, 24, 42], alpha: [0.85, 0.6, 0] });
  const [cx, cy] = GRILL.centre;
  // The fire: from the coals across the whole grate up to a tip; higher when it flares (age 100).
  const fireViews = [0, 100].map((age) => {
    const h = 110 + 60 * age / 100;
    const centre = along((u) => [cx + 12 * u * u, cy - 4 - h * u]);
    const { a, b } = boundariesAbout(centre, (u) => 118 * (1 - u) ** 0.75 + 6);
    return { yaw: 0, pitch: 0, age, a, b, acceleration: accelerationCurve(ACCELERATION_AT, 200, (s) => 50 * s) };
  });
  // The smoke: off the top of the fire, drifting up and to the left, slowing as it rises.
  const smokeViews = [{ yaw: 0, pitch: 0, age: 0 }].map((v) => {
    const centre = along((u) => [cx + 10 - 210 * u ** 1.5 + 14 * Math.sin(5 * u), cy - 90 - 290 * u]);
    return { ...v, ...boundariesAbout(centre, (u) => 30 + 70 * u), acceleration: accelerationCurve(ACCELERATION_AT, 200, (s) => -55 * s) };
  });
  const fire = phenomenonModel(core, 'bbq-fire', 'barbecue fire', fireViews);
  const smoke = phenomenonModel(core, 'bbq-smoke', 'barbecue smoke', smokeViews);
  const frames = 120;
  const [, fireId] = openProject('gas-barbecue', [grill, ...flames, puff, fire, smoke], frames,
    [{ model: 'barbecue' }, { model: 'bbq-fire', z: -2 }, { model: 'bbq-smoke', z: -1 }]);
  // The fire flares up when the fat drips (age 100), then settles.
  keys(core, fireId, 'channel:age', [[0, 0, 'ease'], [40, 100, 'ease'], [70, 100, 'ease'], [110, 20, 'ease']]);
  writeWithGas('gas-barbecue', {
    'bbq-fire': gasSpec('bbq-fire', { rate: 30, speed: 130, startSeconds: -3, speedDeviation: 0.3, orientationDeviation: 12, depthScale: 0.6, size: 1.1,
      accelerationHeight: 100, components: flames.map((f) => f.id), outlines: 'common', bucketDepth: 80, seed: 7 }),
    'bbq-smoke': gasSpec('bbq-smoke', { rate: 4, speed: 75, startSeconds: -8, speedDeviation: 0.3, orientationDeviation: 30, size: 1.1,
      components: [puff.id], outlines: 'common', bucketDepth: 80, seed: 8 }),
  }, '(fire flaring, smoke)');
}

// ---- A garden hose: water jet, speedlines and foam (fig. 9.7) ----
{
  const hose = stillModel(core, 'hose', 'garden hose', hoseCurves());
  const drop = waterDrop(core, 'drop', 'drop of water');
  const line = speedline(core, 'speedline', 'speedline');
  const froth = foam(core, 'foam', 'foam');
  const [mx, my] = NOZZLE.mouth, land = LAWN_Y - 40;
  // The arc: out of the nozzle up and to the right, over the top and down to just above the
  // lawn, where physics takes over; the jet spreads as it goes.
  const centre = along((u) => [mx + 700 * u, my - 4 * 190 * u * (1 - u) + (land - my) * u * u], 20);
  const jet = phenomenonModel(core, 'hose-jet', 'water jet', [{ yaw: 0, pitch: 0, age: 0, ...boundariesAbout(centre, (u) => 4 + 20 * u),
    // Fast out of the nozzle, slowest over the top, faster again falling.
    acceleration: accelerationCurve(ACCELERATION_AT, 200, (s) => 45 * (2 * s - 1) ** 2 - 45) }]);
  const frames = 120;
  const [, jetId] = openProject('gas-hose', [hose, drop, line, froth, jet], frames, [{ model: 'hose' }, { model: 'hose-jet', z: -2 }]);
  // The jet's view turns once round over the shot (its path is the same from every side): the
  // drops are seen from every side, their glints going round, while each keeps pointing along
  // the flow (a wide orientation deviation would turn them across it).
  keys(core, jetId, 'yaw', [[0, 0, 'linear'], [frames - 1, 360, 'linear']]);
  writeWithGas('gas-hose', {
    'hose-jet': gasSpec('hose-jet', { rate: 36, speed: 420, startSeconds: -4, speedDeviation: 0.12, orientationDeviation: 8, depthScale: 0.7, size: 1,
      alignToFlow: true, components: [drop.id], speedlines: [line.id], speedlineShare: 0.2, afterPhysics: [froth.id],
      outlines: 'each', bucketDepth: 20, seed: 3,
      physics: { enabled: true, gravity: 900, groundY: LAWN_Y - 6, bounce: 0.3, friction: 0.5, seconds: 0.9 } }),
  }, '(jet, speedlines, foam)');
}

// ---- The word CARTOON catching fire, each letter in its own style (fig. 9.8) ----
{
  const word = stillModel(core, 'word', 'CARTOON', wordCurves());
  const styles = ['traditional', 'cartoon', 'smokey', 'bluish', 'cartoon', 'smokey', 'traditional'];
  const letters = 'CARTOON';
  const components = styles.map((style, i) => [0, 1].map((v) => flameComponent(core, `flame-${i}-${v}`, `${letters[i]}: ${style} flame ${v + 1}`, style, v + i)));
  const phenomena = styles.map((style, i) => {
    const cx = WORD.left + i * WORD.advance + 56, top = WORD.base - WORD.height;
    // From the letter's upper half to above it: the flames lick up over its top. Young (age 0)
    // the fire is a low lick along the top, grown (age 100) it stands tall.
    const views = [0, 100].map((age) => {
      const h = 60 + 110 * age / 100, lean = (i % 2 ? -1 : 1) * 14 * age / 100;
      const c = along((u) => [cx + lean * u * u, top + 55 - h * u]);
      return { yaw: 0, pitch: 0, age, ...boundariesAbout(c, (u) => 50 * (1 - u) ** 0.7 + 5),
        acceleration: accelerationCurve(ACCELERATION_AT, 200, (s) => (style === 'smokey' ? -30 : 40) * s) };
    });
    return phenomenonModel(core, `fire-${i}`, `${letters[i]} on fire (${style})`, views);
  });
  const frames = 96;
  const ids = openProject('gas-cartoon', [word, ...components.flat(), ...phenomena], frames,
    [{ model: 'word' }, ...phenomena.map((p) => ({ model: p.id, z: -2 }))]);
  // Each letter catches fire a quarter second after the one before, its fire growing.
  ids.slice(1).forEach((id, i) => keys(core, id, 'channel:age', [[0, 0, 'hold'], [6 * i, 0, 'ease'], [6 * i + 30, 100, 'hold']]));
  writeWithGas('gas-cartoon', Object.fromEntries(phenomena.map((p, i) => [p.id, gasSpec(p.id, {
    rate: styles[i] === 'smokey' ? 12 : 16, speed: styles[i] === 'smokey' ? 80 : 100, startSeconds: 0.25 * i, speedDeviation: 0.3,
    orientationDeviation: 14, depthScale: 0.5, size: styles[i] === 'cartoon' ? 1.05 : 0.95, components: components[i].map((c) => c.id),
    outlines: 'common', bucketDepth: 30, seed: 100 + i })])), '(seven styles of fire)');
}
