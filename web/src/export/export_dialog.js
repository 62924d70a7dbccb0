// File -> Export: the camera's output (size, background, safe areas: project settings, undoable)
// and the export itself (format, frames, progress, cancel). The encoders load when the first
// export starts (libraries.js), never with the page.
import { download } from './download.js';
import { ExportCancelled, ExportError } from './output_canvas.js';
import { FORMATS, runExport } from './exporters.js';
import { fileStem, parseFrameRange, progressText } from './frame_range.js';

const PRESETS = ['1920x1080', '1280x720', '1080x1080', '3840x2160'];

export class ExportDialog {
  constructor(studio, root) {
    this.studio = studio;
    this.core = studio.core;
    this.root = root;
    this.job = null;
    const q = (id) => root.querySelector(`[data-testid="${id}"]`);
    this.el = {
      preset: q('output-preset'), width: q('output-width'), height: q('output-height'),
      background: q('output-background'), safeArea: q('output-safe-area'),
      format: q('export-format'), frames: q('export-frames'), palette: q('export-palette'),
      paletteLabel: q('export-palette-label'), progress: q('export-progress'), status: q('export-status'),
      start: q('export-start'), cancel: q('export-cancel'), close: q('export-close'),
    };
  }

  bind() {
    const { el } = this;
    for (const [value, f] of Object.entries(FORMATS)) el.format.append(new Option(f.label, value));
    el.format.addEventListener('change', () => this.#formatChanged());
    el.preset.addEventListener('change', () => {
      if (el.preset.value === 'custom') return;
      const [w, h] = el.preset.value.split('x').map(Number);
      this.#setOutput({ width: w, height: h });
    });
    for (const input of [el.width, el.height]) input.addEventListener('change', () => {
      this.#setOutput({ width: Number(el.width.value), height: Number(el.height.value) });
    });
    el.background.addEventListener('change', () => this.#setOutput({ background: el.background.value }));
    el.safeArea.addEventListener('change', () => this.#setOutput({ safeArea: el.safeArea.checked }));
    el.start.addEventListener('click', () => { this.start(); });
    el.cancel.addEventListener('click', () => { if (this.job) this.job.cancel = true; });
    el.close.addEventListener('click', () => this.close());
    this.root.addEventListener('cancel', (e) => { if (this.job) e.preventDefault(); });  // Esc while exporting
    this.#formatChanged();
  }

  open() {
    this.#showOutput();
    if (!this.root.open) this.root.showModal();
    if (!this.job) {
      this.#say('');
      this.el.progress.hidden = true;
    }
  }

  close() {
    if (this.job) this.job.cancel = true;
    this.root.close();
  }

  output() { return this.core.sceneInfo().camera.output; }

  #showOutput() {
    const o = this.output();
    const { el } = this;
    el.width.value = o.width;
    el.height.value = o.height;
    const size = `${o.width}x${o.height}`;
    el.preset.value = PRESETS.includes(size) ? size : 'custom';
    el.background.value = o.background;
    el.safeArea.checked = o.safeArea;
  }

  #setOutput(change) {
    const o = { ...this.output(), ...change };
    const r = this.core.setOutput(o.width, o.height, o.background, o.safeArea);
    if (!r.ok) this.#say(`${r.error}.`, true);
    this.#showOutput();
    this.studio.requestFrame();
  }

  #formatChanged() {
    const f = this.el.format.value;
    // One-frame formats take one frame (the current one unless typed); Lottie is the timeline.
    this.el.frames.disabled = f === 'lottie';
    this.el.frames.placeholder = f === 'lottie' ? 'whole timeline' : FORMATS[f].range ? 'all' : 'current';
    this.el.paletteLabel.hidden = f !== 'gif';
  }

  #say(text, error = false) {
    this.el.status.textContent = text;
    this.el.status.classList.toggle('error', error);
  }

  /// Exports with the dialog's settings (or `options`: {format, frames, palette}); resolves to
  /// {ok, name, blob, frames} or {ok: false, error | cancelled}. Downloads the file unless
  /// options.download is false.
  async start(options = {}) {
    if (this.job) return { ok: false, error: 'an export is already running' };
    const { el, core } = this;
    const format = options.format ?? el.format.value;
    const f = FORMATS[format];
    if (!f) return this.#failed(`no export format "${format}"`);
    const timeline = core.timelineInfo();
    const single = !f.range && format !== 'lottie';
    const rangeText = options.frames ?? (single && !el.frames.value.trim() ? String(Math.round(core.currentFrame())) : el.frames.value);
    const range = parseFrameRange(rangeText, timeline.frameCount);
    if (range.error) return this.#failed(`${range.error}.`);
    const started = performance.now();
    const job = {
      core, format, from: range.from, to: single ? range.from : range.to,
      fps: timeline.fps, frameCount: timeline.frameCount, output: this.output(),
      stem: fileStem(this.studio.name), palette: options.palette ?? el.palette.value,
      cancel: false, cancelled: () => job.cancel,
      progress: (done, total) => {
        el.progress.max = total;
        el.progress.value = done;
        this.#say(progressText(done, total, performance.now() - started));
      },
    };
    this.job = job;
    el.start.disabled = true;
    el.cancel.disabled = false;
    el.progress.hidden = false;
    el.progress.value = 0;
    this.#say('Starting…');
    try {
      const { name, blob } = await runExport(job);
      const seconds = ((performance.now() - started) / 1000).toFixed(1);
      this.#say(`Exported ${name} (${Math.round(blob.size / 1024)} KB) in ${seconds} s.`);
      if (options.download !== false) download(blob, name);
      return { ok: true, name, blob, frames: job.to - job.from + 1 };
    } catch (e) {
      if (e instanceof ExportCancelled) {
        this.#say('Export cancelled; nothing was written.');
        return { ok: false, cancelled: true };
      }
      if (e instanceof ExportError) return this.#failed(`${e.message}.`);
      console.error(e);
      return this.#failed(`The export failed: ${e?.message ?? e}.`);
    } finally {
      this.job = null;
      el.start.disabled = false;
      el.cancel.disabled = true;
      this.studio.requestFrame();
    }
  }

  #failed(message) {
    this.#say(message.charAt(0).toUpperCase() + message.slice(1), true);
    return { ok: false, error: message };
  }

  get running() { return this.job !== null; }
}
