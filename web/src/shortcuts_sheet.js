// The ? sheet: every shortcut and gesture, drawn from the one table in shortcuts.js, so what it
// lists is exactly what the keys do. A modal dialog; Escape or Close puts it away.
import { el } from './dom.js';
import { shortcutSections } from './shortcuts.js';

export class ShortcutsSheet {
  /// `dialog`: the page's <dialog data-testid="shortcuts-sheet">.
  constructor(dialog) {
    this.dialog = dialog;
  }

  bind(openButton) {
    openButton?.addEventListener('click', () => this.toggle());
    this.dialog.addEventListener('click', (e) => { if (e.target === this.dialog) this.dialog.close(); });  // the backdrop
  }

  get open() { return this.dialog.open; }

  toggle() {
    if (this.dialog.open) { this.dialog.close(); return; }
    this.#fill();
    this.dialog.showModal();
  }

  #fill() {
    const sections = shortcutSections().map((s) => el('section', { class: 'sheet-section' },
      el('h3', {}, s.name),
      el('table', {}, el('tbody', {}, ...s.rows.map((r) => el('tr', {},
        el('th', { scope: 'row' }, ...r.keys.split(/(?<=\S)(\s\/\s|,\s|\sor\s)(?=\S)/).map((part, i) => (i % 2 ? part : el('kbd', {}, part)))),
        el('td', {}, r.what)))))));
    const close = el('button', { testid: 'shortcuts-close', onclick: () => this.dialog.close() }, 'Close');
    this.dialog.replaceChildren(el('h2', {}, 'Shortcuts'), el('div', { class: 'sheet-grid' }, ...sections),
      el('div', { class: 'buttons' }, close));
  }
}
