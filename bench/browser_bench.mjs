// The page's own cost per frame, in the real browser (headless Chromium, software GL), in a
// 10,000-stroke document with a model of 200 curves selected: what a frame spends outside the
// core (the snapshot's changed parts crossing to JS, the panels redrawing from them) while
// nothing changes, while the pen draws in the extreme, and while the animation plays. Budget
// (issue 11): snapshot and panel refresh < 0.2 ms per frame. Scenarios: nothing changed, a
// slider dragged, an edit every frame that changes nothing a panel shows (a drag's preview),
// playback. Run by `scripts/bench browser`;
// figures as JSON lines like the other kernels (no native counterpart).
import { Phase, RecordQueue } from '../web/src/records.js';
import { loadCore } from '../web/test/support/load_core.mjs';
import { startStudio } from '../web/e2e/support/studio_page.mjs';

/// The document, made with the wasm module in node: 10,000 short pen strokes on the sketch
/// layer and a model drawn from 200 more, with an instance keyed to turn.
async function bigProject() {
  const core = await loadCore();
  core.resize(1600, 1000, 1);
  const stroke = (x, y) => {
    const q = new RecordQueue();
    for (let i = 0; i <= 12; i++) q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, x + 4 * i, y + 2 * Math.sin(i), 0.5, 0, 0, 4 * i);
    q.push(Phase.Up, 1, 0, x + 48, y, 0.5, 0, 0, 52);
    const { data, count } = q.take();
    core.pointer(data, count);
  };
  for (let i = 0; i < 200; i++) stroke(20 + (i % 20) * 60, 20 + Math.floor(i / 20) * 30);
  core.selectAll();
  const model = core.createModel('figure', true).value;
  core.setChannel('yaw', 90);
  core.createExtreme();
  core.selectModel('');
  for (let i = 0; i < 10000; i++) stroke((i % 100) * 60, 400 + Math.floor(i / 100) * 30);
  const inst = core.addInstance(model).value;
  core.setKey(inst, 'yaw', 0, 0, 'linear', 0, 0, 0);
  core.setKey(inst, 'yaw', 47, 90, 'linear', 0, 0, 0);
  const text = core.saveProject();
  core.dispose();
  return { text, model };
}

const { text, model } = await bigProject();
const run = await startStudio({ width: 1400, height: 900 });
const { studio } = run;
const figures = [];
const figure = (name, value, note) => {
  figures.push({ kernel: 'browser', name, value: +value.toFixed(4), unit: 'ms', note });
  console.log(JSON.stringify(figures.at(-1)));
};

await studio.call((ib, t) => ib.loadProject(t), text);
await studio.call((ib, m) => ib.selectModel(m), model);

/// 240 frames rendered in the page by `step` (a window.inkbetween call, which draws its frame):
/// the mean of the panels' refresh (stats().panelsMs: the snapshot's changed parts to JS and
/// each panel redrawing from them), of the core's work (coreFrameMs) and of the whole call
/// (also the GL calls). The page's clock is coarse (0.1 ms steps): means over many frames.
async function frames(step) {
  return studio.call(`async (ib) => {
    let panels = 0, core = 0;
    const n = 240, t0 = performance.now();
    for (let i = 0; i < n; i++) {
      (${step})(ib, i);
      const s = ib.stats();
      panels += s.panelsMs;
      core += s.coreFrameMs;
    }
    return { panels: panels / n, core: core / n, all: (performance.now() - t0) / n };
  }`);
}
const report = (name, f, note) => {
  figure(`${name}.panels`, f.panels, `${note}: snapshot parts to JS and panel refresh, mean of 240 frames`);
  figure(`${name}.core`, f.core, `${note}: the core's work, mean`);
  figure(`${name}.all`, f.all, `${note}: the whole frame (with GL), mean`);
};

report('browser.idle', await frames('(ib) => ib.renderNow()'), 'frames with nothing changed, model selected');
report('browser.slider', await frames('(ib, i) => ib.setChannel(\'yaw\', i % 90)'),
  'a channel slider moved every frame (selection part: the Pose panel moves its slider in place)');
report('browser.edit', await frames('(ib, i) => { if (i === 0) ib.selectAll(); ib.transformSelection({ dx: 1 }); }'),
  'the extreme\'s 200 curves moved every frame, an undoable edit each (the document part built and kept: equal)');
report('browser.playback', await frames('(ib, i) => { ib.setCameraView(true); ib.goToFrame(i % 48); }'),
  'a frame stepped every frame in the camera view (playhead and frame parts: the timeline panel)');
await run.close();
