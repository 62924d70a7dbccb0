// Frame ranges as the animator writes them ("0-47", "12", empty for all), checked against the
// timeline; pure, so node tests cover it.

/// {from, to} (inclusive, whole frames) or {error}.
export function parseFrameRange(text, frameCount) {
  const last = Math.max(0, frameCount - 1);
  const t = String(text ?? '').trim();
  if (t === '') return { from: 0, to: last };
  const m = /^(\d+)\s*(?:-\s*(\d+))?$/.exec(t);
  if (!m) return { error: `frames are written "A-B" or "N" (0 to ${last}), not "${t}"` };
  const from = Number(m[1]);
  const to = m[2] === undefined ? from : Number(m[2]);
  if (from > to) return { error: `the range ${from}-${to} runs backwards` };
  if (to > last) return { error: `frame ${to} is past the last frame (${last})` };
  return { from, to };
}

/// "frame k of n, about s s left" from the frames done and the time they took.
export function progressText(done, total, elapsedMs) {
  if (done <= 0) return `frame 0 of ${total}`;
  const left = Math.max(0, Math.round((elapsedMs / done) * (total - done) / 1000));
  return `frame ${done} of ${total}` + (done < total ? `, about ${left} s left` : '');
}

/// A file name's stem from the project's name (no path separators or control characters).
export function fileStem(name) {
  const s = String(name || 'untitled').replace(/[\\/:*?"<>|\u0000-\u001f]+/g, '_').trim();
  return s || 'untitled';
}

/// Zero-padded frame numbers for a sequence: frame_0007.png sorts in order.
export function sequenceName(stem, frame, extension) {
  return `${stem}_${String(frame).padStart(4, '0')}.${extension}`;
}
