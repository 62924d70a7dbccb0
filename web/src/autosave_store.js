// Where the autosave lives: the IndexedDB store "autosave" of the database "inkbetween". The
// project is kept as records (core/io/project_records.hpp), one entry each, under the key
// `record:<epoch>:<record key>`; "records-owner" names the epoch the records belong to. A new
// epoch starts whenever every record is written again (after New, Open, a take-over from another
// tab), in the transaction that deletes the older records, so a write of a tab that lost the
// autosave lands in an epoch nobody reads and cannot mix into the records of the one that took
// it. "current" is the whole text an earlier version of the page kept.
const DB = 'inkbetween';
const STORE = 'autosave';
const LEGACY_KEY = 'current';
const OWNER_KEY = 'records-owner';
const PREFIX = 'record:';
const NAME_RECORD = 'page:name';  // the project's name on the page, beside the file's records
/// Where an autosave that could not be opened is kept (never written by autosave itself).
export const UNREADABLE_KEY = 'autosave-unreadable';

const everyRecord = () => IDBKeyRange.bound(PREFIX, `${PREFIX}\uffff`);
const epochRecords = (epoch) => IDBKeyRange.bound(`${PREFIX}${epoch}:`, `${PREFIX}${epoch}:\uffff`);

function openDb() {
  return new Promise((resolve, reject) => {
    const req = indexedDB.open(DB, 1);
    req.onupgradeneeded = () => req.result.createObjectStore(STORE);
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error);
  });
}

function done(tx, result) {
  return new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve(result?.());
    tx.onerror = () => reject(tx.error);
    tx.onabort = () => reject(tx.error ?? new DOMException('the write was aborted', 'AbortError'));
  });
}

/// A new epoch's name: no ':' in it, unique enough across tabs.
export function newEpoch() {
  return `${Date.now().toString(36)}${Math.random().toString(36).slice(2, 8)}`;
}

export class AutosaveStore {
  constructor() { this.db = null; }

  /// The connection, kept open so a write after a commit starts at once (opening costs a round
  /// trip, and a page being left may not get it).
  async connect() {
    if (!this.db) {
      this.db = await openDb();
      this.db.onversionchange = () => { this.db.close(); this.db = null; };
    }
    return this.db;
  }

  /// What is stored: {legacy: {text, name, savedAt}} from an earlier page, or {epoch, name,
  /// savedAt, records: [{key, text}]}, or null.
  async read() {
    const db = await this.connect();
    const tx = db.transaction(STORE, 'readonly');
    const s = tx.objectStore(STORE);
    const legacy = s.get(LEGACY_KEY);
    const owner = s.get(OWNER_KEY);
    let keys = null;
    let texts = null;
    owner.onsuccess = () => {
      if (!owner.result?.epoch) return;
      keys = s.getAllKeys(epochRecords(owner.result.epoch));
      texts = s.getAll(epochRecords(owner.result.epoch));
    };
    await done(tx);
    if (legacy.result?.text) return { legacy: legacy.result };
    if (!owner.result?.epoch || !keys) return null;
    const { epoch, savedAt } = owner.result;
    const cut = `${PREFIX}${epoch}:`.length;
    const records = keys.result.map((k, i) => ({ key: String(k).slice(cut), text: texts.result[i] }));
    const name = records.find((r) => r.key === NAME_RECORD)?.text;
    return { epoch, name, savedAt, records: records.filter((r) => r.key !== NAME_RECORD) };
  }

  /// One transaction: a batch of changes (autosave_batch.js) into `epoch`; a batch that
  /// replaces everything first deletes every record and the earlier page's text and names
  /// `epoch` the owner. `name` (when given) is stored beside. Every request is made now and the
  /// commit asked for at once, so a page left right after still gets its edit stored.
  /// Resolves when stored.
  write(batch, epoch, name) {
    if (!this.db) return this.connect().then(() => this.write(batch, epoch, name));
    try {
      return this.#write(batch, epoch, name);
    } catch (e) {
      return Promise.reject(e);  // a request refused at once (a full disk, a closing database)
    }
  }

  #write(batch, epoch, name) {
    const tx = this.db.transaction(STORE, 'readwrite');
    const s = tx.objectStore(STORE);
    if (batch.replaceAll) {
      s.delete(everyRecord());
      s.delete(LEGACY_KEY);
      s.put({ epoch, savedAt: Date.now() }, OWNER_KEY);
    }
    const prefix = `${PREFIX}${epoch}:`;
    for (const [key, text] of batch.records) s.put(text, prefix + key);
    for (const key of batch.removed) s.delete(prefix + key);
    if (name !== undefined) s.put(name, prefix + NAME_RECORD);
    const stored = done(tx);
    tx.commit?.();
    return stored;
  }

  /// Moves the autosave that could not be opened out of autosave's way, in one transaction, so
  /// the next edit cannot overwrite it: to UNREADABLE_KEY, or, when that already holds another
  /// unreadable text, to a key of its own; the records and the earlier page's text are deleted.
  /// Resolves to the key it is kept under.
  async setAsideUnreadable(record) {
    const db = await this.connect();
    const tx = db.transaction(STORE, 'readwrite');
    const s = tx.objectStore(STORE);
    let keptAt = UNREADABLE_KEY;
    const req = s.get(UNREADABLE_KEY);
    req.onsuccess = () => {
      const earlier = req.result;
      if (earlier && earlier.text !== record.text) keptAt = `${UNREADABLE_KEY}-${record.savedAt ?? Date.now()}`;
      if (!earlier || keptAt !== UNREADABLE_KEY) s.put(record, keptAt);
      s.delete(LEGACY_KEY);
      s.delete(OWNER_KEY);
      s.delete(everyRecord());
    };
    await done(tx);
    return keptAt;
  }

  /// The record kept under `key` ({text, name, savedAt}), or null.
  async readKept(key) {
    const db = await this.connect();
    const tx = db.transaction(STORE, 'readonly');
    const req = tx.objectStore(STORE).get(key);
    await done(tx);
    return req.result ?? null;
  }
}
