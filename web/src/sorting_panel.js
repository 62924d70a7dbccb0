// The Sorting order section: the drawing order of the extreme being edited, back (top) to
// front (bottom). Parts are blocks of curves; drag a block's title to move the part, drag a
// curve to move it within its part (curves without a part move among the blocks). The eye
// hides a curve in this extreme.
import { $, el, Watch } from './dom.js';

/// Drawing order as blocks: runs of curves of one part; a curve in no part is a block alone.
/// A part whose curves are not contiguous (another part's curve lies between) has several
/// runs: `run` counts them (0 for the first), so each block gets a title of its own.
export function blocksOf(order) {
  const blocks = [];
  const runs = new Map();
  for (const c of order.curves) {
    const last = blocks.at(-1);
    if (c.partId && last && last.partId === c.partId) { last.curves.push(c); continue; }
    const run = c.partId ? runs.get(c.partId) ?? 0 : 0;
    if (c.partId) runs.set(c.partId, run + 1);
    blocks.push({ partId: c.partId, run, curves: [c] });
  }
  return blocks;
}

/// What dropping `dragged` ({kind: 'part'|'curve', id}, a part's `run` for one of its later
/// blocks) at slot `slot` (0 = before the first
/// sibling, among the siblings without the dragged one) means: a core call as [name, id,
/// position], position = where the moved curve (a part's first curve) lands in the order.
export function dropAction(order, dragged, slot) {
  const blocks = blocksOf(order);
  const block = dragged.kind === 'part'
    ? blocks.find((b) => b.partId === dragged.id && b.run === (dragged.run ?? 0))
    : blocks.find((b) => b.curves.some((c) => c.id === dragged.id));
  if (!block) return null;
  if (dragged.kind === 'curve' && block.partId) {
    return ['moveCurve', dragged.id, order.curves.indexOf(block.curves[0]) + slot];
  }
  const others = blocks.filter((b) => b !== block);
  const position = others.slice(0, slot).reduce((n, b) => n + b.curves.length, 0);
  return [dragged.kind === 'part' ? 'movePart' : 'moveCurve', dragged.id, position];
}

export class SortingPanel {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.drag = null;
    this.watch = new Watch();
    // Rows kept between refreshes, by what they show: a slider crossing the middle between two
    // extremes changes the order shown, and 200 rows moved cost far less than 200 made.
    this.rows = new Map();
    this.titles = new Map();
  }

  /// The drawing order of the extreme edited, when the document part (which holds it) moved.
  refresh(state, changed) {
    const order = state.document.sortingOrder;
    if (!this.watch.changed([order])) return;
    this.order = order;
    const box = $('sorting-order');
    if (!order) {
      box.replaceChildren(el('div', { class: 'empty' }, 'Edit an extreme to see its drawing order.'));
      return;
    }
    const names = new Map(order.parts.map((p) => [p.id, p.name]));
    const rows = new Map(), titles = new Map();
    const kept = (made, keep, key, make) => {
      const e = made.get(key) ?? make();
      keep.set(key, e);
      return e;
    };
    const blocks = blocksOf(order).map((b) => {
      const curves = b.curves.map((c) => kept(this.rows, rows, `${c.id}\n${c.visible}\n${c.name}\n${c.color}`, () => this.#curveRow(c)));
      if (!b.partId) return curves[0];
      const name = names.get(b.partId) ?? b.partId;
      // One title element per run: keyed by the part alone, a later run would take the first
      // run's title away and leave that block without one.
      const title = kept(this.titles, titles, `${b.partId}\n${name}\n${b.run}`, () => this.#partTitle(b.partId, name, b.run));
      return el('div', { class: 'sort-block', 'data-part': b.partId }, title, ...curves);
    });
    this.rows = rows;
    this.titles = titles;
    box.replaceChildren(el('div', { class: 'sort-end' }, 'back'), ...blocks, el('div', { class: 'sort-end' }, 'front'));
  }

  #partTitle(partId, name, run) {
    const title = run === 0
      ? el('div', { class: 'sort-title', testid: `sort-part-${partId}` }, name)
      : el('div', { class: 'sort-title', testid: `sort-part-${partId}-${run + 1}`,
        title: `More of ${name}: curves of another part lie between` }, name);
    this.#draggable(title, { kind: 'part', id: partId, run });
    return title;
  }

  #curveRow(c) {
    const eye = el('button', {
      class: 'eye', testid: `eye-${c.id}`, 'aria-pressed': String(c.visible),
      title: c.visible ? 'Hide in this extreme' : 'Show in this extreme',
      onclick: () => { this.studio.report(this.core.setCurveVisible(c.id, !c.visible)); this.studio.requestFrame(); },
    }, c.visible ? '◉' : '○');
    const row = el('div', { class: 'sort-curve', testid: `sort-curve-${c.id}`, 'data-curve': c.id, title: c.id },
      eye, el('span', { class: 'swatch', style: `background:${c.color}` }), el('span', { class: 'name' }, c.name || c.id));
    this.#draggable(row, { kind: 'curve', id: c.id });
    return row;
  }

  /// Pointer-driven drag: the row follows the pointer; on release the slot under it decides.
  #draggable(handle, what) {
    handle.addEventListener('pointerdown', (e) => {
      if (e.target.closest('.eye') || e.button !== 0) return;
      e.preventDefault();
      handle.setPointerCapture?.(e.pointerId);
      const item = what.kind === 'part' ? handle.parentElement : handle;
      this.drag = { what, item, y0: e.clientY, moved: false };
      item.classList.add('dragging');
    });
    handle.addEventListener('pointermove', (e) => {
      const d = this.drag;
      if (!d || d.what !== what) return;
      d.moved = d.moved || Math.abs(e.clientY - d.y0) > 3;
      d.item.style.transform = `translateY(${e.clientY - d.y0}px)`;
    });
    const end = (e, commit) => {
      const d = this.drag;
      if (!d || d.what !== what) return;
      this.drag = null;
      d.item.classList.remove('dragging');
      d.item.style.transform = '';
      if (!commit || !d.moved) return;
      const slot = this.#slotAt(d.item, e.clientY);
      const action = dropAction(this.order, what, slot);
      if (action && this.studio.report(this.core[action[0]](action[1], action[2]))) this.studio.requestFrame();
    };
    handle.addEventListener('pointerup', (e) => end(e, true));
    handle.addEventListener('pointercancel', (e) => end(e, false));
  }

  /// Index among the dragged item's siblings (without it) whose middle is above `y`.
  #slotAt(item, y) {
    const siblings = [...item.parentElement.children].filter((s) => s !== item &&
      (s.classList.contains('sort-block') || s.classList.contains('sort-curve')));
    return siblings.filter((s) => { const r = s.getBoundingClientRect(); return r.top + r.height / 2 < y; }).length;
  }
}
