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

/// The core's code (a WebAssembly.Module) fetched and compiled as it streams in, or taken from
/// `compiling` (the same, started earlier). A server that does not send application/wasm gets it
/// compiled from the whole file instead.
export async function compileCore(url, compiling = WebAssembly.compileStreaming(fetch(url, { credentials: 'same-origin' }))) {
  try {
    return await compiling;
  } catch (e) {
    if (!(e instanceof TypeError)) throw e;  // a wrong MIME type or a failed fetch; bad bytes stay bad
    const response = await fetch(url, { credentials: 'same-origin' });
    if (!response.ok) throw new Error(`${url} could not be loaded (${response.status} ${response.statusText})`);
    return WebAssembly.compile(await response.arrayBuffer());
  }
}

/// In the browser: the page loads build/inkbetween.js with a <script>, defining createInkbetween.
/// `compiled` is the core's code being compiled since the page opened (start_early.js); the
/// module is instantiated from it instead of fetching the file again.
export async function loadCoreInBrowser(moduleUrlBase = 'build/', compiled = compileCore(`${moduleUrlBase}inkbetween.wasm`)) {
  const factory = globalThis.createInkbetween;
  if (typeof factory !== 'function') throw new Error('build/inkbetween.js did not load');
  let failed;
  const failure = new Promise((_, reject) => { failed = reject; });
  // Emscripten's hook: it waits for receive(instance) and returns no exports of its own.
  const instantiateWasm = (imports, receive) => {
    Promise.resolve(compiled).then((code) => WebAssembly.instantiate(code, imports).then((instance) => receive(instance, code)))
      .catch((e) => failed(new Error(`the core could not be loaded: ${e?.message ?? e}`)));
    return {};
  };
  const module = await Promise.race([factory({ locateFile: (f) => moduleUrlBase + f, instantiateWasm }), failure]);
  return new Core(module);
}
