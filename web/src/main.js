// Starts the studio: loads the core, restores the autosaved project, wires input, panels,
// files, shortcuts and window.inkbetween.
import { makeAutomation, completeAutomation } from './automation.js';
import { readAutosave } from './autosave.js';
import { bindShortcuts, makeCommands } from './commands.js';
import { loadCoreInBrowser } from './core.js';
import { attachInput } from './input.js';
import { Panels } from './panels.js';
import { EXAMPLES, ProjectFiles } from './project_files.js';
import { shortcutsHelp } from './shortcuts_help.js';
import { commandForKey } from './shortcuts.js';
import { StatusLine } from './status.js';
import { Studio } from './studio.js';
import { trackCanvasSize, ViewController } from './view.js';

const canvas = document.getElementById('paper');
const byId = (id) => document.querySelector(`[data-testid="${id}"]`);
let started;
const ready = new Promise((resolve, reject) => { started = { resolve, reject }; });
window.inkbetween = makeAutomation({ ready, canvas });

async function start() {
  const status = new StatusLine(byId('status'));
  const core = await loadCoreInBrowser('build/');
  const studio = new Studio(core, canvas, status);
  trackCanvasSize(canvas, core, studio.requestFrame);
  if (!core.init('#paper')) throw new Error('WebGL2 is not available in this browser');

  const view = new ViewController(core, studio.requestFrame);
  studio.router = attachInput(canvas, view, studio.requestFrame);
  const panels = new Panels(studio);
  const files = new ProjectFiles(studio, byId('file-input'));
  files.examples = EXAMPLES;
  const commands = makeCommands(studio, view, files, panels);
  panels.bind(commands, EXAMPLES.map((ex) => ({ title: ex.title, open: () => files.openExample(ex.url) })));
  bindShortcuts(commands, commandForKey);
  files.acceptDrops(document.body, document.body);

  const saved = await readAutosave().catch(() => null);
  if (saved?.text) {
    const r = core.loadProject(saved.text);
    if (r.ok) studio.name = saved.name || 'untitled';
    else status.error(`The autosaved drawing could not be restored: ${r.error}`);
  }
  studio.autosave.markSaved(core.documentRevision());
  window.addEventListener('pagehide', () => studio.autosave.flush());
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'hidden') studio.autosave.flush();
  });

  completeAutomation(window.inkbetween, { studio, panels, view, commands, files });
  studio.renderNow();
  document.body.classList.add('ready');
  status.info(saved?.text ? 'Restored your last drawing.' : shortcutsHelp);
}

start().then(() => started.resolve(window.inkbetween), (e) => {
  console.error(e);
  const status = byId('status');
  status.textContent = `Inkbetween could not start: ${e.message}`;
  status.dataset.kind = 'error';
  started.reject(e);
});
