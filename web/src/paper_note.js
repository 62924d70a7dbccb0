// A short note on the paper about what an edit did there that the animator did not ask for by
// name: drawing on an in-between made an extreme ("New extreme 3 at Y 30°, X 0°"; the core's
// Studio::note). Shown for a few seconds over the paper and in the status line.
import { $, Watch } from './dom.js';

const SHOWN_MS = 4000;

export class PaperNote {
  constructor(status) {
    this.status = status;
    this.watch = new Watch();
    this.count = null;  // the core's note count when the page started: older notes are not news
    this.timer = 0;
  }

  refresh(state) {
    const { note, noteCount } = state.tools;
    if (!this.watch.changed([noteCount, note])) return;
    const fresh = this.count !== null && noteCount > this.count;
    this.count = noteCount;
    const box = $('paper-note');
    if (!note) box.hidden = true;  // undone: what it said no longer holds
    if (!fresh || !note) return;
    box.textContent = `${note}.`;
    box.hidden = false;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => { box.hidden = true; }, SHOWN_MS);
    this.status.info(`${note}: the in-between you edited is an extreme now (Undo takes both back).`);
  }
}
