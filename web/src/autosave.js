// Autosave of the open project to IndexedDB, durable at each committed edit: in the frame an
// edit is committed (pen-up, undo, any command), the core says which of the project's records
// changed (Studio::autosaveChanges) and they go out in one transaction; a write still under way
// gathers the next edits into the one after it. Read back when the page opens, the records are
// assembled by the core into a project text opened as any file is. Only the tab holding the
// autosave writes (autosave_owner.js).
import { PendingChanges } from './autosave_batch.js';
import { pageOwner } from './autosave_owner.js';
import { AutosaveStore, newEpoch, UNREADABLE_KEY } from './autosave_store.js';

export { UNREADABLE_KEY };
const store = new AutosaveStore();
const owner = typeof window === 'undefined' ? null : pageOwner();

/// Starts reading what is stored in IndexedDB, which needs no core: the page starts it as it
/// opens (start_early.js) and hands the promise to readAutosave once the core is there.
export function readStoredAutosave() { return store.read(); }

/// The last autosave as {text, name, savedAt, epoch?}: the project text the stored records
/// assemble into, or an earlier page's whole text; when the records cannot be assembled, text
/// holds them as one JSON object ({key: text}) and `error` says why. Null when none.
/// `reading`: a read of the store already under way (readStoredAutosave), else one is made.
export async function readAutosave(core, reading = store.read()) {
  const stored = await reading;
  if (!stored) return null;
  if (stored.legacy) return stored.legacy;
  const { epoch, name, savedAt, records } = stored;
  const r = core.assembleAutosave(records);
  if (r.ok) return { text: r.value, name, savedAt, epoch };
  const text = JSON.stringify(Object.fromEntries(records.map(({ key, text: t }) => [key, t])));
  return { text, name, savedAt, error: `its records do not make a project (${r.error})` };
}

/// Moves the autosave that could not be opened out of autosave's way (autosave_store.js).
export function setAsideUnreadable(record) {
  const { text, name, savedAt } = record;
  return store.setAsideUnreadable({ text, name, savedAt });
}

/// The record kept under `key` ({text, name, savedAt}), or null.
export function readKept(key) { return store.readKept(key); }

export class Autosave {
  /// `name()` is the project's name on the page; `report(state, error?)` tells the animator:
  /// 'failed' (a write failed), 'working' (a write succeeded after a failure), 'elsewhere',
  /// 'taken' or 'owner' (who writes the autosave).
  constructor(core, name, report = () => {}) {
    this.core = core;
    this.name = name;
    this.report = report;
    this.owner = owner;
    this.pendingChanges = new PendingChanges();
    this.revision = -1;
    this.asked = 0;      // the core's stamp changes have been taken up to (pending or written)
    this.saved = 0;      // the stamp the store holds (0: nothing of this page's; next write replaces all)
    this.epoch = null;
    this.savedName = undefined;
    this.writing = null;
    this.failing = false;
    this.suspended = false;
    this.started = false;  // nothing is taken before the stored project is restored
    this.waiters = [];
    this.figures = { commits: 0, transactions: 0, failures: 0, lastCommitMs: 0, lastChangesMs: 0, lastIssueMs: 0, maxCommitMs: 0 };
  }

  /// After the autosave was opened: what is stored is this project (`restore.epoch` from a
  /// restored record set; none after an earlier page's text or nothing: the first write then
  /// writes every record). From then on it follows the autosave lock (asked for when the page's
  /// modules loaded) and writes when the page is hidden or left.
  start(restore = {}) {
    this.started = true;
    this.revision = this.core.documentRevision();
    if (restore.epoch) {
      this.asked = this.saved = this.core.autosaveStamp();
      this.epoch = restore.epoch;
      this.savedName = this.name();
    }
    window.addEventListener('pagehide', () => this.flush());
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState === 'hidden') this.flush();
    });
    // The lock was asked for when the page's modules loaded; from here on its changes count.
    this.owner.onChange = (state) => this.#ownerChanged(state);
    if (this.owner.state !== 'waiting') this.#ownerChanged(this.owner.state);
  }

  /// Stops all writes (when an unreadable autosave could not be set aside, it must not be
  /// overwritten).
  suspend() { this.suspended = true; }

  /// Whether this tab writes the autosave.
  get writes() { return !this.suspended && this.owner.state === 'owner'; }

  /// Called after every frame: when the document changed, the records that changed go out now.
  changed(revision) {
    if (revision === this.revision) return;
    this.revision = revision;
    this.#take();
  }

  /// Takes anything not yet taken and resolves when everything taken is stored (or failed).
  flush() {
    this.revision = this.core.documentRevision();
    this.#take();
    if (!this.pending) return Promise.resolve();
    return new Promise((resolve) => this.waiters.push(resolve));
  }

  /// Whether changes wait for, or are in, a write.
  get pending() { return this.writing !== null || (this.writes && !this.pendingChanges.empty); }

  #take() {
    // While the lock is on its way, changes wait for it; without it (or suspended) none are taken.
    if (!this.started || this.suspended || (!this.writes && this.owner.state !== 'waiting')) return;
    const t0 = performance.now();
    const changes = this.core.autosaveChanges(this.asked);
    if (!changes.replaceAll && !changes.records.length && !changes.removed.length) return;
    const t1 = performance.now();
    this.asked = changes.stamp;
    this.pendingChanges.add(changes);
    if (this.writes && !this.writing) this.#write();
    const ms = performance.now() - t0;
    Object.assign(this.figures, { commits: this.figures.commits + 1, lastCommitMs: ms, lastChangesMs: t1 - t0,
      maxCommitMs: Math.max(this.figures.maxCommitMs, ms) });
  }

  #write() {
    const batch = this.pendingChanges.take();
    const epoch = batch.replaceAll ? newEpoch() : this.epoch;
    const name = this.name();
    const newName = batch.replaceAll || name !== this.savedName ? name : undefined;
    this.figures.transactions++;
    const t0 = performance.now();
    const stored = store.write(batch, epoch, newName);
    this.figures.lastIssueMs = performance.now() - t0;
    this.writing = stored.then(() => {
      this.saved = batch.stamp;
      this.epoch = epoch;
      if (newName !== undefined) this.savedName = newName;
      if (this.failing) { this.failing = false; this.report('working'); }
    }, (e) => {
      // Nothing of the batch is stored: the next edit asks again from what is.
      console.warn('autosave failed', e);
      this.figures.failures++;
      this.asked = this.saved;
      this.pendingChanges.clear();
      if (!this.failing) { this.failing = true; this.report('failed', e); }
    }).then(() => {
      this.writing = null;
      if (this.writes && !this.pendingChanges.empty) this.#write();
      else this.#wake();
    });
  }

  #wake() {
    const waiters = this.waiters;
    this.waiters = [];
    for (const resolve of waiters) resolve();
  }

  #ownerChanged(state) {
    if (state === 'owner') {
      // Held from the start (a reload) the records stored are this tab's; else they are another's.
      if (this.tookOver) { this.asked = this.saved = 0; this.pendingChanges.clear(); }
      this.revision = -1;
      this.changed(this.core.documentRevision());
    } else {
      this.pendingChanges.clear();
      this.#wake();
    }
    this.report(state);
  }

  /// Makes this tab the one that writes the autosave: every record of its project replaces what
  /// the other tab stored, and the other tab stops writing.
  takeOver() {
    this.tookOver = true;
    return this.owner.takeOver();
  }
}
