// The running studio: the core, the frame loop, the panels' state, the open project's name,
// autosave and the status line. Panels, shortcuts and window.inkbetween all act through it.
import { Autosave } from './autosave.js';
import { AutosaveNotice } from './autosave_notice.js';
import { InkLatency } from './ink_latency.js';
import { StudioState } from './studio_state.js';

export class Studio {
  constructor(core, canvas, status) {
    this.core = core;
    this.canvas = canvas;
    this.status = status;
    this.state = new StudioState();
    this.name = 'untitled';
    this.opened = 0;  // counts New and Open: panels caching per project look again when it moves
    this.router = null;  // set by main.js once input is attached
    this.listeners = new Set();
    this.onRefusedDrawing = () => {};
    this.inkLatency = new InkLatency();
    // Held until the page draws its first frame itself (main.js, once the autosave is
    // restored): a frame asked for before then would draw the empty paper first.
    this.framePending = true;
    const notice = new AutosaveNotice(document.querySelector('[data-testid="autosave-state"]'), status);
    this.autosave = new Autosave(core, () => this.name, (state, e) => notice.show(state, e));
    notice.bind(this.autosave);
    // Input the page has not handed over yet (a pen-up just before the page is left) is
    // committed first, so the autosave's own pagehide write holds it.
    window.addEventListener('pagehide', () => this.#takeInput());
    this.requestFrame = this.requestFrame.bind(this);
  }

  /// Asks for one frame at the next animation frame (many requests, one frame).
  requestFrame() {
    if (this.framePending) return;
    this.framePending = true;
    requestAnimationFrame(() => this.renderNow());
  }

  /// Advances playback, hands the queued pointer records to the core (one call), draws a frame
  /// and refreshes the panels whose part of the state changed.
  renderNow() {
    const startedAt = performance.now();
    this.framePending = false;
    if (this.core.tick(startedAt)) this.requestFrame();
    const batch = this.#takeInput();
    if (batch) this.inkLatency.taken(batch, startedAt);
    this.core.frame();
    this.autosave.changed(this.core.documentRevision());
    const t0 = performance.now();
    const changed = this.state.update(this.core);
    for (const f of this.listeners) f(this.state, changed);
    this.panelsMs = performance.now() - t0;
    const stats = this.stats();
    this.inkLatency.drawn(performance.now(), stats.coreFrameMs + stats.panelsMs);
    return stats;
  }

  /// Hands the queued pointer records to the core (one call); the batch handed over.
  #takeInput() {
    if (!this.router) return null;
    const batch = this.router.take();
    // The core refuses input where the paper shows no drawing, and says why.
    const r = this.core.pointer(batch.data, batch.count);
    if (!r.ok) this.onRefusedDrawing(r.error);
    return batch;
  }

  /// The core's figures of the last frame, and the page's time bringing its panels up to date
  /// (the snapshot's changed parts to JS, each panel's refresh), ms.
  stats() { return { ...this.core.stats(), panelsMs: this.panelsMs ?? 0 }; }

  /// `f(state, changedParts)` runs after every frame.
  onFrame(f) { this.listeners.add(f); }

  /// A refusal's reason in the status line (capitalised); whether the call was done.
  report(result, prefix = '') {
    if (result.ok) return true;
    const text = `${prefix}${result.error}`;
    this.status.error(text.charAt(0).toUpperCase() + text.slice(1));
    return false;
  }

  /// The project as the core writes it (one stroke per line): what Save writes, as it is.
  projectText() { return this.core.saveProject(); }
  getProject() { return JSON.parse(this.projectText()); }

  /// Whether the open project may be replaced by `what` ("Open “shot.json”"): yes when it holds
  /// no work (judged by the whole project: strokes, models, scene, keys, groups, tips, paper), else
  /// the animator is asked, since New and Open cannot be undone.
  mayReplace(what) {
    return this.core.projectIsBlank() ||
      window.confirm(`${what}? Everything in the open project (its drawing, models and animation) will be replaced, and this cannot be undone. Save it first if you want to keep it.`);
  }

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
    this.requestFrame();
    return { ok: true };
  }

  newProject() {
    this.core.newProject();
    this.opened++;
    this.name = 'untitled';
    this.requestFrame();
  }

  #nameInFile() { return this.core.projectName() || undefined; }

  #refuse(fileName, error) {
    const what = fileName ? `“${fileName}”` : 'The file';
    this.status.error(`${what} could not be opened: ${error}. Your drawing is unchanged.`);
    return { ok: false, error };
  }
}

/// The project's name from its file name ("walk.inkbetween.json" -> "walk"), else from the file.
export function projectName(fileName, nameInFile) {
  if (fileName) {
    const base = String(fileName).split(/[\\/]/).pop().replace(/(\.inkbetween)?\.json(\.gz)?$/i, '');
    if (base) return base;
  }
  return typeof nameInFile === 'string' && nameInFile ? nameInFile : 'untitled';
}
