// Real-time playback at the project frame rate: which frame to show after some wall-clock time.
// Pure arithmetic (node tests drive it with fake clocks); the Animator asks it once per
// animation frame.
export const FRAME_RATES = Object.freeze([12, 24, 25, 30]);

/// The frame shown `elapsedMs` after playback started at `startFrame`, for frames
/// 0 .. frameCount-1. Without loop it stops on the last frame ({ended: true}); with loop it
/// wraps to frame 0.
export function frameAt(elapsedMs, { startFrame = 0, fps = 24, frameCount = 48, loop = false } = {}) {
  const last = Math.max(0, frameCount - 1);
  const advanced = Math.floor((Math.max(0, elapsedMs) * fps) / 1000 + 1e-9);
  const f = startFrame + advanced;
  if (!loop) return f >= last ? { frame: last, ended: true } : { frame: f, ended: false };
  return { frame: ((f % frameCount) + frameCount) % frameCount, ended: false };
}

export class Playback {
  /// `now()` returns ms (performance.now in the page).
  constructor(now = () => performance.now()) {
    this.now = now;
    this.playing = false;
    this.loop = true;
    this.started = 0;
    this.startFrame = 0;
  }

  /// Starts at `frame`; a stopped-at-the-end animation restarts from 0.
  play(frame, frameCount) {
    this.startFrame = frame >= frameCount - 1 && !this.loop ? 0 : frame;
    this.started = this.now();
    this.playing = true;
  }

  pause() { this.playing = false; }

  /// The frame to show now, or null when not playing. Stops itself at the end without loop.
  tick(fps, frameCount) {
    if (!this.playing) return null;
    const r = frameAt(this.now() - this.started, { startFrame: this.startFrame, fps, frameCount, loop: this.loop });
    if (r.ended) this.playing = false;
    return r.frame;
  }
}

/// The key frame before / after `frame` among `frames` (any order), or null.
export function neighbourKey(frames, frame, direction) {
  let best = null;
  for (const f of frames) {
    if (direction < 0 ? f < frame && (best === null || f > best) : f > frame && (best === null || f < best)) best = f;
  }
  return best;
}
