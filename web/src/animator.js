// The animator's state around the core's timeline: the current frame, playback in real time,
// the instance whose tracks the timeline shows, and going to frames and keys. The timeline
// panel and window.inkbetween act through it.
import { neighbourKey, Playback } from './playback.js';

export class Animator {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.playback = new Playback();
    this.instance = '';  // id of the instance the timeline shows ('' = the first one)
    studio.beforeFrame.add(() => this.#tick());
  }

  get frame() { return this.core.currentFrame(); }
  get playing() { return this.playback.playing; }
  timeline() { return this.core.timelineInfo(); }

  /// Shows frame `n` (clamped to the timeline) through the camera.
  goToFrame(n) {
    const { frameCount } = this.timeline();
    const f = Math.min(frameCount - 1, Math.max(0, Math.round(Number(n) || 0)));
    this.core.goToFrame(f);
    this.core.setCameraView(true);
    this.#explainEmptyScene();
    this.studio.requestFrame();
    return f;
  }

  step(delta) { this.pause(); return this.goToFrame(this.frame + delta); }

  /// Goes to the previous (-1) or next (+1) key of any track shown; stays put if none.
  goToKey(direction) {
    this.pause();
    const frames = this.timeline().tracks.flatMap((t) => t.keys.map((k) => k.frame));
    const f = neighbourKey(frames, this.frame, direction);
    return f === null ? this.frame : this.goToFrame(f);
  }

  play() {
    if (this.playing) return;
    this.playback.play(this.frame, this.timeline().frameCount);
    this.core.setCameraView(true);
    this.#explainEmptyScene();
    this.studio.requestFrame();
  }

  pause() { this.playback.pause(); this.studio.requestFrame(); }
  toggle() { if (this.playing) this.pause(); else this.play(); }
  setLoop(on) { this.playback.loop = Boolean(on); this.studio.requestFrame(); }

  /// The instance the timeline shows: the chosen one if it still exists, else the first.
  currentInstance() {
    const { instances } = this.core.sceneInfo();
    return instances.find((i) => i.id === this.instance) ?? instances[0] ?? null;
  }

  /// Sets a property's value at the current frame: a key if the property is animated (or
  /// `key` is asked for), else its value in the scene.
  setValue(object, property, value, { key = false } = {}) {
    const animated = this.timeline().tracks.some((t) => t.object === object && t.property === property && t.keys.length);
    const ok = key || animated
      ? this.core.setKey(object, property, this.frame, value, 'linear', 0, 0, 0)
      : this.core.setProperty(object, property, value);
    this.studio.requestFrame();
    return ok;
  }

  /// The camera shows the scene's instances only: say so when there are none, or the animator
  /// presses play and sees the sheet go blank.
  #explainEmptyScene() {
    if (this.core.sceneInfo().instances.length > 0) return;
    this.studio.status.info(this.core.models().length > 0
      ? 'The scene is empty: press “+ Instance” in the timeline to animate the selected model.'
      : 'Nothing to play yet: make a model (Models → New), then “+ Instance” puts it in the scene.');
  }

  #tick() {
    const { fps, frameCount } = this.timeline();
    const f = this.playback.tick(fps, frameCount);
    if (f === null) return;
    if (f !== this.frame) this.core.goToFrame(f);
    if (this.playback.playing) this.studio.requestFrame();
  }
}
