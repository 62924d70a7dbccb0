// Loads the built app module in node: the one place for the platform quirks of doing so.
// - The glue is CommonJS, but the repository's package.json says "type": "module", so node
//   would read public/build/inkbetween.js as an ES module: it is evaluated as CommonJS here.
// - Emscripten 3.1.6's glue cannot fetch() a file path, so the wasm bytes are passed in.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { Core } from '../../src/core.js';

export const root = fileURLToPath(new URL('../../../', import.meta.url));
// INK_APP_BUILD overrides where the built inkbetween.{js,wasm} are (default public/build).
const buildDir = `${process.env.INK_APP_BUILD ?? `${root}public/build`}/`;

function moduleFactory() {
  const file = `${buildDir}inkbetween.js`;
  const module = { exports: {} };
  const run = new Function('module', 'exports', 'require', '__filename', '__dirname', readFileSync(file, 'utf8'));
  run(module, module.exports, createRequire(file), file, buildDir);
  return module.exports;
}

export async function loadModule() {
  return moduleFactory()({ wasmBinary: readFileSync(`${buildDir}inkbetween.wasm`) });
}

export async function loadCore() { return new Core(await loadModule()); }
