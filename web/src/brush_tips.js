// The tip picker of the Brush section: load a PNG as a brush tip (kept in the project), list the
// project's tips with a thumbnail, choose one for the next strokes, rename (double-click) or
// remove one. The core checks every image; a refusal shows its reason and changes nothing. The
// chosen tip is the core's brush state (setBrushStyle), not a remembered panel setting: tips
// belong to a project.
import { $, editInline, el } from './dom.js';

// Files are read at most this far: anything longer is over the core's limit anyway. A file over it
// is refused here with its real size (the core would only see the first READ_CAP bytes).
const READ_CAP = 8 << 20;
// The core's limit on a tip file (core/brush/brush_tip.hpp kMaxTipFileBytes), for the message.
const TIP_FILE_LIMIT = 2 << 20;

export class TipPicker {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.shownFor = null;  // the tips and choice the list shows
    this.shown = new Map();  // tip id -> its thumbnail's key
    this.thumbnails = new Map();  // thumbnailKey (tip id and its PNG's content) -> object URL
  }

  bind() {
    const input = $('tip-file-input');
    $('tip-load').addEventListener('click', () => input.click());
    input.addEventListener('change', async () => {
      const file = input.files?.[0];
      input.value = '';
      if (file) await this.loadFile(file);
    });
  }

  /// Loads `file` (a File or Blob with a name) as a tip and chooses it; returns its id or ''.
  async loadFile(file) {
    if (file.size > READ_CAP) {
      const name = file.name ?? 'tip';
      this.studio.status.error(`“${name}” was not loaded as a brush tip: a brush tip file can be at most ${mib(TIP_FILE_LIMIT)} MiB (this one is ${mib(file.size)} MiB). Nothing changed.`);
      return '';
    }
    const bytes = new Uint8Array(await file.slice(0, READ_CAP).arrayBuffer());
    return this.load(file.name ?? 'tip', bytes);
  }

  /// Adds the PNG `bytes` as a tip named after `fileName` and chooses it; returns its id or ''.
  load(fileName, bytes) {
    const name = String(fileName).replace(/\.png$/i, '') || 'tip';
    const added = this.core.addBrushTip(name, bytes);
    if (!added.ok) {
      this.studio.status.error(`“${fileName}” was not loaded as a brush tip: ${added.error}. Nothing changed.`);
      return '';
    }
    const id = added.value;
    this.#paintWith(id);
    const tip = this.core.brushTips().find((t) => t.id === id);
    this.studio.status.info(`Brush tip “${tip.name}” (${tip.width} × ${tip.height} px) loaded and chosen.`);
    this.#changed();
    return id;
  }

  /// Paints the next strokes with tip `id` ('' = the round tip).
  choose(id) {
    const ok = this.studio.report(this.#paintWith(id));
    this.#changed();
    return ok;
  }

  /// The tip the brush paints with ('' = round).
  chosen() { return this.core.getBrushStyle().tipId; }

  rename(id, name) { return this.#report(this.core.renameBrushTip(id, name)); }
  remove(id) { return this.#report(this.core.removeBrushTip(id)); }

  /// The project's tips and the one chosen, when the document or the tools moved. (Undo, New or
  /// Open can take away the chosen tip: the core puts the brush back on the round one.)
  refresh(state, changed) {
    const tips = state.document.tips;
    const chosen = state.tools.brush.tipId;
    // Opening another project can bring a tip of the same id, name and size: look again then.
    const opened = this.studio.opened;
    const was = this.shownFor;
    if (was && was.chosen === chosen && was.opened === opened && sameTips(was.tips, tips)) return;
    this.shownFor = { tips, chosen, opened };
    this.#keepThumbnails(tips);
    const round = el('li', {
      testid: 'tip-round', 'aria-selected': String(chosen === ''), onclick: () => this.choose(''),
      title: 'The round tip (softness sets its edge)',
    }, el('span', { class: 'tip-thumb round' }), el('span', { class: 'name' }, 'Round'));
    $('tip-list').replaceChildren(round, ...tips.map((t) => this.#entry(t, chosen)));
  }

  #entry(t, chosen) {
    const thumb = this.thumbnails.get(this.shown.get(t.id));
    const name = el('span', { class: 'name' }, t.name);
    return el('li', {
      testid: `tip-${t.id}`, 'aria-selected': String(t.id === chosen), 'data-tip-id': t.id,
      title: `${t.width} × ${t.height} px · click: paint with it · double-click: rename`,
      onclick: (e) => { if (e.target.tagName !== 'BUTTON') this.choose(t.id); },
      ondblclick: () => editInline(name, t.name, (v) => this.rename(t.id, v)),
    }, el('img', { class: 'tip-thumb', src: thumb, alt: '' }), name,
    el('button', { class: 'mini', testid: `tip-remove-${t.id}`, title: 'Remove the tip from the project',
      onclick: () => this.remove(t.id) }, '×'));
  }

  /// One object URL per tip on the list, keyed by the tip's id and its PNG's content (another
  /// project's t1 is another picture); those no longer shown are released.
  #keepThumbnails(tips) {
    this.shown = new Map();
    const pngs = new Map();
    for (const t of tips) {
      const r = this.core.brushTipPng(t.id);
      if (!r.ok) continue;
      const png = r.value;
      const key = thumbnailKey(t.id, png);
      this.shown.set(t.id, key);
      pngs.set(key, png);
    }
    for (const [key, url] of this.thumbnails) {
      if (!pngs.has(key)) { URL.revokeObjectURL(url); this.thumbnails.delete(key); }
    }
    for (const [key, png] of pngs) {
      if (!this.thumbnails.has(key)) this.thumbnails.set(key, URL.createObjectURL(new Blob([png], { type: 'image/png' })));
    }
  }

  #report(result) {
    const ok = this.studio.report(result);
    this.#changed();
    return ok;
  }

  /// Keeps the brush's other settings; setBrushStyle refuses a tip the project does not have.
  #paintWith(id) {
    const { kind, softness, spacing, flowRate, jitter, tiltTurns, tiltStretch } = this.core.getBrushStyle();
    return this.core.setBrushStyle({ kind, softness, spacing, flowRate, jitter, tipId: String(id), tiltTurns, tiltStretch });
  }

  #changed() { this.studio.requestFrame(); }
}

/// Whether two lists of tips show the same (ids, names and sizes, in order).
function sameTips(a, b) {
  return a.length === b.length && a.every((t, i) => t.id === b[i].id && t.name === b[i].name &&
    t.width === b[i].width && t.height === b[i].height);
}

/// A tip's thumbnail key: its id, its PNG's length and an FNV-1a hash of the PNG's bytes.
export function thumbnailKey(id, png) {
  let h = 0x811c9dc5;
  for (let i = 0; i < png.length; i++) h = Math.imul(h ^ png[i], 0x01000193);
  return `${id}:${png.length}:${(h >>> 0).toString(16)}`;
}

/// Bytes in MiB as the core writes them (rounded up to two decimals, no trailing ".00").
export function mib(bytes) {
  return (Math.ceil(bytes * 100 / (1 << 20)) / 100).toFixed(2).replace(/\.00$/, '');
}
