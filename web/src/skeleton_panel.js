// The Skeleton section (level 2): the bones of the model being edited (or of the timeline's
// instance) as a tree (click selects, double-click renames, a parent picker re-parents, ×
// deletes), the selected bone's length, rest yaw / pitch / roll and joint limits, binding parts
// and curves to it, each binding's second bone and blend zone, Show weights, and the overrides
// of the automatic drawing order (readable, removable, and an add form). Every change is one
// core call; a refusal shows the core's reason in the status line and changes nothing.
import { $, editInline, el, fmt, Watch } from './dom.js';
import { blendKnots, blendZone, boneDepths, overrideText, readNumbers, secondBoneChoices } from './skeleton_text.js';

const REST_FIELDS = { length: 'bone-length', yaw: 'bone-rest-yaw', pitch: 'bone-rest-pitch', roll: 'bone-rest-roll' };
const LIMIT_FIELDS = { minYaw: 'bone-limit-min-yaw', maxYaw: 'bone-limit-max-yaw', minPitch: 'bone-limit-min-pitch',
  maxPitch: 'bone-limit-max-pitch', minRoll: 'bone-limit-min-roll', maxRoll: 'bone-limit-max-roll' };
const FIELD_NAMES = { length: 'Length', yaw: 'Yaw', pitch: 'Pitch', roll: 'Roll', from: 'From', to: 'To' };

export class SkeletonPanel {
  constructor(studio, animator) {
    this.studio = studio;
    this.core = studio.core;
    this.animator = animator;
    this.watch = new Watch();
    this.targetsWatch = new Watch();  // the curves to bind follow the sorting order, which a slider moves
  }

  bind() {
    for (const id of Object.values(REST_FIELDS)) $(id).addEventListener('change', () => this.applyRestFields());
    for (const id of [...Object.values(LIMIT_FIELDS), 'bone-limits-on']) $(id).addEventListener('change', () => this.applyLimitFields());
    $('bind-part').addEventListener('click', () => this.bindPart($('bind-part-select').value));
    $('bind-curve').addEventListener('click', () => this.bindCurve($('bind-curve-select').value));
    $('bind-selected').addEventListener('click', () => this.bindSelectedCurves());
    $('show-weights').addEventListener('input', (e) => { this.core.setShowWeights(e.target.checked); this.studio.requestFrame(); });
    $('override-kind').addEventListener('change', () => this.#showOverrideForm());
    $('override-add').addEventListener('click', () => this.addOverrideFromForm());
  }

  /// The model whose skeleton is shown: the one being edited, else the timeline instance's.
  modelId() {
    return this.core.selectedModel() || this.animator.currentInstance()?.modelId || '';
  }

  selectBone(id) { this.core.selectBone(id); this.studio.requestFrame(); return true; }
  rename(boneId, name) { return this.#check(this.core.renameBone(this.modelId(), boneId, String(name))); }
  remove(boneId) { return this.#check(this.core.deleteBone(this.modelId(), boneId)); }
  setParent(boneId, parentId) { return this.#check(this.core.setBoneParent(this.modelId(), boneId, parentId ?? '')); }

  setRest(boneId, { length, yaw, pitch, roll }) {
    if (!(length > 0)) return this.#refuse('A bone needs a length above 0 px.');
    return this.#check(this.core.setBoneRest(this.modelId(), boneId, length, yaw, pitch, roll));
  }

  setLimits(boneId, l) {
    const limits = { on: Boolean(l.on), minYaw: +l.minYaw, maxYaw: +l.maxYaw, minPitch: +l.minPitch,
      maxPitch: +l.maxPitch, minRoll: +l.minRoll, maxRoll: +l.maxRoll };
    return this.#check(this.core.setBoneLimits(this.modelId(), boneId, limits));
  }

  bindPart(partId, boneId = this.core.selectedBone()) {
    if (!partId || !boneId) return this.#refuse('Choose a bone (click it) and a part to bind.');
    return this.#check(this.core.bindPart(this.modelId(), partId, boneId));
  }

  bindCurve(curveId, boneId = this.core.selectedBone()) {
    if (!curveId || !boneId) return this.#refuse('Choose a bone (click it) and a curve to bind.');
    return this.#check(this.core.bindCurve(this.modelId(), curveId, boneId));
  }

  /// Binds every selected curve of the edited extreme to the bone, one undo step.
  bindSelectedCurves(boneId = this.core.selectedBone()) {
    const curves = [...this.core.selectedIds()];
    if (!boneId || curves.length === 0) return this.#refuse('Select curves (Select tool) and a bone (click it) to bind them.');
    return this.#check(this.core.bindCurves(this.modelId(), curves, boneId));
  }

  unbind(partId, curveId) { return this.#check(this.core.unbind(this.modelId(), partId ?? '', curveId ?? '')); }

  /// Shares the binding's points with `secondBoneId` over the blend zone from..to along its
  /// bone; secondBoneId '' makes it rigid again.
  setBlend(partId, curveId, secondBoneId, from, to) {
    let flat = [];
    if (secondBoneId) {
      const knots = blendKnots(from, to);
      if (!knots) return this.#refuse('The blend zone runs from..to along the bone: 0 ≤ from < to ≤ 1.');
      flat = knots.flat();
    }
    return this.#check(this.core.setBindingWeights(this.modelId(), partId ?? '', curveId ?? '', secondBoneId ?? '', flat));
  }

  /// {kind, extremeId, frontPart, backPart, rangeChannel, from, to} -> the override's id or ''.
  addOverride(o) {
    const r = this.core.addOrderOverride(this.modelId(), String(o.kind), o.extremeId ?? '', o.frontPart ?? '', o.backPart ?? '',
      o.rangeChannel ?? '', Number(o.from ?? 0), Number(o.to ?? 0));
    return this.#check(r) ? r.value : '';
  }

  removeOverride(id) { return this.#check(this.core.removeOrderOverride(this.modelId(), id)); }

  applyRestFields() {
    const bone = this.core.selectedBone();
    const r = readNumbers(Object.fromEntries(Object.entries(REST_FIELDS).map(([k, id]) => [k, $(id).value])));
    if (r.bad) return this.#refuse(`${FIELD_NAMES[r.bad]} must be a number.`);
    return bone ? this.setRest(bone, r.values) : false;
  }

  applyLimitFields() {
    const bone = this.core.selectedBone();
    const r = readNumbers(Object.fromEntries(Object.entries(LIMIT_FIELDS).map(([k, id]) => [k, $(id).value])));
    if (r.bad) return this.#refuse('Joint limits must be numbers (degrees).');
    return bone ? this.setLimits(bone, { on: $('bone-limits-on').checked, ...r.values }) : false;
  }

  addOverrideFromForm() {
    const kind = $('override-kind').value;
    if (kind === 'extremeOrder') return this.addOverride({ kind, extremeId: $('override-extreme').value });
    const r = readNumbers({ from: $('override-from').value, to: $('override-to').value });
    if (r.bad) return this.#refuse(`${FIELD_NAMES[r.bad]} of the range must be a number.`);
    return this.addOverride({ kind, frontPart: $('override-front').value, backPart: $('override-back').value,
      rangeChannel: $('override-channel').value, ...r.values });
  }

  /// The skeleton of the model shown, when the document, the selection or the tools moved.
  refresh(state, changed) {
    const { tools, selection } = state;
    const m = state.model(selection.selectedModel || state.timelineInstance()?.modelId || '');
    // The curves to bind are those of the extreme edited (of this model).
    const order = m && state.document.sortingOrder && selection.selectedModel === m.id ? state.document.sortingOrder : null;
    const bone = m?.skeleton.bones.find((b) => b.id === tools.selectedBone) ?? null;
    if (!this.watch.changed([m, selection.selectedModel, tools.selectedBone, tools.showWeights])) {
      if (m && this.targetsWatch.changed([m, order, bone])) this.#showBindTargets(m, order, bone);
      return;
    }
    $('skeleton-section').hidden = !m;
    if (!m) return;
    const sk = m.skeleton;
    const bones = sk.bones;
    $('skeleton-bone').textContent = bone ? bone.name : '';
    $('show-weights').checked = tools.showWeights;
    this.#showBones(bones, tools.selectedBone);
    this.#showBone(bone);
    // Binding needs a bone; overrides only reorder bound parts.
    $('skeleton-rig').hidden = bones.length === 0;
    $('skeleton-overrides').hidden = sk.bindings.length === 0;
    this.targetsWatch.changed([m, order, bone]);
    this.#showBindTargets(m, order, bone);
    this.#showBindings(m, sk, bones);
    this.#showOverrides(m, sk);
  }

  #showBones(bones, selected) {
    const depth = boneDepths(bones);
    const rows = bones.map((b) => {
      const name = el('span', { class: 'name', title: `${b.name}, ${fmt(b.length, 0)} px: click to select, double-click to rename` }, b.name);
      name.addEventListener('dblclick', (e) => { e.stopPropagation(); editInline(name, b.name, (v) => this.rename(b.id, v)); });
      const parent = el('select', { class: 'parent', testid: `bone-parent-${b.id}`, 'aria-label': `Parent of ${b.name}`,
        onchange: (e) => this.setParent(b.id, e.target.value) },
      el('option', { value: '' }, '— root'),
      ...bones.filter((o) => o.id !== b.id).map((o) => el('option', { value: o.id, selected: o.id === b.parentId }, `↳ ${o.name}`)));
      return el('li', { testid: `bone-${b.id}`, 'aria-selected': String(b.id === selected),
        style: `padding-left:${8 + depth.get(b.id) * 12}px`,
        onclick: (ev) => { if (!['BUTTON', 'SELECT', 'OPTION', 'INPUT'].includes(ev.target.tagName)) this.selectBone(b.id); } },
      name, parent,
      el('button', { class: 'mini', testid: `bone-delete-${b.id}`, title: 'Delete bone (its children hang from its parent)',
        onclick: () => this.remove(b.id) }, '×'));
    });
    if (rows.length === 0) rows.push(el('li', { class: 'empty' }, 'No bones: Bone tool (B), drag out a bone'));
    $('bone-list').replaceChildren(...rows);
  }

  #showBone(bone) {
    $('bone-fields').hidden = !bone;
    if (!bone) return;
    const rest = { length: bone.length, ...bone.rest };
    for (const [k, id] of Object.entries(REST_FIELDS)) $(id).value = fmt(rest[k], 2);
    $('bone-limits-on').checked = bone.limits.on;
    $('bone-limits').hidden = !bone.limits.on;
    for (const [k, id] of Object.entries(LIMIT_FIELDS)) $(id).value = fmt(bone.limits[k], 1);
  }

  #showBindTargets(m, order, bone) {
    fillSelect('bind-part-select', m.parts.map((p) => el('option', { value: p.id }, p.name)));
    const curves = order?.curves ?? [];
    const partName = (id) => m.parts.find((p) => p.id === id)?.name;
    fillSelect('bind-curve-select', curves.map((c, i) => el('option', { value: c.id }, `curve ${i + 1}${partName(c.partId) ? ` (${partName(c.partId)})` : ''}`)));
    $('bind-part').disabled = !bone || m.parts.length === 0;
    $('bind-curve').disabled = !bone || curves.length === 0;
    $('bind-selected').disabled = !bone || curves.length === 0;
  }

  #showBindings(m, sk, bones) {
    const boneName = (id) => bones.find((b) => b.id === id)?.name ?? id;
    const partName = (id) => m.parts.find((p) => p.id === id)?.name ?? id;
    const rows = (sk?.bindings ?? []).map((b) => {
      const key = b.partId || b.curveId;
      const blend = blendZone(b.weights);
      const choices = secondBoneChoices(bones, b.boneId);
      const second = el('select', { testid: `binding-second-${key}`, 'aria-label': 'Share with' },
        el('option', { value: '' }, 'rigid'),
        ...choices.map((o) => el('option', { value: o.id, selected: o.id === b.secondBoneId }, `blend with ${o.name}`)));
      const from = el('input', { type: 'number', min: 0, max: 1, step: 0.05, value: blend.from, testid: `binding-from-${key}`, 'aria-label': 'Blend from' });
      const to = el('input', { type: 'number', min: 0, max: 1, step: 0.05, value: blend.to, testid: `binding-to-${key}`, 'aria-label': 'Blend to' });
      // The zone's fields mean something only with a second bone.
      const zone = el('div', { class: 'binding-zone' }, el('span', {}, 'blend from'), from, el('span', {}, 'to'), to);
      const showZone = () => { zone.hidden = !second.value; };
      second.addEventListener('change', showZone);
      showZone();
      const apply = () => this.setBlend(b.partId, b.curveId, second.value, from.value, to.value);
      return el('li', { testid: `binding-${key}`, class: 'binding' },
        el('div', { class: 'binding-head' },
          el('span', { class: 'name' }, `${b.partId ? partName(b.partId) : `curve ${b.curveId}`} → ${boneName(b.boneId)}`),
          el('button', { class: 'mini', testid: `binding-unbind-${key}`, title: 'Unbind', onclick: () => this.unbind(b.partId, b.curveId) }, '×')),
        choices.length === 0 ? null : el('div', { class: 'binding-weights', title: 'Share the points with a neighbouring bone: the bone holds them up to “from” (0 = head, 1 = tail), the second bone from “to”' },
          second, el('button', { class: 'mini wide', testid: `binding-weights-${key}`, onclick: apply }, 'Set'), zone));
    });
    if (rows.length === 0) rows.push(el('li', { class: 'empty' }, 'Nothing bound yet'));
    $('binding-list').replaceChildren(...rows);
  }

  #showOverrides(m, sk) {
    const names = Object.fromEntries([...m.parts.map((p) => [p.id, p.name]), ...m.channels.map((c) => [c.id, c.name])]);
    const rows = (sk?.overrides ?? []).map((o) => el('li', { testid: `override-${o.id}` },
      el('span', { class: 'name' }, overrideText(o, names)),
      el('button', { class: 'mini', testid: `override-remove-${o.id}`, title: 'Remove override', onclick: () => this.removeOverride(o.id) }, '×')));
    if (rows.length === 0) rows.push(el('li', { class: 'empty' }, 'Automatic order (no overrides)'));
    $('override-list').replaceChildren(...rows);
    for (const id of ['override-front', 'override-back']) fillSelect(id, m.parts.map((p) => el('option', { value: p.id }, p.name)));
    if (!$('override-back').value || $('override-back').value === $('override-front').value) {
      $('override-back').value = m.parts.find((p) => p.id !== $('override-front').value)?.id ?? '';
    }
    fillSelect('override-channel', [el('option', { value: '' }, 'frames'),
      ...m.channels.map((c) => el('option', { value: c.id }, c.name))]);
    fillSelect('override-extreme', m.extremes.map((e, i) => el('option', { value: e.id }, `${i + 1} (${e.id})`)));
    this.#showOverrideForm();
  }

  #showOverrideForm() {
    const extreme = $('override-kind').value === 'extremeOrder';
    $('override-in-front').hidden = extreme;
    $('override-extreme-row').hidden = !extreme;
  }

  #refuse(message) { this.studio.status.error(message); return false; }

  #check(result) {
    const ok = this.studio.report(result);
    this.studio.requestFrame();
    return ok;
  }
}

/// Replaces a select's options, keeping the choice when it is still offered.
function fillSelect(id, options) {
  const was = $(id).value;
  $(id).replaceChildren(...options);
  if ([...$(id).options].some((o) => o.value === was)) $(id).value = was;
}
