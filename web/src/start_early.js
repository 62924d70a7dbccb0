// What the page starts the moment it opens, so that it runs while the rest of its modules
// arrive (index.html loads this module first, async): the core's code fetched and compiled, and
// the autosave read from IndexedDB (its connection opened: on a new profile that alone takes
// 0.1-0.3 s). main.js takes both up; neither needs the core's instance or the DOM.
import { readStoredAutosave } from './autosave.js';
import { compileCore } from './core.js';
import { markStartup } from './startup_marks.js';

markStartup('early');
const quiet = (p) => { p.catch(() => {}); return p; };  // main.js reports a failure, not the console
export const early = {
  compiled: quiet(compileCore('build/inkbetween.wasm', globalThis.inkbetweenCompiling ?? undefined)),
  autosave: quiet(readStoredAutosave()),
};
