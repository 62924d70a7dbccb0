// File menu: New, Open (picker and drag-and-drop), Save (in place once the file has a handle,
// through the File System Access API where there is one, else a download), Save As, and the
// examples shipped in public/examples/. Files may be gzip-compressed (.inkbetween.json.gz).
import { projectBytesFor, projectTextOf } from './project_bytes.js';

export const EXAMPLES = [
  { title: 'Bouncing ball: squash and stretch, five bounces', url: 'examples/bouncing-ball.inkbetween.json' },
  { title: 'House: four extremes, camera orbit', url: 'examples/house.inkbetween.json' },
  { title: 'Head turning to profile, both ways', url: 'examples/head.inkbetween.json' },
  { title: 'Butterfly: paint and air brushes, wings flapping', url: 'examples/butterfly.inkbetween.json' },
  { title: 'Hand turning over (skeleton, fingers in front of and behind the palm)', url: 'examples/hand.inkbetween.json' },
  { title: 'Runner: skeleton, far limbs behind the body', url: 'examples/runner.inkbetween.json' },
  { title: 'Airplane: eight views round, flying a circuit (dissertation figs. 3.10-3.11)', url: 'examples/airplane.inkbetween.json' },
  { title: 'Bare tree seen regular, from the side and from above (fig. 8.8)', url: 'examples/trees-bare.inkbetween.json' },
  { title: 'Leafy tree from below and from behind, in wind', url: 'examples/trees-leafy.inkbetween.json' },
  { title: 'Pine and spruce: one skeleton, two levels of foliage detail (fig. 8.11)', url: 'examples/trees-pine-spruce.inkbetween.json' },
  { title: 'Oak with the camera orbiting it (fig. 8.13)', url: 'examples/trees-oak-orbit.inkbetween.json' },
  { title: 'Girl: emotions drawn at the front, turning to profile (fig. 6.4)', url: 'examples/faces-girl.inkbetween.json' },
  { title: 'Boy: five facial parts, one hint, three expressions generated (fig. 6.5)', url: 'examples/faces-boy.inkbetween.json' },
  { title: 'Mixed emotions from emotion groups (fig. 6.2d)', url: 'examples/faces-mixed.inkbetween.json' },
  { title: 'Chimney smoke seen from several angles (fig. 9.4)', url: 'examples/gas-chimney.inkbetween.json' },
  { title: 'Barbecue: fire and smoke (figs. 9.5-9.6)', url: 'examples/gas-barbecue.inkbetween.json' },
  { title: 'Garden hose: water jet, speedlines and foam (fig. 9.7)', url: 'examples/gas-hose.inkbetween.json' },
  { title: 'CARTOON: letters burning, each in its own style (fig. 9.8)', url: 'examples/gas-cartoon.inkbetween.json' },
  { title: 'Head of rounded 3D forms turning, beard painted once (fig. 5.5)', url: 'examples/approx-head.inkbetween.json' },
  { title: 'Airplane of flattened 3D forms, painted (fig. 5.7)', url: 'examples/approx-airplane.inkbetween.json' },
  { title: 'Exotic bird: the wing is paint only (fig. 5.9)', url: 'examples/approx-bird.inkbetween.json' },
  { title: 'Moon painted pointillist, turning (fig. 5.11)', url: 'examples/approx-moon.inkbetween.json' },
];

const kept = () => ({ ok: false, error: 'the open project was kept' });
const FILE_TYPES = [{ description: 'Inkbetween project', accept: { 'application/json': ['.json'], 'application/gzip': ['.gz'] } }];
const hasPicker = () => typeof window.showSaveFilePicker === 'function';

export function saveFileName(name) { return `${name || 'untitled'}.inkbetween.json`; }

export class ProjectFiles {
  constructor(studio, fileInput) {
    this.studio = studio;
    this.fileInput = fileInput;
    // The file Save writes to in place: set by Save As (or the first Save) and by Open through
    // the picker; forgotten by New, the examples and opens without a handle (input, drop).
    this.handle = null;
    fileInput.addEventListener('change', async () => {
      const file = fileInput.files?.[0];
      fileInput.value = '';
      if (file) await this.openFile(file);
    });
  }

  async chooseFile() {
    if (typeof window.showOpenFilePicker !== 'function') return this.fileInput.click();
    let handle;
    try {
      [handle] = await window.showOpenFilePicker({ types: FILE_TYPES });
    } catch (e) {
      if (e?.name === 'AbortError') return kept();
      return this.fileInput.click();
    }
    return this.openFile(await handle.getFile(), handle);
  }

  /// Opens a file the animator chose or dropped, asking first when the open project holds work.
  /// `handle`: where Save writes it back, when the browser gave one.
  async openFile(file, handle = null) {
    if (!this.studio.mayReplace(`Open “${file.name}”`)) return kept();
    let text;
    try {
      text = await projectTextOf(new Uint8Array(await file.arrayBuffer()));
    } catch (e) {
      this.studio.status.error(`“${file.name}” could not be opened: ${e.message}. Your drawing is unchanged.`);
      return { ok: false, error: e.message };
    }
    const r = this.studio.open(text, file.name);
    if (r.ok) this.handle = handle;
    return r;
  }

  /// New and the examples have no file of their own: the next Save asks where.
  forgetFile() { this.handle = null; }

  /// Opens an example; `ask` false for scripts (window.inkbetween), which answer no dialogs.
  async openExample(url, { ask = true } = {}) {
    const title = EXAMPLES.find((e) => e.url === url)?.title ?? url;
    if (ask && !this.studio.mayReplace(`Open the example “${title}”`)) return kept();
    const res = await fetch(url);
    if (!res.ok) {
      this.studio.status.error(`The example ${url} could not be fetched (${res.status}).`);
      return { ok: false, error: `HTTP ${res.status}` };
    }
    const r = this.studio.open(await res.text(), url.split('/').pop());
    if (r.ok) this.forgetFile();
    return r;
  }

  /// Save (Ctrl+S): in place once the project has a file handle, else as Save As does.
  async save() {
    if (this.handle) return this.#write(this.handle);
    return this.saveAs();
  }

  /// Save As (Ctrl+Shift+S): asks where (File System Access), or downloads. A name ending in
  /// .gz is written gzip-compressed.
  async saveAs() {
    const name = saveFileName(this.studio.name);
    if (hasPicker()) {
      let handle;
      try {
        handle = await window.showSaveFilePicker({ suggestedName: name, types: FILE_TYPES });
      } catch (e) {
        if (e?.name === 'AbortError') return { ok: false, error: 'not saved' };
        console.warn('showSaveFilePicker failed, downloading instead', e);
      }
      if (handle) {
        const r = await this.#write(handle);
        if (r.ok) this.handle = handle;
        return r;
      }
    }
    const bytes = await projectBytesFor(this.studio.projectText(), name);
    const url = URL.createObjectURL(new Blob([bytes], { type: 'application/json' }));
    const a = Object.assign(document.createElement('a'), { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
    this.studio.status.info(`Saved ${name}`);
    return { ok: true, name };
  }

  async #write(handle) {
    try {
      const bytes = await projectBytesFor(this.studio.projectText(), handle.name);
      const out = await handle.createWritable();
      await out.write(bytes);
      await out.close();
      this.studio.status.info(`Saved ${handle.name}`);
      return { ok: true, name: handle.name };
    } catch (e) {
      // A full disk or a revoked permission: say so; the project stays open and unchanged.
      const why = e?.name === 'QuotaExceededError' ? 'the disk is full' : (e?.message || String(e));
      this.studio.status.error(`Could not save ${handle.name}: ${why}. Your drawing is still open; try Save As.`);
      return { ok: false, error: why };
    }
  }

  /// Dropping a file anywhere on the page opens it.
  acceptDrops(target, highlight) {
    const hasFiles = (e) => [...(e.dataTransfer?.types ?? [])].includes('Files');
    target.addEventListener('dragover', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      highlight.classList.add('dropping');
    });
    target.addEventListener('dragleave', (e) => {
      if (e.relatedTarget === null) highlight.classList.remove('dropping');
    });
    target.addEventListener('drop', (e) => {
      highlight.classList.remove('dropping');
      const file = e.dataTransfer?.files?.[0];
      if (!file) return;
      e.preventDefault();
      this.openFile(file);
    });
  }
}
