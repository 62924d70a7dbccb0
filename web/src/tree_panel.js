// The Trees section (dissertation chapter 8, docs/trees.md): Add tree from a preset; for the
// tree in view (the selected tree model, or the timeline instance's tree) its rules as text
// with Apply (a refusal shows "line L, column C: message" and puts the caret there), seed,
// depth, open values, foliage level, widths and foliage size; its level of detail and wind at
// the current frame, each a slider with a key button (keys of the tree's instance, as the
// timeline's rows set them); its counts and the repository's. Every change is the core's call;
// a refusal shows the core's reason and changes nothing.
import { $, el, fmt, setText, Watch } from './dom.js';
import { caretOffset, countsText, keyedText, repositoryText, ruleErrorText, TREE_KEYED, treeInView } from './tree_text.js';

/// The number fields of the tree's look: field id, setTreeSettings name, treeInfo name.
const SETTINGS = [
  ['tree-seed', 'seed'], ['tree-depth', 'depth'], ['tree-foliage-order', 'foliageOrder'],
  ['tree-trunk-width', 'trunkWidth'], ['tree-tip-width', 'tipWidth'], ['tree-foliage-scale', 'foliageScale'],
];

export class TreePanel {
  constructor(studio, animator) {
    this.studio = studio;
    this.core = studio.core;
    this.animator = animator;
    this.watch = new Watch();
    this.valuesWatch = new Watch();
    this.view = null;      // {modelId, instanceId} of the tree shown, or null
    this.info = null;      // its treeInfo
    this.rulesShown = '';  // the rules the textarea was last given (an edit since is the animator's)
  }

  bind() {
    const presets = this.#presets();
    $('tree-preset-add').replaceChildren(...presets.map((p) => el('option', { value: p.id }, p.name)));
    $('tree-add').disabled = presets.length === 0;
    $('tree-add').addEventListener('click', () => this.addTree($('tree-preset-add').value));
    $('tree-rules-apply').addEventListener('click', () => this.applyRules($('tree-rules').value));
    $('tree-rules-revert').addEventListener('click', () => this.#showRules(this.info?.rules ?? '', { force: true }));
    $('tree-rules').addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) { e.preventDefault(); this.applyRules(e.target.value); }
    });
    $('tree-new-seed').addEventListener('click', () => this.newSeed());
    for (const [id, name] of SETTINGS) {
      $(id).addEventListener('change', (e) => this.#typed(name, e.target));
      $(id).addEventListener('keydown', (e) => { if (e.key === 'Enter') e.target.blur(); });
    }
    $('tree-keyed').replaceChildren(...TREE_KEYED.map((row) => this.#keyedRow(row)));
  }

  /// Adds a tree of preset `presetId` (a model and an instance standing on the paper's centre);
  /// it becomes the model selected and the camera view shows it. The model's id, or '' when
  /// refused.
  addTree(presetId) {
    const r = this.core.addTree(String(presetId));
    if (!this.studio.report(r, 'No tree was added: ')) return '';
    this.core.selectModel(r.value);
    const added = this.core.sceneInfo().instances.find((i) => i.modelId === r.value);
    if (added) this.core.setTimelineInstance(added.id);
    // A tree has no extremes to draw on the paper: it is seen through the camera.
    this.animator.goToFrame(this.animator.frame);
    this.studio.status.info('New tree: its rules and look are in the Trees section. Draw a branch as a model and mark it Branch (Models → Tree repository) to draw it with your branches.');
    this.studio.requestFrame();
    return r.value;
  }

  /// Applies rule text to the tree shown. A refusal keeps the tree's last good rules, shows
  /// where the text is wrong and puts the caret there; returns the core's answer ({ok} or
  /// {ok: false, error, line, column}).
  applyRules(text) {
    if (!this.view) return { ok: false, error: 'no tree is selected' };
    const r = this.core.setTreeRules(this.view.modelId, String(text));
    const box = $('tree-rules-error');
    if (r.ok) {
      box.hidden = true;
      box.textContent = '';
      $('tree-rules').removeAttribute('aria-invalid');
      this.rulesShown = String(text);
      this.studio.status.info('Rules applied: the tree grew again.');
    } else {
      const message = ruleErrorText(r);
      box.textContent = message;
      box.hidden = false;
      const area = $('tree-rules');
      area.setAttribute('aria-invalid', 'true');
      area.focus();
      const at = caretOffset(area.value, r.line, r.column);
      area.setSelectionRange(at, at);
      this.studio.status.error(`The rules were not applied (the tree keeps its last rules): ${message}`);
    }
    this.studio.requestFrame();
    return r;
  }

  /// Any subset of the tree's settings ({seed, depth, foliageOrder, trunkWidth, ...}).
  setSettings(settings) {
    if (!this.view) return false;
    const ok = this.studio.report(this.core.setTreeSettings(this.view.modelId, settings), 'The tree stays as it was: ');
    this.studio.requestFrame();
    return ok;
  }

  newSeed() {
    if (!this.view) return null;
    const r = this.core.newTreeSeed(this.view.modelId);
    this.studio.report(r);
    this.studio.requestFrame();
    return r.ok ? r.value : null;
  }

  /// Sets a keyed setting of the tree's instance at the current frame: a key when the property
  /// is animated or `key` is asked for, else the instance's own value.
  setKeyed(property, value, { key = false } = {}) {
    if (!this.view?.instanceId) {
      this.studio.status.error('This tree has no instance in the scene to key: add one (+ Instance in the timeline).');
      return false;
    }
    return this.animator.setValue(this.view.instanceId, property, value, { key });
  }

  /// The tree in view: its fields when the document or the selection moved, its keyed values
  /// when the frame did.
  refresh(state) {
    const doc = state.document;
    if (!doc) return;
    const selected = state.selection.selectedModel, shown = state.selection.timelineInstance;
    // A tree's rules and look are not in the snapshot's model list: the document's revision says
    // when they may have changed.
    if (this.watch.changed([doc.models, doc.scene, selected, shown, this.core.documentRevision()])) {
      this.view = treeInView(doc.models, doc.scene.instances, selected, shown);
      const r = this.view ? this.core.treeInfo(this.view.modelId) : { ok: false };
      this.info = r.ok ? r.value : null;
      if (!this.info) this.view = null;
      this.#showTree(doc);
      this.valuesWatch.last = null;
    }
    if (this.view && this.valuesWatch.changed([state.atFrame, doc.timeline, this.view.instanceId])) this.#showKeyed();
  }

  #showTree(doc) {
    $('tree-fields').hidden = !this.info;
    const model = this.view && doc.models.find((m) => m.id === this.view.modelId);
    setText($('tree-name'), model ? model.name : '');
    $('tree-none').hidden = Boolean(this.info);
    if (!this.info) return;
    const info = this.info;
    const preset = this.#presets().find((p) => p.id === info.preset);
    setText($('tree-preset'), preset ? `From the preset ${preset.name}` : 'Own rules (no preset)');
    const revertTo = preset?.source;
    $('tree-rules-preset').hidden = !revertTo;
    $('tree-rules-preset').onclick = () => { this.#showRules(revertTo, { force: true }); this.applyRules(revertTo); };
    this.#showRules(info.rules);
    for (const [id, name] of SETTINGS) {
      if (document.activeElement !== $(id)) $(id).value = this.#shown(name);
    }
    this.#showOpenValues(info.open ?? []);
    setText($('tree-counts'), info.problem ? `It does not grow: ${info.problem}` : countsText(info));
    const repo = repositoryText(info);
    setText($('tree-repository'), repo.line);
    setText($('tree-sticks'), repo.note);
    $('tree-sticks').hidden = !repo.note;
    setText($('tree-instance'), this.view.instanceId ? `${this.view.instanceId} · frame ${this.animator.frame ?? ''}` : '');
    $('tree-keyed-hint').hidden = Boolean(this.view.instanceId);
  }

  /// The rules into the textarea, unless the animator has edited them since they were shown
  /// (their edit stays until Apply or Revert) or `force`.
  #showRules(rules, { force = false } = {}) {
    const area = $('tree-rules');
    const edited = area.value !== this.rulesShown;
    if (force || !edited || this.rulesFor !== this.view?.modelId) {
      area.value = rules;
      this.rulesShown = rules;
      $('tree-rules-error').hidden = true;
      area.removeAttribute('aria-invalid');
    }
    this.rulesFor = this.view?.modelId;
  }

  #showOpenValues(open) {
    $('tree-open').replaceChildren(...open.map(({ name, value }) => el('label', { title: `The open value ${name} the rules read` },
      el('span', {}, name),
      el('input', { type: 'number', step: 'any', value: fmt(value, 3), testid: `tree-open-${name}`, 'aria-label': `Open value ${name}`,
        onchange: (e) => {
          const v = e.target.value.trim() === '' ? NaN : Number(e.target.value);
          if (!Number.isFinite(v)) { this.studio.status.error(`${name}: type a number.`); e.target.value = fmt(value, 3); return; }
          this.setSettings({ open: { [name]: v } });
        } }))));
    $('tree-open').hidden = open.length === 0;
  }

  #keyedRow(row) {
    const name = row.property.replace('tree:', '').replace('.', '-');
    const value = el('span', { class: 'value', testid: `tree-value-${name}` });
    const input = el('input', { type: 'range', min: row.min, max: row.max, step: row.step, testid: `tree-slider-${name}`,
      'aria-label': row.label,
      oninput: (e) => setText(value, keyedText(row, +e.target.value)),
      onchange: (e) => this.setKeyed(row.property, +e.target.value) });
    const key = el('button', { class: 'mini key-button', testid: `tree-key-${name}`, title: 'Set a key at this frame',
      'aria-label': `Key ${row.label} at this frame`, onclick: () => this.setKeyed(row.property, +input.value, { key: true }) }, '◆');
    const label = el('label', { class: 'row tree-keyed' }, el('span', { class: 'name' }, row.label), value, input, key);
    label.show = (v, enabled, keyed) => {
      if (document.activeElement !== input && +input.value !== v) input.value = v;
      setText(value, keyedText(row, v));
      input.disabled = !enabled;
      key.disabled = !enabled;
      label.classList.toggle('animated', keyed);
    };
    label.row = row;
    return label;
  }

  /// Each keyed setting's value at the current frame: the instance's (keyed or its own), else
  /// the tree's at rest.
  #showKeyed() {
    const inst = this.view.instanceId;
    const tracks = this.core.timelineInfo().tracks ?? [];
    for (const label of $('tree-keyed').children) {
      const { row } = label;
      const r = inst ? this.core.propertyValue(inst, row.property) : { ok: false };
      const v = r.ok ? r.value : Number(this.info[row.info]);
      const keyed = Boolean(inst && tracks.some((t) => t.object === inst && t.property === row.property && t.keys.length));
      label.show(v, Boolean(inst), keyed);
    }
    setText($('tree-instance'), inst ? `${inst} · frame ${this.core.currentFrame()}` : '');
  }

  /// A setting as its field shows it: the seed as the core's decimal text (64 bits, more than
  /// a JS number holds), the depth as the rules' own until set.
  #shown(name) {
    const info = this.info;
    if (!info) return '';
    if (name === 'seed') return String(info.seed);
    return fmt(name === 'depth' && info.depth < 0 ? info.rulesDepth : info[name], 3);
  }

  #typed(name, input) {
    const text = input.value.trim();
    const v = name === 'seed' ? (/^\d+$/.test(text) ? text : NaN) : text === '' ? NaN : Number(text);
    if (name === 'seed' ? Number.isNaN(v) : !Number.isFinite(v)) {
      this.studio.status.error(name === 'seed' ? 'The seed is a whole number (0 or more).' : 'Type a number.');
      input.value = this.#shown(name);
      return false;
    }
    const ok = this.setSettings({ [name]: v });
    if (!ok) input.value = this.#shown(name);
    return ok;
  }

  #presets() {
    if (typeof this.core.treePresets !== 'function') return [];
    this.presetList ??= this.core.treePresets();
    return this.presetList;
  }
}
