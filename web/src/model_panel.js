// The Models section: the project's 2.5D models (new from the selection or empty, rename,
// delete), the parts of the selected model (add, rename, delete, assign the selection, the
// current part for new curves), its custom channels (add with name, range, default; remove) and
// its facial emotion channels (emotion_channels.js) and its place in the tree repository.
import { $, editInline, el, fmt, Watch } from './dom.js';
import { addEmotionChannel, emotionPartsEditor, showEmotionForm } from './emotion_channels.js';

export class ModelPanel {
  constructor(studio, onChange) {
    this.studio = studio;
    this.core = studio.core;
    this.onChange = onChange;  // after each change the panel makes
    this.watch = new Watch();
  }

  bind() {
    $('model-new').addEventListener('click', () => this.newModel());
    $('model-rename').addEventListener('click', () => {
      const li = document.querySelector('[data-testid="model-list"] [aria-selected="true"] .name');
      const m = this.#model();
      if (li && m) editInline(li, m.name, (name) => this.#act(() => this.#report(this.core.renameModel(m.id, name))));
    });
    $('model-delete').addEventListener('click', () => {
      const m = this.#model();
      if (m && window.confirm(`Delete the model “${m.name}” with its ${m.extremes.length} extremes?`)) {
        this.#act(() => this.#report(this.core.deleteModel(m.id)));
      }
    });
    $('part-add').addEventListener('click', () => {
      const m = this.#model();
      if (!m) return;
      const r = this.core.addPart(m.id, `part ${m.parts.length + 1}`);
      if (this.#report(r)) this.core.setCurrentPart(r.value);
      this.#act(() => r.ok);
    });
    $('part-assign').addEventListener('click', () => {
      const m = this.#model();
      const part = this.core.currentPart();
      if (!m || !part) { this.studio.status.info('Choose a part first (click its name).'); return; }
      if (!this.core.assignSelectionToPart(part).ok) this.studio.status.info('Select curves of the extreme being edited first.');
      this.#act(() => true);
    });
    $('channel-add').addEventListener('click', () => this.#addChannel());
    $('emotion-add').addEventListener('click', () => {
      const m = this.#model();
      if (m) this.#act(() => this.#report(addEmotionChannel(this.core, m)).ok);
    });
    $('model-tree-role').addEventListener('change', (e) => this.setTreeRole(e.target.value));
    $('model-blend').addEventListener('change', (e) => {
      const m = this.#model();
      if (m) this.#act(() => this.#report(this.core.setModelBlend(m.id, e.target.value)));
    });
  }

  /// New model from the selected sketch strokes (they become its first extreme), or empty.
  newModel(name) {
    const fromSelection = this.core.selectionCount() > 0;
    const n = this.core.models().length + 1;
    const r = this.core.createModel(name ?? `model ${n}`, fromSelection);
    if (!this.#report(r, 'The model could not be created: ')) return '';
    const id = r.value;
    this.studio.status.info(fromSelection
      ? 'New model: the selected strokes are its first extreme.'
      : 'New model: draw its first extreme (Create extreme here, then draw).');
    this.#act(() => id);
    return id;
  }

  /// Makes the selected model an element of the tree repository ("branch", "foliage") or not
  /// ("none"); refused for a tree itself.
  setTreeRole(role) {
    const m = this.#model();
    if (!m) return false;
    const ok = this.#act(() => this.#report(this.core.setTreeRole(m.id, String(role)), 'The tree repository stays as it was: '));
    if (ok) this.studio.status.info(role === 'none' ? `“${m.name}” is no longer in the tree repository.`
      : `“${m.name}” is a ${role} of the tree repository: every tree draws with it.`);
    else $('model-tree-role').value = this.core.treeRole(m.id);
    return ok;
  }

  /// The models, and the selected one's parts and channels, when the document or the selection moved.
  refresh(state, changed) {
    const models = state.document.models;
    const selected = state.selection.selectedModel;
    if (!this.watch.changed([models, selected, state.selection.currentPart])) return;
    const m = state.selectedModel();
    $('model-list').replaceChildren(...models.map((x) => el('li', {
      testid: `model-${x.id}`, 'aria-selected': String(x.id === selected), 'data-model-id': x.id,
      onclick: () => { if (x.id !== selected) this.#act(() => this.#report(this.core.selectModel(x.id))); },
    }, el('span', { class: 'name' }, x.name))));
    if (models.length === 0) $('model-list').append(el('li', { class: 'empty' }, 'No models yet'));
    for (const id of ['model-rename', 'model-delete', 'model-blend', 'part-add', 'part-assign', 'channel-add']) $(id).disabled = !m;
    $('model-blend').value = m?.blend ?? 'linear';
    const listed = models.find((x) => x.id === selected);
    $('model-tree-role').value = listed?.treeRole ?? 'none';
    $('model-tree-role').disabled = !m || Boolean(listed?.tree);
    $('model-tree-role').title = listed?.tree ? 'A tree draws with the repository; it cannot be part of it' : '';
    this.#showParts(m, state.selection.currentPart);
    this.#showChannels(m);
    showEmotionForm(m);
  }

  #showParts(m, current) {
    const parts = m?.parts ?? [];
    $('part-list').replaceChildren(...parts.map((p) => {
      const name = el('span', { class: 'name' }, p.name);
      return el('li', {
        testid: `part-${p.id}`, 'aria-selected': String(p.id === current),
        onclick: (e) => { if (e.target.tagName !== 'BUTTON') this.#act(() => this.core.setCurrentPart(p.id === current ? '' : p.id)); },
        ondblclick: () => editInline(name, p.name, (v) => this.#act(() => this.#report(this.core.renamePart(m.id, p.id, v)))),
        title: 'Click: new curves go into this part · double-click: rename',
      }, name, el('span', { class: 'count' }, `${p.curveIds.length}`),
      el('button', { class: 'mini', testid: `part-delete-${p.id}`, title: 'Delete part (its curves stay in the model)',
        onclick: () => this.#act(() => this.#report(this.core.deletePart(m.id, p.id))) }, '×'));
    }));
  }

  #showChannels(m) {
    const custom = (m?.channels ?? []).filter((c) => c.kind === 'custom');
    const partName = (id) => m.parts.find((p) => p.id === id)?.name ?? id;
    $('channel-list').replaceChildren(...custom.map((c) => {
      const name = el('span', { class: 'name' }, c.name);
      const emotion = c.parts?.length > 0;
      const li = el('li', {
        testid: `channel-${c.id}`, title: 'Double-click: rename',
        ondblclick: () => editInline(name, c.name, (v) => this.#act(() => this.#report(this.core.renameChannel(m.id, c.id, v)))),
      }, name,
      el('span', { class: 'count', testid: `channel-range-${c.id}` }, emotion
        ? `0…100 % · ${c.parts.map(partName).join(', ')}`
        : `${fmt(c.min)}…${fmt(c.max)} (${fmt(c.defaultValue)})`));
      if (emotion) {
        li.append(el('button', { class: 'mini', testid: `channel-parts-${c.id}`, title: 'The parts this emotion channel moves',
          onclick: () => {
            const open = li.querySelector('.emotion-edit');
            if (open) return open.remove();
            li.append(emotionPartsEditor(this.core, m, c, (r) => this.#act(() => this.#report(r).ok)));
          } }, 'parts'));
      }
      li.append(el('button', { class: 'mini', testid: `channel-remove-${c.id}`, title: 'Remove channel',
        onclick: () => this.#act(() => this.#report(this.core.removeChannel(m.id, c.id))) }, '×'));
      return li;
    }));
    if (m && custom.length === 0) $('channel-list').append(el('li', { class: 'empty' }, 'None yet'));
  }

  /// A refusal's reason goes to the status line.
  #report(result, prefix = '') { return this.studio.report(result, prefix); }

  #addChannel() {
    const m = this.#model();
    if (!m) return;
    const name = $('channel-name').value.trim() || `channel ${m.channels.length - 1}`;
    const [min, max, def] = ['channel-min', 'channel-max', 'channel-default'].map((id) => Number($(id).value));
    if (![min, max, def].every(Number.isFinite)) {
      this.studio.status.error('A channel needs numbers for min, max and default.');
      return;
    }
    // The core decides what a valid range is (on the file's grid) and says why it refuses.
    const r = this.core.addChannel(m.id, name, min, max, def);
    this.#report(r);
    $('channel-name').value = '';
    this.#act(() => r.ok);
  }

  #model() { return this.core.modelInfo(this.core.selectedModel()); }

  #act(f) {
    const r = f();
    this.onChange();
    this.studio.requestFrame();
    return r;
  }
}
