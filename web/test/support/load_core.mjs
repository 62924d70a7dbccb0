// Loads the built app module in node (the one platform quirk of module loading for tests):
// Emscripten 3.1.6's glue cannot fetch() a file path, so the wasm bytes are passed in.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { Core } from '../../src/core.js';

export const root = fileURLToPath(new URL('../../../', import.meta.url));
// INK_APP_BUILD overrides where the built inkbetween.{js,wasm} are (default public/build).
const buildDir = `${process.env.INK_APP_BUILD ?? `${root}public/build`}/`;

export async function loadModule() {
  const require = createRequire(import.meta.url);
  const factory = require(`${buildDir}inkbetween.js`);
  return factory({ wasmBinary: readFileSync(`${buildDir}inkbetween.wasm`) });
}

export async function loadCore() { return new Core(await loadModule()); }
