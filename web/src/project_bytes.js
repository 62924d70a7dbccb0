// Project files as bytes: plain JSON text, or gzip-compressed (NAME.inkbetween.json.gz), told
// apart by the gzip magic number rather than the name, so a renamed file still opens.
// CompressionStream / DecompressionStream are the browser's own (no library).
const GZIP_MAGIC = [0x1f, 0x8b];

export function isGzip(bytes) {
  return bytes.length >= 2 && bytes[0] === GZIP_MAGIC[0] && bytes[1] === GZIP_MAGIC[1];
}

async function through(stream, bytes) {
  const out = new Blob([bytes]).stream().pipeThrough(stream);
  return new Uint8Array(await new Response(out).arrayBuffer());
}

/// The project text of a file's bytes, gunzipped when they are gzip. Throws with a message an
/// animator can read when the compressed data is broken.
export async function projectTextOf(bytes) {
  if (!isGzip(bytes)) return new TextDecoder().decode(bytes);
  try {
    return new TextDecoder().decode(await through(new DecompressionStream('gzip'), bytes));
  } catch (e) {
    throw new Error('the compressed file is damaged (it does not unzip)');
  }
}

/// The bytes to write for `text` under `fileName`: gzip when the name ends in .gz.
export async function projectBytesFor(text, fileName) {
  const bytes = new TextEncoder().encode(text);
  return /\.gz$/i.test(fileName) ? through(new CompressionStream('gzip'), bytes) : bytes;
}
