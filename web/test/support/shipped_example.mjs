// The checks every shipped example passes: listed in File -> Examples, under 1 MB, in the
// current format, and saved back unchanged after it is opened.
import assert from 'node:assert/strict';
import { readFileSync, statSync } from 'node:fs';

import { EXAMPLES } from '../../src/project_files.js';
import { root } from './load_core.mjs';
import { ok } from './results.mjs';

export const examplePath = (name) => `${root}public/examples/${name}.inkbetween.json`;

/// Runs the checks on example `name` with `core` (a loaded core module's studio).
export function checkShippedExample(core, name) {
  assert.ok(EXAMPLES.some((e) => e.url === `examples/${name}.inkbetween.json`), 'listed');
  const bytes = statSync(examplePath(name)).size;
  assert.ok(bytes < 1_000_000, `${bytes} bytes`);
  core.newProject();
  const current = JSON.parse(core.saveProject()).version;
  const text = readFileSync(examplePath(name), 'utf8');
  assert.equal(JSON.parse(text).version, current, `${name} is in format ${current}`);
  ok(core.loadProject(text), name);
  assert.deepEqual(JSON.parse(core.saveProject()), JSON.parse(text));
}
