// The transport the timeline panel and window.inkbetween use: going to frames and keys and
// playback, all the core's (its playhead plays on the page's clock). Showing a frame shows the
// camera's picture; an empty scene says why the picture is empty.
export class Animator {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
  }

  get frame() { return this.core.currentFrame(); }
  get playing() { return this.core.playing(); }
  get loop() { return this.core.looping(); }

  /// Shows frame `n` (rounded, clamped to the timeline) through the camera.
  goToFrame(n) {
    const f = this.core.goToFrame(Math.round(Number(n) || 0));
    this.#showCamera();
    return f;
  }

  step(delta) { this.pause(); return this.goToFrame(this.frame + delta); }

  /// Goes to the previous (-1) or next (+1) key of any track; stays put if none.
  goToKey(direction) {
    const f = this.core.goToKey(direction);
    this.#showCamera();
    return f;
  }

  play() {
    if (this.playing) return;
    this.core.play(performance.now());
    this.#explainEmptyScene();
    this.studio.requestFrame();
  }

  pause() { this.core.pause(); this.studio.requestFrame(); }
  toggle() { if (this.playing) this.pause(); else this.play(); }
  setLoop(on) { this.core.setLoop(Boolean(on)); this.studio.requestFrame(); }

  /// The instance the timeline shows (the chosen one if it still exists, else the first).
  currentInstance() {
    const id = this.core.timelineInstance();
    return this.core.sceneInfo().instances.find((i) => i.id === id) ?? null;
  }

  /// Sets a property's value at the current frame: a key if the property is animated (or `key`
  /// is asked for), else its value in the scene.
  setValue(object, property, value, { key = false } = {}) {
    const r = this.core.setValue(object, property, Number(value), key);
    this.studio.report(r);
    this.studio.requestFrame();
    return r.ok;
  }

  #showCamera() {
    this.core.setCameraView(true);
    this.#explainEmptyScene();
    this.studio.requestFrame();
  }

  /// The camera shows the scene's instances only: say so when there are none, or the animator
  /// presses play and sees the sheet go blank.
  #explainEmptyScene() {
    if (this.core.sceneInfo().instances.length > 0) return;
    this.studio.status.info(this.core.models().length > 0
      ? 'The scene is empty: press “+ Instance” in the timeline to animate the selected model.'
      : 'Nothing to play yet: make a model (Models → New), then “+ Instance” puts it in the scene.');
  }
}
