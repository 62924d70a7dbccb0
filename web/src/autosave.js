// Autosave of the open project to IndexedDB (localStorage is too small for big drawings):
// written a moment after the last change, read back when the page opens.
const DB = 'inkbetween';
const STORE = 'autosave';
const KEY = 'current';
/// Where an autosave that could not be opened is kept (never written by autosave itself).
export const UNREADABLE_KEY = 'autosave-unreadable';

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

/// Moves the autosave that could not be opened out of autosave's way, in one transaction, so
/// the next edit cannot overwrite it: to UNREADABLE_KEY, or, when that already holds another
/// unreadable text, to a key of its own. Resolves to the key it is kept under.
export function setAsideUnreadable(record) {
  let keptAt = UNREADABLE_KEY;
  return run('readwrite', (s) => {
    const req = s.get(UNREADABLE_KEY);
    req.onsuccess = () => {
      const earlier = req.result;
      if (earlier && earlier.text !== record.text) keptAt = `${UNREADABLE_KEY}-${record.savedAt ?? Date.now()}`;
      if (!earlier || keptAt !== UNREADABLE_KEY) s.put(record, keptAt);
      s.delete(KEY);
    };
    return req;
  }).then(() => keptAt);
}

/// The record kept under `key` ({text, name, savedAt}), or null.
export function readKept(key) {
  return run('readonly', (s) => s.get(key)).then((v) => v ?? null);
}

export class Autosave {
  /// `snapshot()` returns {revision, text, name}; `delayMs` after the last change it is stored.
  constructor(snapshot, delayMs = 600) {
    this.snapshot = snapshot;
    this.delayMs = delayMs;
    this.savedRevision = -1;
    this.timer = 0;
    this.writing = Promise.resolve();
    this.suspended = false;
  }

  /// Stops all writes (when an unreadable autosave could not be set aside, it must not be
  /// overwritten).
  suspend() {
    this.suspended = true;
    clearTimeout(this.timer);
    this.timer = 0;
  }

  /// Called after every frame: schedules a write when the document changed.
  changed(revision) {
    if (this.suspended || revision === this.savedRevision || this.timer) return;
    this.timer = setTimeout(() => { this.timer = 0; this.flush(); }, this.delayMs);
  }

  /// Marks the current state as stored (after restoring it).
  markSaved(revision) { this.savedRevision = revision; }

  /// Writes now if anything changed; resolves when stored.
  flush() {
    clearTimeout(this.timer);
    this.timer = 0;
    this.writing = this.writing.then(() => {
      if (this.suspended) return;
      const { revision, text, name } = this.snapshot();
      if (revision === this.savedRevision) return;
      return run('readwrite', (s) => s.put({ text, name, savedAt: Date.now() }, KEY))
        .then(() => { this.savedRevision = revision; });
    }).catch((e) => console.warn('autosave failed', e));
    return this.writing;
  }

  get pending() { return this.timer !== 0; }
}
