// Autosave of the open project to IndexedDB (localStorage is too small for big drawings):
// written a moment after the last change, read back when the page opens.
const DB = 'inkbetween';
const STORE = 'autosave';
const KEY = 'current';

function openDb() {
  return new Promise((resolve, reject) => {
    const req = indexedDB.open(DB, 1);
    req.onupgradeneeded = () => req.result.createObjectStore(STORE);
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error);
  });
}

function run(mode, action) {
  return openDb().then((db) => new Promise((resolve, reject) => {
    const tx = db.transaction(STORE, mode);
    const req = action(tx.objectStore(STORE));
    tx.oncomplete = () => { db.close(); resolve(req.result); };
    tx.onerror = () => { db.close(); reject(tx.error); };
  }));
}

/// The last autosaved {text, name, savedAt}, or null.
export function readAutosave() {
  return run('readonly', (s) => s.get(KEY)).then((v) => v ?? null);
}

export class Autosave {
  /// `snapshot()` returns {revision, text, name}; `delayMs` after the last change it is stored.
  constructor(snapshot, delayMs = 600) {
    this.snapshot = snapshot;
    this.delayMs = delayMs;
    this.savedRevision = -1;
    this.timer = 0;
    this.writing = Promise.resolve();
  }

  /// Called after every frame: schedules a write when the document changed.
  changed(revision) {
    if (revision === this.savedRevision || this.timer) return;
    this.timer = setTimeout(() => { this.timer = 0; this.flush(); }, this.delayMs);
  }

  /// Marks the current state as stored (after restoring it).
  markSaved(revision) { this.savedRevision = revision; }

  /// Writes now if anything changed; resolves when stored.
  flush() {
    clearTimeout(this.timer);
    this.timer = 0;
    this.writing = this.writing.then(() => {
      const { revision, text, name } = this.snapshot();
      if (revision === this.savedRevision) return;
      return run('readwrite', (s) => s.put({ text, name, savedAt: Date.now() }, KEY))
        .then(() => { this.savedRevision = revision; });
    }).catch((e) => console.warn('autosave failed', e));
    return this.writing;
  }

  get pending() { return this.timer !== 0; }
}
