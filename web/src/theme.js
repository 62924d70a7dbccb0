// Light or dark studio chrome. The paper and the drawing never change colour: only the bars,
// the rail, the panel and the timeline follow the theme. The animator's choice is remembered;
// until there is one the system's preference (prefers-color-scheme) decides.

const KEY = 'inkbetween.theme';

/// 'dark' or 'light': the saved choice when it is one of the two, else the system's.
export function chosenTheme(saved, systemDark) {
  return saved === 'dark' || saved === 'light' ? saved : systemDark ? 'dark' : 'light';
}

export class Theme {
  constructor(root, button, storage = globalThis.localStorage) {
    this.root = root;
    this.button = button;
    this.storage = storage;
  }

  bind() {
    const system = matchMedia('(prefers-color-scheme: dark)');
    this.apply(chosenTheme(this.#saved(), system.matches));
    // Following the system only while the animator has not chosen.
    system.addEventListener?.('change', (e) => { if (!this.#saved()) this.apply(chosenTheme(null, e.matches)); });
    this.button.addEventListener('click', () => this.set(this.theme === 'dark' ? 'light' : 'dark'));
  }

  set(theme) {
    this.apply(theme === 'dark' ? 'dark' : 'light');
    try { this.storage?.setItem(KEY, this.theme); } catch { /* private mode: this session only */ }
  }

  apply(theme) {
    this.theme = theme;
    this.root.dataset.theme = theme;
    this.button.setAttribute('aria-pressed', String(theme === 'dark'));
    this.button.title = theme === 'dark' ? 'Light studio' : 'Dark studio (the paper stays white)';
  }

  #saved() { try { return this.storage?.getItem(KEY); } catch { return null; } }
}
