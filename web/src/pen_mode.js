// Pen mode's switch in the top bar and its memory in the browser: whether touch may draw, and
// whether a pen was ever seen here (after that, pen mode is the animator's to switch). The
// rule itself is the pointer router's (pointer_router.js).
const KEY = 'inkbetween.penMode';

/// {penMode, penSeen} as this browser remembers them (both false on a first visit).
export function readPenMode(storage = globalThis.localStorage) {
  try {
    const v = JSON.parse(storage.getItem(KEY) ?? '{}') ?? {};
    return { penMode: v.penMode === true, penSeen: v.penSeen === true };
  } catch { return { penMode: false, penSeen: false }; }
}

export function writePenMode({ penMode, penSeen }, storage = globalThis.localStorage) {
  try { storage.setItem(KEY, JSON.stringify({ penMode: Boolean(penMode), penSeen: Boolean(penSeen) })); } catch { /* private mode */ }
}

export class PenModeSwitch {
  /// `router` decides; `button` shows it (aria-pressed) and switches it; `status` says so.
  constructor(router, button, status) {
    this.router = router;
    this.button = button;
    this.status = status;
  }

  bind() {
    this.button.addEventListener('click', () => this.set(!this.router.penMode));
    this.router.onPenModeChanged = () => {
      this.#show();
      if (this.status.kind === 'error') return;  // an error waiting to be read stays
      this.status.info('Pen detected: pen mode is on, so only the pen draws and a finger pans (Pen mode in the top bar switches it off).');
    };
    this.#show();
  }

  set(on) {
    this.router.setPenMode(on);
    this.#show();
    this.status.info(on ? 'Pen mode on: only the pen draws; one finger pans, two pan and zoom.'
      : 'Pen mode off: a finger draws; two fingers pan and zoom.');
    return this.router.penMode;
  }

  #show() {
    this.button.setAttribute('aria-pressed', String(this.router.penMode));
    writePenMode(this.router);
  }
}
