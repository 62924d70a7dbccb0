// The wasm core behind a small JS wrapper: loads the module (browser or node), owns the one
// Studio instance and the wasm buffer pointer batches are copied into (malloc'ed once, grown when
// needed). Everything else is a direct call of the Studio method of the same name; a call that
// can be refused returns {ok: true, value?} or {ok: false, error}.
import { STUDIO_METHODS } from './core_names.js';
import { RECORD_SIZE } from './records.js';

export class Core {
  constructor(module) {
    this.module = module;
    this.studio = new module.Studio();
    this.bufferPtr = 0;
    this.bufferRecords = 0;
    for (const name of STUDIO_METHODS) {
      if (name === 'pointer') continue;
      this[name] = (...args) => this.studio[name](...args);
    }
  }

  /// Hands `count` records (a Float64Array of count * RECORD_SIZE) to the core in one call;
  /// its result says why the paper cannot take them, if it cannot.
  pointer(records, count) {
    if (count <= 0) return { ok: true };
    if (count > this.bufferRecords) {
      if (this.bufferPtr) this.module._free(this.bufferPtr);
      this.bufferRecords = Math.max(count, 2 * this.bufferRecords, 64);
      this.bufferPtr = this.module._malloc(this.bufferRecords * RECORD_SIZE * 8);
    }
    // Read HEAPF64 after malloc: growing the heap replaces the view.
    this.module.HEAPF64.set(records.subarray(0, count * RECORD_SIZE), this.bufferPtr / 8);
    return this.studio.pointer(this.bufferPtr, count);
  }

  dispose() {
    if (this.bufferPtr) this.module._free(this.bufferPtr);
    this.bufferPtr = 0;
    this.studio.delete();
  }
}

/// In the browser: the page loads build/inkbetween.js with a <script>, defining createInkbetween.
export async function loadCoreInBrowser(moduleUrlBase = 'build/') {
  const factory = globalThis.createInkbetween;
  if (typeof factory !== 'function') throw new Error('build/inkbetween.js did not load');
  const module = await factory({ locateFile: (f) => moduleUrlBase + f });
  return new Core(module);
}
