// Where the properties panel and the timeline go on the screen in use. On a desk (a mouse or
// desk tablet, a window 1000 px wide or more) the panel sits beside the paper and the Panel
// button hides or shows it; on a touch tablet or a narrower window it is a drawer that slides
// over the paper, opened by the Panel button, closed by a tap outside it or Escape; a phone (a
// side under 600 px) gets the same drawer and the timeline as its transport line only.
// The timeline's rows fold away (button or T); both choices are remembered per kind of layout.

const PANEL_KEY = 'inkbetween.panel';
/// Fields whose keys the shortcut table leaves alone (commands.js): Escape there is the drawer's.
const TYPING = 'input:not([type="range"]):not([type="checkbox"]):not([type="color"]):not([type="button"]), select, textarea';
const TIMELINE_KEY = 'inkbetween.timeline';

/// 'desk', 'tablet' or 'phone' for a viewport of `width` × `height` CSS px; `coarse`: the main
/// pointer is a finger (a touch screen), as on a tablet held in the hand.
export function layoutFor({ width, height, coarse }) {
  if (Math.min(width, height) < 600) return 'phone';
  if (coarse || width < 1000) return 'tablet';
  return 'desk';
}

/// Whether the timeline's rows show by default: on a desk yes; on a tablet or phone the paper
/// needs the height (the transport line with play and the scrub bar stays).
export function timelineOpenByDefault(layout) { return layout === 'desk'; }

export class Layout {
  constructor(body, { panel, panelButton, timelineButton, scrim, storage = globalThis.localStorage }) {
    this.body = body;
    this.panel = panel;
    this.panelButton = panelButton;
    this.timelineButton = timelineButton;
    this.scrim = scrim;
    this.storage = storage;
    this.drawerOpen = false;
    this.onChange = null;  // called after the paper's room changed (the canvas follows by itself)
  }

  bind() {
    this.coarse = matchMedia('(pointer: coarse)');
    const apply = () => this.apply();
    addEventListener('resize', apply);
    this.coarse.addEventListener?.('change', apply);
    this.panelButton.addEventListener('click', () => this.togglePanel());
    this.timelineButton.addEventListener('click', () => this.toggleTimeline());
    // A tap outside the drawer (on the scrim over the paper) closes it and draws nothing.
    this.scrim.addEventListener('pointerdown', (e) => { e.preventDefault(); this.closeDrawer(); });
    // Escape in a field of the drawer closes it too (the shortcut table leaves typing alone).
    this.panel.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && e.target.matches(TYPING) && this.closeDrawer()) e.target.blur();
    });
    this.apply();
  }

  get kind() { return this.body.dataset.layout; }

  apply() {
    const kind = layoutFor({ width: innerWidth, height: innerHeight, coarse: this.coarse.matches });
    if (kind !== this.body.dataset.layout) {
      this.body.dataset.layout = kind;
      this.body.toggleAttribute('data-drawer', kind !== 'desk');  // the styles' switch (layout.css)
      this.drawerOpen = false;
    }
    this.#show();
  }

  /// Desk: hides or shows the panel beside the paper (remembered). Tablet, phone: the drawer.
  togglePanel() {
    if (this.kind === 'desk') this.#remember(PANEL_KEY, !this.#panelDocked());
    else this.drawerOpen = !this.drawerOpen;
    this.#show();
  }

  /// Closes an open drawer; true when there was one to close (Escape closes it first).
  closeDrawer() {
    if (!this.drawerOpen) return false;
    this.drawerOpen = false;
    this.#show();
    return true;
  }

  toggleTimeline() {
    this.#remember(TIMELINE_KEY, !this.timelineOpen());
    this.#show();
  }

  timelineOpen() {
    const chosen = this.#read(TIMELINE_KEY)[this.kind];
    return typeof chosen === 'boolean' ? chosen : timelineOpenByDefault(this.kind);
  }

  /// What the layout is now (automation and tests).
  state() {
    return { layout: this.kind, panel: this.body.dataset.panel, timeline: this.body.dataset.timeline };
  }

  #panelDocked() {
    const chosen = this.#read(PANEL_KEY).desk;
    return typeof chosen === 'boolean' ? chosen : true;
  }

  #show() {
    const open = this.kind === 'desk' ? this.#panelDocked() : this.drawerOpen;
    this.body.dataset.panel = open ? 'open' : 'closed';
    this.body.dataset.timeline = this.timelineOpen() ? 'open' : 'closed';
    this.panelButton.setAttribute('aria-expanded', String(open));
    this.timelineButton.setAttribute('aria-expanded', this.body.dataset.timeline === 'open' ? 'true' : 'false');
    this.onChange?.();
  }

  #read(key) {
    try {
      const v = JSON.parse(this.storage?.getItem(key) ?? '{}');
      return v && typeof v === 'object' ? v : {};
    } catch { return {}; }
  }

  /// Remembers `value` for the layout in use (a phone's choice is not a desk's).
  #remember(key, value) {
    const all = this.#read(key);
    all[key === PANEL_KEY ? 'desk' : this.kind] = value;
    try { this.storage?.setItem(key, JSON.stringify(all)); } catch { /* private mode: this session only */ }
  }
}
