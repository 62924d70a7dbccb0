// Serves public/ on 127.0.0.1 (the app, its built module, examples). No dependencies.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm', '.json': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml', '.png': 'image/png', '.ico': 'image/x-icon',
  '.webmanifest': 'application/manifest+json',
};

/// Maps a URL path to a file: /web/... serves the front-end modules, everything else public/.
function fileFor(urlPath) {
  const path = normalize(decodeURIComponent(urlPath.split('?')[0])).replace(/^(\.\.[/\\])+/, '');
  const base = path.startsWith('/web/') ? root : join(root, 'public');
  const file = join(base, path.endsWith('/') ? `${path}index.html` : path);
  return file.startsWith(root) ? file : null;
}

export function startServer(port = 8080, host = '127.0.0.1') {
  const server = createServer(async (req, res) => {
    const file = fileFor(req.url);
    try {
      const info = file ? await stat(file) : null;
      if (!info?.isFile()) throw new Error('not found');
      // Cross-origin isolated (everything is served from here): the page's clock then steps in
      // microseconds, not 0.1 ms, so its per-frame figures (stats(), scripts/bench browser) mean
      // something. no-cache with a validator: the browser asks every time (a rebuilt module is
      // seen at once) and an unchanged file costs a 304, which also lets Chromium reuse the
      // module it compiled last time (its wasm code cache lives with the HTTP cache entry).
      const etag = `"${info.size.toString(36)}-${Math.floor(info.mtimeMs).toString(36)}"`;
      const headers = { 'Content-Type': types[extname(file)] ?? 'application/octet-stream',
        'Cache-Control': 'no-cache', ETag: etag, 'Cross-Origin-Opener-Policy': 'same-origin',
        'Cross-Origin-Embedder-Policy': 'require-corp' };
      if (req.headers['if-none-match'] === etag) {
        res.writeHead(304, headers);
        res.end();
        return;
      }
      const body = await readFile(file);
      res.writeHead(200, headers);
      res.end(body);
    } catch {
      res.writeHead(404, { 'Content-Type': 'text/plain' });
      res.end('not found');
    }
  });
  return new Promise((ok) => server.listen(port, host, () => ok(server)));
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const i = process.argv.indexOf('--port');
  const port = Number(i > 0 ? process.argv[i + 1] : process.env.PORT ?? 8080);
  const server = await startServer(port);
  console.log(`Inkbetween on http://127.0.0.1:${server.address().port}`);
}
