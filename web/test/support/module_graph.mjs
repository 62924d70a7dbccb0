// The page's static module graph, read from the sources: every module a module reaches through
// `import ... from` / `export ... from` / `import '...'` (dynamic import() loads later, on use).
import { readFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';

const STATIC_IMPORT = /(?:^|[\n;])\s*(?:import|export)\s+(?:[^'";]*?\sfrom\s*)?['"]([^'"]+)['"]/g;

/// The specifiers a module's text imports statically, in order.
export function staticImports(text) {
  const noComments = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/^\s*\/\/.*$/gm, '');
  return [...noComments.matchAll(STATIC_IMPORT)].map((m) => m[1]);
}

/// Paths (relative to `root`, with '/') of every module reached from `entry` (a path under root),
/// the entry first, then in the order they are first met (depth first).
export function moduleGraph(root, entry) {
  const seen = new Set();
  const visit = (file) => {
    const rel = relative(root, file).split('\\').join('/');
    if (seen.has(rel)) return;
    seen.add(rel);
    for (const spec of staticImports(readFileSync(file, 'utf8'))) {
      if (!spec.startsWith('.')) throw new Error(`${rel} imports ${spec}: the page serves only its own modules`);
      visit(join(dirname(file), spec));
    }
  };
  visit(join(root, entry));
  return [...seen];
}
