// What the animator is told about the autosave: a note in the status bar, kept while it holds,
// when this tab does not write the autosave (another tab holds it, or took it), with "Take
// over"; and an error in the status line when a write fails.
export class AutosaveNotice {
  /// `el`: the status bar's autosave note (data-testid autosave-state); `status`: the status line.
  constructor(el, status) {
    this.el = el;
    this.status = status;
    this.autosave = null;  // set by bind()
  }

  bind(autosave) { this.autosave = autosave; }

  /// Autosave's report(state, error?).
  show(state, error) {
    if (state === 'failed') {
      const why = error?.name === 'QuotaExceededError' ? 'the browser’s storage is full' : (error?.message || error?.name || 'the browser refused the write');
      this.status.error(`Autosave failed: ${why}. Your latest changes are not kept in this browser; save the project to a file (Ctrl+S).`);
      return;
    }
    if (state === 'working') { this.status.info('Autosave works again: the drawing is kept in this browser.'); return; }
    if (!this.el) return;
    this.el.dataset.state = state;
    if (state === 'owner') {
      this.el.hidden = true;
      this.el.replaceChildren();
      return;
    }
    const text = state === 'taken'
      ? 'Another tab of Inkbetween took over the autosave: what you do here is no longer autosaved.'
      : 'Another tab of Inkbetween holds the autosave: what you do here is not autosaved.';
    const button = Object.assign(document.createElement('button'), {
      type: 'button', className: 'mini wide', textContent: 'Take over',
      title: 'Autosave this tab’s drawing instead: it replaces what the other tab autosaved, and that tab stops autosaving',
    });
    button.dataset.testid = 'autosave-take-over';
    button.addEventListener('click', () => this.autosave?.takeOver());
    this.el.replaceChildren(Object.assign(document.createElement('span'), { textContent: `${text} ` }), button);
    this.el.hidden = false;
  }
}
