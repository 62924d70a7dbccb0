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
const run = await startStudio({ width: +(process.env.W ?? 1400), height: +(process.env.H ?? 900) });
const { studio } = run;
const figures = [];
const figure = (name, value, note) => {
  figures.push({ kernel: 'browser', name, value: +value.toFixed(4), unit: 'ms', note });
  console.log(JSON.stringify(figures.at(-1)));
};

await studio.call((ib, t) => ib.loadProject(t), text);
await studio.call((ib, m) => ib.selectModel(m), model);

/// 240 frames rendered in the page by `step` (a window.inkbetween call, which draws its frame),
/// one per animation frame as the page draws them for an animator, so that the software GL of
/// the previous frame is not still competing for the 2 cores (steps run back to back piled up
/// GL work and tripled the figures): the mean of the panels' refresh (stats().panelsMs: the
/// snapshot's changed parts to JS and each panel redrawing from them), of the core's work
/// (coreFrameMs) and of the step (also the GL calls): means over 240 frames, the median of three
/// runs. The page is cross-origin isolated (scripts/serve.mjs), so its clock steps in 5 us; without
/// that it steps in 0.1 ms, and a step timed just after an animation frame read one tick high.
async function frames(step) {
  const runs = [];
  for (let r = 0; r < 3; r++) {
    runs.push(await studio.call(`async (ib) => {
      let panels = 0, core = 0, all = 0;
      const n = 240;
      for (let i = 0; i < n; i++) {
        await new Promise(requestAnimationFrame);
        const t0 = performance.now();
        (${step})(ib, i);
        all += performance.now() - t0;
        const s = ib.stats();
        panels += s.panelsMs;
        core += s.coreFrameMs;
      }
      return { panels: panels / n, core: core / n, all: all / n };
    }`));
  }
  const median = (k) => runs.map((f) => f[k]).sort((a, b) => a - b)[1];
  return { panels: median('panels'), core: median('core'), all: median('all') };
}
const report = (name, f, note) => {
  figure(`${name}.panels`, f.panels, `${note}: snapshot parts to JS and panel refresh, mean of 240 frames (median of 3 runs)`);
  figure(`${name}.core`, f.core, `${note}: the core's work, mean`);
  figure(`${name}.all`, f.all, `${note}: the whole step (with GL calls), mean`);
};

report('browser.idle', await frames('(ib) => ib.renderNow()'), 'frames with nothing changed, model selected');
report('browser.slider', await frames(`(ib, i) => {
  const slider = document.querySelector('[data-testid="channel-slider-yaw"]');
  slider.value = i % 90;
  slider.dispatchEvent(new Event('input'));
  ib.renderNow();
}`), 'the Pose panel\'s yaw slider dragged, a step every frame (selection part: the panel writes only the value that moved)');
report('browser.slider_script', await frames('(ib, i) => ib.setChannel(\'yaw\', i % 90)'),
  'a channel set from a script every frame (window.inkbetween.setChannel: the panel moves the slider too)');
// The edit moves the curves of an extreme: the in-between the slider left on the paper has none.
const editable = await studio.call((ib) => {
  if (!ib.editExtreme(ib.modelInfo().extremes[0].id)) throw new Error('no extreme to edit');
  const n = ib.selectAll();
  if (!(n > 0)) throw new Error('nothing selected to edit');
  const before = ib.revision();
  ib.transformSelection({ dx: 1 });
  if (ib.revision() === before) throw new Error('the edit was refused');
  return n;
});
report('browser.edit', await frames('(ib) => ib.transformSelection({ dx: 1 })'),
  `the first extreme's ${editable} curves moved every frame, an undoable edit each (the document's pieces built and kept: equal)`);
report('browser.playback', await frames('(ib, i) => { ib.setCameraView(true); ib.goToFrame(i % 48); }'),
  'a frame stepped every frame in the camera view (playhead and frame parts: the timeline panel)');
await run.close();
