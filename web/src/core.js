// The wasm core behind a small JS wrapper: loads the module (browser or node), owns the one
// App instance and the wasm buffer pointer batches are copied into (malloc'ed once, grown when
// needed). Everything else is a direct call of the App method of the same name.
import { APP_METHODS } from './core_names.js';
import { RECORD_SIZE } from './records.js';

export class Core {
  constructor(module) {
    this.module = module;
    this.app = new module.App();
    this.bufferPtr = 0;
    this.bufferRecords = 0;
    for (const name of APP_METHODS) {
      if (name === 'pointer') continue;
      this[name] = (...args) => this.app[name](...args);
    }
  }

  /// Hands `count` records (a Float64Array of count * RECORD_SIZE) to the core in one call.
  pointer(records, count) {
    if (count <= 0) return;
    if (count > this.bufferRecords) {
      if (this.bufferPtr) this.module._free(this.bufferPtr);
      this.bufferRecords = Math.max(count, 2 * this.bufferRecords, 64);
      this.bufferPtr = this.module._malloc(this.bufferRecords * RECORD_SIZE * 8);
    }
    // Read HEAPF64 after malloc: growing the heap replaces the view.
    this.module.HEAPF64.set(records.subarray(0, count * RECORD_SIZE), this.bufferPtr / 8);
    this.app.pointer(this.bufferPtr, count);
  }

  dispose() {
    if (this.bufferPtr) this.module._free(this.bufferPtr);
    this.bufferPtr = 0;
    this.app.delete();
  }
}

/// In the browser: the page loads build/inkbetween.js with a <script>, defining createInkbetween.
export async function loadCoreInBrowser(moduleUrlBase = 'build/') {
  const factory = globalThis.createInkbetween;
  if (typeof factory !== 'function') throw new Error('build/inkbetween.js did not load');
  const module = await factory({ locateFile: (f) => moduleUrlBase + f });
  return new Core(module);
}
