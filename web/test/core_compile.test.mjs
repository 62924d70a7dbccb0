// The page compiles the core's code while it streams in (web/src/core.js compileCore); a server
// that sends the file with another MIME type still gets it compiled, and a missing or broken
// file says so.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { compileCore } from '../src/core.js';

const wasm = readFileSync(fileURLToPath(new URL('../../public/build/inkbetween.wasm', import.meta.url)));

/// Serves /ok.wasm as application/wasm, /plain.wasm as application/octet-stream, /broken.wasm as
/// bytes that are not WebAssembly, anything else as 404; runs `f(base)` and stops.
async function withServer(f) {
  const server = createServer((req, res) => {
    const types = { '/ok.wasm': 'application/wasm', '/plain.wasm': 'application/octet-stream', '/broken.wasm': 'application/wasm' };
    if (!types[req.url]) { res.writeHead(404, { 'Content-Type': 'text/plain' }); res.end('not found'); return; }
    res.writeHead(200, { 'Content-Type': types[req.url] });
    res.end(req.url === '/broken.wasm' ? Buffer.from('not a module') : wasm);
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  try {
    await f(`http://127.0.0.1:${server.address().port}`);
  } finally {
    await new Promise((ok) => server.close(ok));
  }
}

const exportsOf = (module) => WebAssembly.Module.exports(module).map((e) => e.name).join(' ');
const expected = exportsOf(new WebAssembly.Module(wasm));

test('the core compiles as it streams in, or from the whole file when the MIME type is not application/wasm', async () => {
  await withServer(async (base) => {
    const streamed = await compileCore(`${base}/ok.wasm`);
    const whole = await compileCore(`${base}/plain.wasm`);
    assert.equal(exportsOf(streamed), expected);
    assert.equal(exportsOf(whole), expected);
  });
});

test('a compile started earlier is taken up, not started again', async () => {
  const started = WebAssembly.compile(wasm);
  const module = await compileCore('http://127.0.0.1:9/never-fetched.wasm', started);
  assert.equal(module, await started);
});

test('a missing file and bytes that are not WebAssembly are refused with the reason', async () => {
  await withServer(async (base) => {
    await assert.rejects(compileCore(`${base}/gone.wasm`), /gone\.wasm could not be loaded \(404/);
    await assert.rejects(compileCore(`${base}/broken.wasm`), WebAssembly.CompileError);
  });
});
