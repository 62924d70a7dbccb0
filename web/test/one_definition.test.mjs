// The C++ sources keep each test's fixture in an anonymous namespace. A fixture named like a
// core type in namespace ink (an `ink::Oversketch` fixture beside the editor's Oversketch
// result) shares its inline members' symbols with it; the linker keeps one, and the -Os wasm
// build of the editor called the fixture's destructor: heap corruption (docs/performance.md).
import test from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));

function* cppFiles(dir) {
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, e.name);
    if (e.isDirectory()) yield* cppFiles(path);
    else if (e.name.endsWith('.cpp')) yield path;
  }
}

/// Fixtures (classes deriving from ::testing::Test) declared outside every anonymous namespace.
function exposedFixtures(text) {
  const out = [];
  for (const m of text.matchAll(/^(?:class|struct) (\w+) : public ::testing::(?:Test|TestWithParam<[^>]*>)/gm)) {
    const before = text.slice(0, m.index);
    const opened = (before.match(/^namespace \{/gm) ?? []).length;
    const closed = (before.match(/^\}  \/\/ namespace$/gm) ?? []).length;
    if (opened <= closed) out.push(m[1]);
  }
  return out;
}

test('the check finds a fixture outside an anonymous namespace and passes one inside', () => {
  const outside = 'namespace ink {\nclass Oversketch : public ::testing::Test {\n};\n}  // namespace ink\n';
  const inside = 'namespace ink {\nnamespace {\nclass Oversketching : public ::testing::Test {\n};\n}  // namespace\n}  // namespace ink\n';
  assert.deepEqual(exposedFixtures(outside), ['Oversketch']);
  assert.deepEqual(exposedFixtures(inside), []);
});

test('every GoogleTest fixture is in an anonymous namespace', () => {
  const exposed = [];
  let files = 0;
  for (const path of cppFiles(join(root, 'native_tests'))) {
    files++;
    for (const name of exposedFixtures(readFileSync(path, 'utf8'))) exposed.push(`${path.slice(root.length)}: ${name}`);
  }
  assert.ok(files > 100, `${files} test sources read`);
  assert.deepEqual(exposed, []);
});
