// The Gas section (dissertation chapter 9, docs/gas.md "In the studio"): New phenomenon; for the
// phenomenon in view (the selected phenomenon model, or the timeline instance's) its three path
// parts, each with Draw (the pen draws into it in the extreme at the model's sliders) and Clear;
// emission Rate or Count and every number of its settings as inputs with the core's ranges;
// the project's models as ticks (particle, speedline, after physics); outlines Each or Common,
// align to flow, physics on or off; and its particle count at the playhead, or why it draws
// nothing. Every change is the core's call with the file's field names; a refusal shows the
// core's reason and changes nothing.
import { $, el, fmt, setText, Watch } from './dom.js';
import { componentChoices, drawHint, GAS_GROUPS, GAS_LISTS, gasInView, gasStatusText, numberPatch, tickPatch, typedNumber } from './gas_text.js';

const inputId = (f) => `gas-${f.physics ? 'physics-' : ''}${f.field}`;

export class GasPanel {
  constructor(studio, animator) {
    this.studio = studio;
    this.core = studio.core;
    this.animator = animator;
    this.watch = new Watch();
    this.countWatch = new Watch();
    this.view = null;      // {modelId, instanceId} of the phenomenon shown, or null
    this.info = null;      // its gasInfo
    this.settings = null;  // its settings (the file's "gas" object)
  }

  bind() {
    $('gas-new').addEventListener('click', () => this.newPhenomenon());
    const rules = typeof this.core.gasRules === 'function' ? this.core.gasRules() : [];
    const rule = (f) => rules.find((r) => r.field === f.field && r.physics === Boolean(f.physics));
    $('gas-numbers').replaceChildren(...GAS_GROUPS.map((group) => el('div', { class: 'gas-group' },
      el('h3', {}, group.title),
      group.title === 'Physics' ? this.#tick('gas-physics-enabled', 'physics on', 'At the end of its path a particle falls and bounces on the ground line',
        (on) => this.setSettings({ physics: { enabled: on } })) : '',
      el('div', { class: 'point-form' }, ...group.fields.map((f) => this.#numberInput(f, rule(f)))))));
    $('gas-emission').addEventListener('change', (e) => this.setSettings({ emission: e.target.value }));
    $('gas-outlines').addEventListener('change', (e) => this.setSettings({ outlines: e.target.value }));
    $('gas-align').addEventListener('change', (e) => this.setSettings({ alignToFlow: e.target.checked }));
    $('gas-replace').addEventListener('change', (e) => this.setSettings({ replaceFinished: e.target.checked }));
  }

  /// A new phenomenon (its model, path parts, age channel, rest extreme and an instance); the
  /// paper shows its rest extreme with Boundary A the current part. Its id, or '' when refused.
  newPhenomenon() {
    const r = this.core.newPhenomenon();
    if (!this.studio.report(r, 'No phenomenon was made: ')) return '';
    const added = this.core.sceneInfo().instances.find((i) => i.modelId === r.value);
    if (added) this.core.setTimelineInstance(added.id);
    this.studio.status.info(`New phenomenon. ${drawHint('boundaryA')} Then Draw Boundary B beside it.`);
    this.studio.requestFrame();
    return r.value;
  }

  /// The pen draws into the path part of `role` ("boundaryA", "boundaryB", "acceleration").
  drawPart(role) {
    if (!this.view) return false;
    const ok = this.studio.report(this.core.drawGasPart(this.view.modelId, role));
    if (ok) this.studio.status.info(drawHint(role));
    this.studio.requestFrame();
    return ok;
  }

  clearPart(role) {
    if (!this.view) return false;
    const ok = this.studio.report(this.core.clearGasPart(this.view.modelId, role), 'Nothing was cleared: ');
    this.studio.requestFrame();
    return ok;
  }

  /// Any of the "gas" object's fields ({rate: 30}, {physics: {bounce: 0.5}}, {components: [...]}).
  setSettings(patch) {
    if (!this.view) return false;
    const ok = this.studio.report(this.core.setGasSettings(this.view.modelId, JSON.stringify(patch)), 'The phenomenon stays as it was: ');
    if (!ok) this.#showSettings();
    this.studio.requestFrame();
    return ok;
  }

  /// Ticks model `id` in `list` ("components", "speedlines", "afterPhysics") or unticks it.
  setComponent(list, id, on) {
    if (!this.settings) return false;
    return this.setSettings(tickPatch(this.settings, list, id, on));
  }

  refresh(state) {
    const doc = state.document;
    if (!doc) return;
    const selected = state.selection?.selectedModel, shown = state.selection?.timelineInstance;
    const revision = this.core.documentRevision();
    if (this.watch.changed([doc.models, doc.scene, selected, shown, revision, state.selection?.currentPart])) {
      // The model list carries the phenomenon flag (the snapshot's models do not).
      this.view = gasInView(this.core.models(), doc.scene.instances, selected, shown);
      this.#readInfo();
      this.#show(doc, state.selection?.currentPart);
      this.countWatch.last = null;
    }
    if (this.view && this.countWatch.changed([state.playhead?.frame])) {
      this.#readInfo();
      setText($('gas-status'), gasStatusText(this.info));
    }
  }

  #readInfo() {
    const r = this.view ? this.core.gasInfo(this.view.modelId) : { ok: false };
    this.info = r.ok ? r.value : null;
    if (!this.info) this.view = null;
    this.settings = this.info ? JSON.parse(this.info.settings) : null;
  }

  #show(doc, currentPart) {
    $('gas-fields').hidden = !this.info;
    $('gas-none').hidden = Boolean(this.info);
    setText($('gas-name'), this.info ? this.info.name : '');
    if (!this.info) return;
    setText($('gas-status'), gasStatusText(this.info));
    $('gas-parts').replaceChildren(...this.info.parts.map((p) => el('li', {
      testid: `gas-part-${p.role}`, 'aria-selected': String(Boolean(p.partId) && p.partId === currentPart && doc.models.some((m) => m.id === this.view.modelId)),
    }, el('span', { class: 'name' }, p.name || p.role), el('span', { class: 'count', testid: `gas-part-count-${p.role}` }, `${p.curves}`),
    el('button', { class: 'mini', testid: `gas-draw-${p.role}`, title: 'Draw it with the pen in the extreme shown', onclick: () => this.drawPart(p.role) }, 'Draw'),
    el('button', { class: 'mini', testid: `gas-clear-${p.role}`, title: 'Take its curves out of every extreme, to draw it again', disabled: p.curves === 0,
      onclick: () => this.clearPart(p.role) }, 'Clear'))));
    this.#showComponents(doc);
    this.#showSettings();
  }

  #showComponents(doc) {
    const choices = componentChoices(this.core.models(), this.view.modelId);
    const head = el('tr', {}, el('th', {}, 'model'), ...GAS_LISTS.map((l) => el('th', { title: l.title }, l.label)));
    const rows = choices.map((m) => el('tr', { testid: `gas-component-${m.id}` }, el('td', {}, m.name),
      ...GAS_LISTS.map((l) => el('td', {}, el('input', { type: 'checkbox', testid: `gas-${l.list}-${m.id}`, 'aria-label': `${m.name}: ${l.label}`,
        title: l.title, onchange: (e) => this.setComponent(l.list, m.id, e.target.checked) })))));
    $('gas-components').replaceChildren(head, ...rows);
    $('gas-components-none').hidden = choices.length > 0;
  }

  #showSettings() {
    const s = this.settings;
    if (!s) return;
    for (const group of GAS_GROUPS) {
      for (const f of group.fields) {
        const input = $(inputId(f));
        const v = f.physics ? s.physics[f.field] : s[f.field];
        if (input && document.activeElement !== input) input.value = fmt(v, 4);
      }
    }
    $('gas-emission').value = s.emission;
    $('gas-outlines').value = s.outlines;
    $('gas-align').checked = s.alignToFlow;
    $('gas-replace').checked = s.replaceFinished;
    $('gas-physics-enabled').checked = s.physics.enabled;
    for (const l of GAS_LISTS) {
      for (const box of document.querySelectorAll(`input[data-testid^="gas-${l.list}-"]`)) {
        box.checked = (s[l.list] ?? []).includes(box.dataset.testid.slice(`gas-${l.list}-`.length));
      }
    }
  }

  #numberInput(f, rule) {
    const input = el('input', { type: 'number', testid: inputId(f), 'aria-label': f.title, step: rule ? String(rule.step) : 'any',
      ...(rule ? { min: String(rule.lo), max: String(rule.hi) } : {}),
      onkeydown: (e) => { if (e.key === 'Enter') e.target.blur(); },
      onchange: (e) => {
        const v = typedNumber(e.target.value);
        if (v === null) { this.studio.status.error(`${f.label}: type a number.`); this.#showSettings(); return; }
        this.setSettings(numberPatch(f.field, f.physics, v));
      } });
    const range = rule ? ` (${fmt(rule.lo, 4)} to ${fmt(rule.hi, 4)})` : '';
    return el('label', { title: `${f.title}${range}` }, el('span', {}, f.label), input);
  }

  #tick(testid, label, title, onChange) {
    return el('label', { class: 'row check', title }, el('input', { type: 'checkbox', testid, onchange: (e) => onChange(e.target.checked) }),
      el('span', {}, label));
  }
}
