// The tip picker of the Brush section: load a PNG as a brush tip (kept in the project), list the
// project's tips with a thumbnail, choose one for the next strokes, rename (double-click) or
// remove one. The core checks every image; a refusal shows its reason and changes nothing. The
// chosen tip is the core's brush state (setBrushStyle), not a remembered panel setting: tips
// belong to a project.
import { $, editInline, el, RenderGate } from './dom.js';

// Files are read at most this far: anything longer is over the core's limit anyway, and the core
// is the one that says so (with the limit), without a huge copy into wasm memory first.
const READ_CAP = 8 << 20;

export class TipPicker {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.gate = new RenderGate();
    this.thumbnails = new Map();  // tip id -> object URL of its PNG
  }

  bind() {
    const input = $('tip-file-input');
    $('tip-load').addEventListener('click', () => input.click());
    input.addEventListener('change', async () => {
      const file = input.files?.[0];
      input.value = '';
      if (file) await this.loadFile(file);
    });
    this.refresh();
  }

  /// Loads `file` (a File or Blob with a name) as a tip and chooses it; returns its id or ''.
  async loadFile(file) {
    const bytes = new Uint8Array(await file.slice(0, READ_CAP).arrayBuffer());
    return this.load(file.name ?? 'tip', bytes);
  }

  /// Adds the PNG `bytes` as a tip named after `fileName` and chooses it; returns its id or ''.
  load(fileName, bytes) {
    const name = String(fileName).replace(/\.png$/i, '') || 'tip';
    const id = this.core.addBrushTip(name, bytes);
    if (!id) {
      this.studio.status.error(`“${fileName}” was not loaded as a brush tip: ${this.core.lastError()}. Nothing changed.`);
      return '';
    }
    this.#paintWith(id);
    const tip = this.core.brushTips().find((t) => t.id === id);
    this.studio.status.info(`Brush tip “${tip.name}” (${tip.width} × ${tip.height} px) loaded and chosen.`);
    this.#changed();
    return id;
  }

  /// Paints the next strokes with tip `id` ('' = the round tip).
  choose(id) {
    const ok = this.#paintWith(id);
    if (!ok) this.studio.status.error(this.core.lastError());
    this.#changed();
    return ok;
  }

  /// The tip the brush paints with ('' = round).
  chosen() { return this.core.getBrushStyle().tipId; }

  rename(id, name) { return this.#report(this.core.renameBrushTip(id, name)); }
  remove(id) { return this.#report(this.core.removeBrushTip(id)); }

  refresh() {
    const tips = this.core.brushTips();
    // Undo, New or Open can take away the chosen tip: the brush goes back to the round one.
    if (this.chosen() && !tips.some((t) => t.id === this.chosen())) this.#paintWith('');
    const chosen = this.chosen();
    if (!this.gate.changed('tips', JSON.stringify([tips, chosen]))) return;
    this.#keepThumbnails(tips);
    const round = el('li', {
      testid: 'tip-round', 'aria-selected': String(chosen === ''), onclick: () => this.choose(''),
      title: 'The round tip (softness sets its edge)',
    }, el('span', { class: 'tip-thumb round' }), el('span', { class: 'name' }, 'Round'));
    $('tip-list').replaceChildren(round, ...tips.map((t) => this.#entry(t, chosen)));
  }

  #entry(t, chosen) {
    const name = el('span', { class: 'name' }, t.name);
    return el('li', {
      testid: `tip-${t.id}`, 'aria-selected': String(t.id === chosen), 'data-tip-id': t.id,
      title: `${t.width} × ${t.height} px · click: paint with it · double-click: rename`,
      onclick: (e) => { if (e.target.tagName !== 'BUTTON') this.choose(t.id); },
      ondblclick: () => editInline(name, t.name, (v) => this.rename(t.id, v)),
    }, el('img', { class: 'tip-thumb', src: this.thumbnails.get(t.id), alt: '' }), name,
    el('button', { class: 'mini', testid: `tip-remove-${t.id}`, title: 'Remove the tip from the project',
      onclick: () => this.remove(t.id) }, '×'));
  }

  /// One object URL per tip on the list; those of tips gone are released.
  #keepThumbnails(tips) {
    const ids = new Set(tips.map((t) => t.id));
    for (const [id, url] of this.thumbnails) {
      if (!ids.has(id)) { URL.revokeObjectURL(url); this.thumbnails.delete(id); }
    }
    for (const t of tips) {
      if (this.thumbnails.has(t.id)) continue;
      const png = this.core.brushTipPng(t.id);
      if (png) this.thumbnails.set(t.id, URL.createObjectURL(new Blob([png], { type: 'image/png' })));
    }
  }

  #report(ok) {
    if (!ok) this.studio.status.error(this.core.lastError() || 'Not possible.');
    this.#changed();
    return ok;
  }

  /// Keeps the brush's other settings; setBrushStyle refuses a tip the project does not have.
  #paintWith(id) {
    const b = this.core.getBrushStyle();
    return this.core.setBrushStyle(b.kind, b.softness, b.spacing, b.flowRate, b.jitter, id);
  }

  #changed() { this.studio.requestFrame(); }
}
