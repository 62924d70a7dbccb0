// File menu: New, Open (picker and drag-and-drop), Save (File System Access API where there
// is one, else a download), and the examples shipped in public/examples/.
export const EXAMPLES = [
  { title: 'Bouncing ball (extremes)', url: 'examples/bouncing-ball.inkbetween.json' },
  { title: 'House: four extremes, camera orbit', url: 'examples/house.inkbetween.json' },
  { title: 'Head turning to profile', url: 'examples/head.inkbetween.json' },
  { title: 'Butterfly: paint and air brushes, wings flapping', url: 'examples/butterfly.inkbetween.json' },
  { title: 'Hand turning over (skeleton, fingers in front of and behind the palm)', url: 'examples/hand.inkbetween.json' },
  { title: 'Runner: skeleton, far limbs behind the body', url: 'examples/runner.inkbetween.json' },
];

const kept = () => ({ ok: false, error: 'the open project was kept' });

export function saveFileName(name) { return `${name || 'untitled'}.inkbetween.json`; }

export class ProjectFiles {
  constructor(studio, fileInput) {
    this.studio = studio;
    this.fileInput = fileInput;
    fileInput.addEventListener('change', async () => {
      const file = fileInput.files?.[0];
      fileInput.value = '';
      if (file) await this.openFile(file);
    });
  }

  chooseFile() { this.fileInput.click(); }

  /// Opens a file the animator chose or dropped, asking first when the open project holds work.
  async openFile(file) {
    if (!this.studio.mayReplace(`Open “${file.name}”`)) return kept();
    const text = await file.text();
    return this.studio.open(text, file.name);
  }

  /// Opens an example; `ask` false for scripts (window.inkbetween), which answer no dialogs.
  async openExample(url, { ask = true } = {}) {
    const title = EXAMPLES.find((e) => e.url === url)?.title ?? url;
    if (ask && !this.studio.mayReplace(`Open the example “${title}”`)) return kept();
    const res = await fetch(url);
    if (!res.ok) {
      this.studio.status.error(`The example ${url} could not be fetched (${res.status}).`);
      return { ok: false, error: `HTTP ${res.status}` };
    }
    return this.studio.open(await res.text(), url.split('/').pop());
  }

  async save() {
    const text = this.studio.projectText();
    const name = saveFileName(this.studio.name);
    if (typeof window.showSaveFilePicker === 'function') {
      try {
        const handle = await window.showSaveFilePicker({
          suggestedName: name,
          types: [{ description: 'Inkbetween project', accept: { 'application/json': ['.json'] } }],
        });
        const out = await handle.createWritable();
        await out.write(text);
        await out.close();
        this.studio.status.info(`Saved ${handle.name}`);
        return;
      } catch (e) {
        if (e?.name === 'AbortError') return;
        console.warn('showSaveFilePicker failed, downloading instead', e);
      }
    }
    const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
    const a = Object.assign(document.createElement('a'), { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
    this.studio.status.info(`Saved ${name}`);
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
