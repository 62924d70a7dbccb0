// The changes waiting for the autosave's next transaction: the core's answers to
// autosaveChanges (records changed, keys removed, or every record) merged in order, so one
// transaction writes each record's latest text once. Pure: tested in node.
export class PendingChanges {
  constructor() { this.clear(); }

  clear() {
    this.records = new Map();  // key -> text
    this.removed = new Set();
    this.replaceAll = false;
    this.stamp = null;  // the core's stamp once these are stored; null when nothing waits
  }

  get empty() { return this.stamp === null; }

  /// Adds one answer of core.autosaveChanges: {stamp, replaceAll, records: [{key, text}], removed}.
  add(changes) {
    if (changes.replaceAll) {
      this.records = new Map();
      this.removed = new Set();
      this.replaceAll = true;
    }
    for (const { key, text } of changes.records) {
      this.records.set(key, text);
      this.removed.delete(key);
    }
    for (const key of changes.removed) {
      this.records.delete(key);
      // After a replace-all the store is emptied first: nothing there to delete.
      if (!this.replaceAll) this.removed.add(key);
    }
    this.stamp = changes.stamp;
  }

  /// The batch to write ({stamp, replaceAll, records: Map, removed: Set}); nothing waits after.
  take() {
    const batch = { stamp: this.stamp, replaceAll: this.replaceAll, records: this.records, removed: this.removed };
    this.clear();
    return batch;
  }
}
