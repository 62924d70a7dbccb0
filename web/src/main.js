// Starts the studio: loads the core, restores the autosaved project, wires input, panels,
// files, shortcuts and window.inkbetween.
import { makeAutomation, completeAutomation } from './automation.js';
import { readAutosave, readKept, setAsideUnreadable } from './autosave.js';
import { bindShortcuts, makeCommands } from './commands.js';
import { loadCoreInBrowser } from './core.js';
import { Animator } from './animator.js';
import { BrushPanel } from './brush_panel.js';
import { DeformPanel } from './deform_panel.js';
import { Eyedropper } from './eyedropper.js';
import { GroupsPanel } from './groups_panel.js';
import { TipPicker } from './brush_tips.js';
import { attachInput } from './input.js';
import { ModelPanel } from './model_panel.js';
import { EmotionGroupsPanel } from './emotion_groups_panel.js';
import { emotionGroupAutomation } from './emotion_group_automation.js';
import { BonePosePanel } from './bone_pose_panel.js';
import { SkeletonPanel } from './skeleton_panel.js';
import { skeletonAutomation } from './skeleton_automation.js';
import { PaperNote } from './paper_note.js';
import { PenModeSwitch, readPenMode } from './pen_mode.js';
import { RecentColours } from './recent_colours.js';
import { SortingPanel } from './sorting_panel.js';
import { TimelinePanel } from './timeline_panel.js';
import { TreePanel } from './tree_panel.js';
import { GasPanel } from './gas_panel.js';
import { gasAutomation } from './gas_automation.js';
import { ApproxPanel } from './approx_panel.js';
import { approxAutomation } from './approx_automation.js';
import { FacesGeneratePanel } from './faces_generate_panel.js';
import { treeAutomation } from './tree_automation.js';
import { MotionPathButtons } from './motion_path_buttons.js';
import { ExtremeTilesToggle } from './extreme_tiles_toggle.js';
import { Panels } from './panels.js';
import { SlidersPanel } from './sliders_panel.js';
import { EXAMPLES, ProjectFiles } from './project_files.js';
import { ExportDialog } from './export/export_dialog.js';
import { goOffline } from './offline.js';
import { shortcutsHelp } from './shortcuts_help.js';
import { commandForKey } from './shortcuts.js';
import { ShortcutsSheet } from './shortcuts_sheet.js';
import { early } from './start_early.js';
import { markStartup, measureReady } from './startup_marks.js';
import { StatusLine } from './status.js';
import { bindChrome, bindLayout } from './studio_layout.js';
import { Studio } from './studio.js';
import { PlaceKeeper, readPlace, returnTo } from './studio_place.js';
import { trackCanvasSize, ViewController } from './view.js';

const canvas = document.getElementById('paper');
const byId = (id) => document.querySelector(`[data-testid="${id}"]`);
let started;
const ready = new Promise((resolve, reject) => { started = { resolve, reject }; });
window.inkbetween = makeAutomation({ ready, canvas });
const { layout, theme } = bindChrome();

async function start() {
  markStartup('modules');
  const status = new StatusLine(byId('status'));
  const core = await loadCoreInBrowser('build/', early.compiled);
  markStartup('core');
  // The autosave is read (since the page opened) before the paper gets its GL context: from
  // then to the first frame nothing waits, so the browser never shows the empty canvas first
  // (with software GL that commit alone took 0.1-0.3 s).
  const saved = await readAutosave(core, early.autosave).catch(() => null);
  markStartup('autosave-read');
  const studio = new Studio(core, canvas, status);
  trackCanvasSize(canvas, core, studio.requestFrame);
  if (!core.init('#paper')) throw new Error('WebGL2 is not available in this browser');
  markStartup('gl');

  const view = new ViewController(core, studio.requestFrame);
  studio.router = attachInput(canvas, view, studio.requestFrame, readPenMode());
  const penMode = new PenModeSwitch(studio.router, byId('pen-mode'), status);
  penMode.bind();
  const panels = new Panels(studio);
  const sections = bindLayout(studio, panels, { layout });
  const files = new ProjectFiles(studio, byId('file-input'));
  files.examples = EXAMPLES;
  const commands = makeCommands(studio, view, files, panels);
  panels.bind(commands, EXAMPLES.map((ex) => ({ title: ex.title, open: () => files.openExample(ex.url) })));
  const brushPanel = new BrushPanel(studio, panels);
  brushPanel.bind();
  const recents = new RecentColours(byId('recent-colours'), panels);
  recents.bind(studio.router, core);
  const eyedropper = new Eyedropper(studio, canvas, panels, recents, byId('eyedropper'));
  eyedropper.bind();
  const tips = new TipPicker(studio);
  tips.bind();
  const groups = new GroupsPanel(studio, panels);
  const deform = new DeformPanel(studio, panels);
  groups.bind();
  deform.bind();
  const animator = new Animator(studio);
  const sliders = new SlidersPanel(studio);
  const models = new ModelPanel(studio, () => studio.requestFrame());
  const sorting = new SortingPanel(studio);
  const timeline = new TimelinePanel(studio, animator);
  sliders.leaveCameraView = () => animator.pause();  // the core leaves the camera view itself
  models.bind();
  const emotionGroups = new EmotionGroupsPanel(studio, () => studio.requestFrame());
  emotionGroups.bind();
  sliders.bind();
  timeline.bind();
  const motionPaths = new MotionPathButtons(studio, animator);
  motionPaths.bind();
  const skeleton = new SkeletonPanel(studio, animator);
  const bonePose = new BonePosePanel(studio, animator);
  bonePose.onExtremeCreated = () => animator.pause();
  skeleton.bind();
  bonePose.bind();
  const trees = new TreePanel(studio, animator);
  trees.bind();
  const gas = new GasPanel(studio, animator);
  gas.bind();
  const approx = new ApproxPanel(studio);
  approx.bind();
  const facesGenerate = new FacesGeneratePanel(studio);
  facesGenerate.bind();
  const extremeTiles = new ExtremeTilesToggle(studio);
  extremeTiles.bind();
  // Every panel refreshes from the state's parts that changed (studio_state.js).
  const paperNote = new PaperNote(status);
  for (const panel of [brushPanel, recents, tips, groups, deform, models, emotionGroups, sliders, sorting, timeline, skeleton, bonePose, trees, gas, approx, facesGenerate, extremeTiles, paperNote]) {
    studio.onFrame((state, changed) => panel.refresh(state, changed));
  }
  let hinted = -Infinity;  // the first refusal always says why, however soon after the page opened
  // The core says why the pen can do nothing here; once every few seconds is enough.
  studio.onRefusedDrawing = (why) => {
    if (performance.now() - hinted < 3000) return;
    hinted = performance.now();
    status.info(`${why.charAt(0).toUpperCase()}${why.slice(1)}.`);
  };
  // The Pose tool poses the timeline's instance on the camera's picture: choosing it goes there.
  panels.onToolChosen = (name) => {
    eyedropper.cancel({ quiet: true });
    if (name === 'path') motionPaths.chosen();
    if (name !== 'pose') return;
    const inst = animator.currentInstance();
    const info = inst && core.modelInfo(inst.modelId);
    if (!(info?.skeleton.bones.length || info?.groups.length)) {
      status.info('The Pose tool poses an instance’s bones or groups: give a model bones (Bone tool, B) or groups (Group tool, G), then add an instance of it (+ Instance).');
    } else {
      if (!core.cameraView()) animator.goToFrame(animator.frame);
      status.info(info.skeleton.bones.length
        ? 'Pose: drag a bone’s tail; with an IK chain over 1 the chain reaches for the pointer. Each drag keys this frame.'
        : 'Pose: drag a point of a group; its chain (IK chain in Hierarchy) follows the pen within its joint limits. Each drag keys this frame.');
    }
  };
  const exporter = new ExportDialog(studio, byId('export-dialog'));
  exporter.bind();
  Object.assign(commands, {
    'file.export': () => exporter.open(),
    'anim.play': () => animator.toggle(), 'anim.prevFrame': () => animator.step(-1),
    'anim.nextFrame': () => animator.step(1),
    'tool.bone': () => panels.setTool('bone'), 'tool.pose': () => panels.setTool('pose'),
    'tool.path': () => panels.setTool('path'),
    // Escape also lets go of the Group tool's picked points; first it closes an open panel
    // drawer, then puts an armed eyedropper down.
    'selection.clear': () => { if (layout.closeDrawer() || eyedropper.cancel()) return; core.clearSelection(); core.clearPointPick(); studio.requestFrame(); },
    'brush.smaller': () => brushPanel.stepSize(-1), 'brush.larger': () => brushPanel.stepSize(1),
    'brush.fainter': () => brushPanel.stepOpacity(-1), 'brush.stronger': () => brushPanel.stepOpacity(1),
    'brush.eyedropper': () => (eyedropper.armed ? eyedropper.cancel() : eyedropper.arm()),
    'view.timeline': () => layout.toggleTimeline(),
  });
  const sheet = new ShortcutsSheet(byId('shortcuts-sheet'));
  sheet.bind(byId('shortcuts-button'));
  commands['help.shortcuts'] = () => sheet.toggle();
  bindShortcuts(commands, commandForKey);
  files.acceptDrops(document.body, document.body);

  markStartup('panels');
  const restore = await restoreAutosave(saved, core, studio);
  studio.autosave.start(restore);
  // A reload comes back to the model, pose and frame this tab was at (studio_place.js).
  if (restore.restored) returnTo(readPlace(), core);
  new PlaceKeeper().bind(studio);
  markStartup('autosave');

  completeAutomation(window.inkbetween, { studio, panels, view, commands, files, animator, sliders, models, timeline, tips, groups, deform, exporter,
    penMode, eyedropper, recents, layout, sections, theme });
  Object.assign(window.inkbetween, skeletonAutomation(studio, skeleton, bonePose));
  Object.assign(window.inkbetween, treeAutomation(studio, trees, models));
  Object.assign(window.inkbetween, gasAutomation(studio, gas));
  Object.assign(window.inkbetween, approxAutomation(studio, approx));
  Object.assign(window.inkbetween, { generateExpressions: (method, modelId) => { const r = facesGenerate.generate(method, modelId); studio.renderNow(); return r; } });
  Object.assign(window.inkbetween, emotionGroupAutomation(studio, emotionGroups));
  Object.assign(window.inkbetween, {
    setExtremeTiles: (on) => { const r = extremeTiles.set(Boolean(on)); studio.renderNow(); return r.ok; },
    extremeTilesOn: () => core.extremeTilesOn(),
    extremeTileInfo: () => core.extremeTileInfo(),
  });
  // After the first frame, not before it: caching for offline use never delays start-up.
  const offline = new Promise((resolve) => setTimeout(() => goOffline(EXAMPLES.map((e) => e.url)).then(resolve), 0));
  window.inkbetween.offlineReady = () => offline;
  studio.renderNow();
  markStartup('first-frame');
  document.body.classList.add('ready');
  if (restore.failed) showUnreadable(status, restore);
  else status.info(restore.restored ? 'Restored your last drawing.' : shortcutsHelp);
}

/// Opens the autosaved project (`saved`, as readAutosave read it). One that cannot be opened is
/// set aside before anything can autosave over it (or, if that fails, autosave is suspended) and
/// the studio starts empty. Waits for nothing unless it has to set one aside.
async function restoreAutosave(saved, core, studio) {
  if (!saved?.text) return {};
  const r = saved.error ? { ok: false, error: saved.error } : core.loadProject(saved.text);
  if (r.ok) {
    studio.name = saved.name || 'untitled';
    return { restored: true, epoch: saved.epoch };
  }
  studio.newProject();
  const keptAt = await setAsideUnreadable(saved).catch((e) => { console.warn('could not set the autosave aside', e); return null; });
  if (!keptAt) studio.autosave.suspend();
  return { failed: true, error: r.error, keptAt, saved };
}

/// The reason in the status line, after a button that downloads the text as it is stored (first,
/// so a long reason cut off by the line's width cannot hide it).
function showUnreadable(status, { error, keptAt, saved }) {
  const kept = keptAt ? 'It is kept unchanged in this browser; this is a new, empty drawing.'
    : 'Autosave is off for this session so it stays unchanged.';
  status.error(` The autosaved drawing could not be opened: ${error}. ${kept}`);
  const button = Object.assign(document.createElement('button'), { type: 'button', textContent: 'Download the unreadable autosave' });
  button.dataset.testid = 'autosave-download-unreadable';
  button.addEventListener('click', async (e) => {
    e.stopPropagation();
    const record = (keptAt && await readKept(keptAt).catch(() => null)) || saved;
    const url = URL.createObjectURL(new Blob([record.text], { type: 'application/json' }));
    const base = (record.name || 'untitled').replace(/[\\/:*?"<>|]/g, '_');
    const a = Object.assign(document.createElement('a'), { href: url, download: `${base}.unreadable-autosave.json` });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  });
  status.el.prepend(button);
}

start().then(() => { measureReady(); started.resolve(window.inkbetween); }, (e) => {
  console.error(e);
  const status = byId('status');
  status.textContent = `Inkbetween could not start: ${e.message}`;
  status.dataset.kind = 'error';
  started.reject(e);
});
