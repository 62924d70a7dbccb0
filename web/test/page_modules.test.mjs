// The page asks for every module it imports at once (index.html's modulepreload links) instead
// of discovering them level by level, and starts the core's code and the autosave first
// (start_early.js): the list must stay equal to what main.js imports, or a module added later
// would be fetched a level late (and a removed one fetched for nothing).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { moduleGraph, staticImports } from './support/module_graph.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));
const html = readFileSync(`${root}public/index.html`, 'utf8');
const head = html.slice(0, html.indexOf('</head>'));
const preloaded = [...head.matchAll(/<link rel="modulepreload" href="\/([^"]+)">/g)].map((m) => m[1]);

/// The <link> lines index.html should hold: the early module's own imports first, then the rest.
function expectedLinks() {
  const early = moduleGraph(root, 'web/src/start_early.js');
  const all = moduleGraph(root, 'web/src/main.js');
  return [...early.slice(1), ...all.filter((m) => !early.includes(m))]
    .map((m) => `  <link rel="modulepreload" href="/${m}">`).join('\n');
}

test('index.html preloads exactly the modules main.js reaches, the early module\'s first', () => {
  const early = moduleGraph(root, 'web/src/start_early.js');
  const all = moduleGraph(root, 'web/src/main.js');
  assert.ok(all.includes('web/src/start_early.js'), 'main.js takes up what start_early.js started');
  const message = `index.html's modulepreload links should be:\n${expectedLinks()}`;
  assert.deepEqual([...preloaded].sort(), all.filter((m) => m !== 'web/src/start_early.js').sort(), message);
  assert.deepEqual(preloaded.slice(0, early.length - 1), early.slice(1), message);
});

test('the core\'s code and the early module are asked for before anything else in the head', () => {
  const firstFetch = head.search(/<link|<script[^>]*src=/);
  const compile = head.indexOf("WebAssembly.compileStreaming?.(fetch('build/inkbetween.wasm'");
  assert.ok(compile > 0 && compile < firstFetch, 'the inline script starting the core\'s compile comes first');
  assert.match(head.slice(firstFetch), /^<script type="module" async src="\/web\/src\/start_early\.js"><\/script>/);
  assert.ok(head.indexOf('rel="stylesheet"') > head.lastIndexOf('modulepreload'), 'styles after the modules: they do not hold the scripts up');
});

test('the graph reader sees every form of static import and skips comments', () => {
  const text = `// import { x } from './commented.js';
/* import './block.js'; */
import { a,
  b } from './multi.js';
import * as all from "./star.js";
import './bare.js';
export { c } from './reexport.js';
const lazy = () => import('./dynamic.js');`;
  assert.deepEqual(staticImports(text), ['./multi.js', './star.js', './bare.js', './reexport.js']);
});
