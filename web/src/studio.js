// The running studio: the core, the frame loop, the open project's name, autosave and the
// status line. Panels, shortcuts and window.inkbetween all act through it.
import { Autosave } from './autosave.js';

export class Studio {
  constructor(core, canvas, status) {
    this.core = core;
    this.canvas = canvas;
    this.status = status;
    this.name = 'untitled';
    this.opened = 0;  // counts New and Open: panels caching per project look again when it moves
    this.router = null;  // set by main.js once input is attached
    this.listeners = new Set();
    this.beforeFrame = new Set();  // run before each frame (playback advances the frame here)
    this.onRefusedDrawing = () => {};
    this.framePending = false;
    this.autosave = new Autosave(() => ({
      revision: this.core.documentRevision(), text: this.core.saveProject(), name: this.name,
    }));
    this.requestFrame = this.requestFrame.bind(this);
  }

  /// Asks for one frame at the next animation frame (many requests, one frame).
  requestFrame() {
    if (this.framePending) return;
    this.framePending = true;
    requestAnimationFrame(() => this.renderNow());
  }

  /// Hands the queued pointer records to the core (one call) and draws a frame.
  renderNow() {
    this.framePending = false;
    for (const f of this.beforeFrame) f();
    if (this.router) {
      const batch = this.router.take();
      // Viewing an in-between or the camera's picture: there is no drawing to draw into (the
      // Pose tool poses bones on the camera's picture, though).
      const posing = this.core.cameraView() && this.core.getTool() === 'pose';
      if (batch.count > 0 && !this.core.canDraw() && !posing) this.onRefusedDrawing();
      else this.core.pointer(batch.data, batch.count);
    }
    this.core.frame();
    this.autosave.changed(this.core.documentRevision());
    for (const f of this.listeners) f();
    return this.core.stats();
  }

  /// `f` runs after every frame (panels refresh undo state, stats...).
  onFrame(f) { this.listeners.add(f); }

  getProject() { return JSON.parse(this.core.saveProject()); }

  /// Opens a project from text or an object; on failure the open project is untouched and the
  /// reason is shown. Returns {ok:true} or {ok:false, error}.
  open(textOrObject, fileName) {
    let text = textOrObject;
    if (typeof text !== 'string') {
      try { text = JSON.stringify(textOrObject); } catch (e) { text = null; }
      if (typeof text !== 'string') return this.#refuse(fileName, 'not a JSON value');
    }
    const r = this.core.loadProject(text);
    if (!r.ok) return this.#refuse(fileName, r.error);
    this.opened++;
    this.name = projectName(fileName, this.#nameInFile());
    this.status.info(`Opened ${this.name}`);
    this.showOpened();
    this.requestFrame();
    return { ok: true };
  }

  /// After opening: an animation without a sketch (the house, the head) starts on the camera's
  /// picture at frame 0 instead of on an empty sheet.
  showOpened() {
    const hasScene = this.core.sceneInfo().instances.length > 0;
    if (hasScene && this.getProject().strokes.length === 0) this.core.setCameraView(true);
  }

  newProject() {
    this.core.newProject();
    this.opened++;
    this.name = 'untitled';
    this.requestFrame();
  }

  #nameInFile() {
    try { return this.getProject().name; } catch { return undefined; }
  }

  #refuse(fileName, error) {
    const what = fileName ? `“${fileName}”` : 'The file';
    this.status.error(`${what} could not be opened: ${error}. Your drawing is unchanged.`);
    return { ok: false, error };
  }
}

/// The project's name from its file name ("walk.inkbetween.json" -> "walk"), else from the file.
export function projectName(fileName, nameInFile) {
  if (fileName) {
    const base = String(fileName).split(/[\\/]/).pop().replace(/(\.inkbetween)?\.json$/i, '');
    if (base) return base;
  }
  return typeof nameInFile === 'string' && nameInFile ? nameInFile : 'untitled';
}
