// Which tab of the studio writes the autosave: the one holding the Web Lock "inkbetween-autosave"
// (exclusive, held for the tab's life). A second tab finds it held and does not write; "Take
// over" steals the lock, and the tab that had it is told (its lock request fails) and stops.
const LOCK = 'inkbetween-autosave';
/// A reload's new page may find the lock still held by the page it replaces for a moment.
const WAIT_MS = 2000;

export class AutosaveOwner {
  /// `onChange(state)`: 'owner', 'elsewhere' (another tab holds it) or 'taken' (another tab took it);
  /// it can be set later (the state so far is in `state`).
  constructor(onChange, locks = globalThis.navigator?.locks, waitMs = WAIT_MS) {
    this.onChange = onChange;
    this.locks = locks;
    this.waitMs = waitMs;
    this.state = 'waiting';
    this.release = null;
  }

  /// Asks for the lock, waiting a moment; resolves to the state.
  claim() {
    const wait = new AbortController();
    const timer = setTimeout(() => wait.abort(new DOMException('not granted in time', 'TimeoutError')), this.waitMs);
    return this.#request({ signal: wait.signal }).finally(() => clearTimeout(timer));
  }

  /// Takes the lock from the tab that holds it.
  takeOver() { return this.#request({ steal: true }); }

  #request(options) {
    if (!this.locks) return Promise.resolve(this.#set('owner'));  // no Web Locks: nothing to share with
    return new Promise((resolve) => {
      const held = this.locks.request(LOCK, options, () => {
        resolve(this.#set('owner'));
        return new Promise((release) => { this.release = release; });
      });
      held.catch((e) => {
        // Not granted in time: another tab has it. Stolen while held: another tab took it.
        const was = this.state;
        this.release = null;
        resolve(this.#set(was === 'owner' ? 'taken' : 'elsewhere'));
        if (e?.name !== 'AbortError' && e?.name !== 'TimeoutError') console.warn('autosave lock', e);
      });
    });
  }

  #set(state) {
    if (state !== this.state) {
      this.state = state;
      this.onChange(state);
    }
    return state;
  }
}

let early = null;
/// The page's owner, asked for the lock as soon as the page's modules load (before the core
/// loads and the autosave is restored): after a reload the lock of the page it replaces is
/// let go a moment later, and the wait then overlaps the start-up instead of the first edits.
export function pageOwner() {
  if (!early) {
    early = new AutosaveOwner(() => {});
    early.claim();
  }
  return early;
}
