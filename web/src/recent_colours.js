// The row of recent colours in the Brush section: the last colours drawn with or taken by the
// eyedropper, newest first, each once; a click paints the next strokes with it. Remembered by
// the browser (localStorage), as the brush is.
import { FLAG_ERASER_END } from './records.js';

const KEY = 'inkbetween.recentColours';
export const MAX_RECENT_COLOURS = 8;

/// `list` with `hex` put first (once; '#RRGGBB' and '#rrggbb' are one colour), at most 8 long.
export function withRecentColour(list, hex) {
  const c = String(hex).trim().toLowerCase();
  if (!/^#[0-9a-f]{6}$/.test(c)) return list;
  return [c, ...list.filter((x) => x !== c)].slice(0, MAX_RECENT_COLOURS);
}

export function readRecentColours(storage = globalThis.localStorage) {
  try {
    const v = JSON.parse(storage.getItem(KEY) ?? '[]');
    return Array.isArray(v) ? v.reduceRight((list, c) => withRecentColour(list, c), []) : [];
  } catch { return []; }
}

export class RecentColours {
  /// `row` holds the swatches; `panels.setBrush` takes a chosen one.
  constructor(row, panels) {
    this.row = row;
    this.panels = panels;
    this.colours = readRecentColours();
    this.shownBrush = null;
  }

  /// A stroke drawn by the pen tool (not the pen's eraser end) where it can draw adds its colour.
  bind(router, core) {
    router.onStrokeEnd = ({ flags }) => {
      if (!(flags & FLAG_ERASER_END) && this.panels.tool === 'pen' && core.canDraw()) this.add(this.panels.brush.color);
    };
    this.row.addEventListener('click', (e) => {
      const hex = e.target.closest('[data-colour]')?.dataset.colour;
      if (!hex) return;
      this.panels.setBrush({ color: hex });
      this.#mark();  // at once: the animator sees which swatch is the brush's before the next frame
    });
    this.#render();
  }

  add(hex) {
    const next = withRecentColour(this.colours, hex);
    if (next.join() === this.colours.join()) return;
    this.colours = next;
    try { localStorage.setItem(KEY, JSON.stringify(next)); } catch { /* private mode */ }
    this.#render();
  }

  /// Marks the swatch of the brush's colour when the brush changed.
  refresh() {
    if (this.shownBrush === this.panels.brush) return;
    this.shownBrush = this.panels.brush;
    this.#mark();
  }

  #render() {
    this.row.replaceChildren(...this.colours.map((hex, i) => {
      const b = Object.assign(document.createElement('button'), { type: 'button', className: 'swatch', title: hex });
      b.dataset.testid = `recent-colour-${i}`;
      b.dataset.colour = hex;
      b.style.background = hex;
      b.setAttribute('aria-label', `Recent colour ${hex}`);
      return b;
    }));
    this.row.dataset.count = String(this.colours.length);
    this.#mark();
  }

  #mark() {
    const now = String(this.panels.brush.color).toLowerCase();
    for (const b of this.row.children) b.setAttribute('aria-pressed', String(b.dataset.colour === now));
  }
}
