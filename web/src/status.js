// The message line at the bottom of the window: short notices fade, errors stay until the
// next message or a click, so a refused file's reason can be read.
export class StatusLine {
  constructor(element) {
    this.el = element;
    this.timer = 0;
    this.el.addEventListener('click', () => this.clear());
  }

  info(text) { this.#show(text, 'info'); this.timer = setTimeout(() => this.clear(), 4000); }
  error(text) { this.#show(text, 'error'); }

  clear() {
    clearTimeout(this.timer);
    this.el.textContent = '';
    this.el.dataset.kind = '';
  }

  get text() { return this.el.textContent; }
  get kind() { return this.el.dataset.kind || ''; }

  #show(text, kind) {
    clearTimeout(this.timer);
    this.el.textContent = text;
    this.el.dataset.kind = kind;
  }
}
