// The 3D section (dissertation chapter 5, docs/approximate-3d.md "In the studio"): New object
// (the next closed pen stroke becomes an object of the model whose extreme is edited), the
// objects with name, shape and depth (select one: the transform and redrawing apply to it),
// the selected object's or the whole model's translate / rotate / scale in the extreme being
// edited, Show silhouettes, Copy silhouettes, New extreme from this pose, Paint on objects (the
// pen paints with the brush panel's brush, after the chosen curve) and the paint strokes with
// their particle counts. Every change is the core's call; a refusal shows the core's reason.
import { $, el, setText, Watch } from './dom.js';
import { approxSummary, modeHint, SHAPES, TRANSFORM_FIELDS, transformShown, typedTransform } from './approx_text.js';

export class ApproxPanel {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.watch = new Watch();
    this.info = null;
  }

  bind() {
    $('approx-new').addEventListener('click', () => this.setMode(this.info?.mode === 'object' ? 'draw' : 'object', ''));
    $('approx-paint').addEventListener('click', () => this.setMode(this.info?.mode === 'paint' ? 'draw' : 'paint'));
    $('approx-gizmo').addEventListener('click', () => this.setMode(this.info?.mode === 'transform' ? 'draw' : 'transform'));
    $('approx-show-silhouettes').addEventListener('change', (e) => this.showSilhouettes(e.target.checked));
    $('approx-copy-silhouettes').addEventListener('click', () => this.copySilhouettes());
    $('approx-new-extreme').addEventListener('click', () => this.newExtremeFromPose());
    $('approx-whole').addEventListener('click', () => this.selectObject(''));
    $('approx-primitive').addEventListener('change', (e) => this.setPrimitive(e.target.value));
    $('approx-transform').replaceChildren(...TRANSFORM_FIELDS.map((f, i) => el('label', { title: f.title },
      el('span', {}, f.label),
      el('input', { type: 'number', step: 'any', testid: `approx-${f.key}`, 'aria-label': f.title,
        onkeydown: (e) => { if (e.key === 'Enter') e.target.blur(); },
        onchange: (e) => this.setTransformField(i, e.target.value) }))));
  }

  #done(r, prefix) {
    const ok = this.studio.report(r, prefix);
    this.watch.last = null;
    this.studio.requestFrame();
    return ok;
  }

  /// "draw", "object" (objectId '' : a new object; else its outline is drawn again) or "paint".
  setMode(mode, objectId) {
    if (objectId !== undefined && !this.studio.report(this.core.selectApproxObject(objectId))) return false;
    const ok = this.#done(this.core.setApproxMode(mode));
    if (ok) this.studio.status.info(modeHint(mode, this.#read()));
    return ok;
  }
  selectObject(id) { return this.#done(this.core.selectApproxObject(id)); }
  setPrimitive(curveId) { return this.#done(this.core.setPaintPrimitive(curveId)); }
  showSilhouettes(on) { this.core.setShowSilhouettes(Boolean(on)); this.watch.last = null; this.studio.requestFrame(); return true; }
  copySilhouettes() { return this.#done(this.core.copySilhouettes(), 'No silhouettes were copied: '); }
  newExtremeFromPose() { return this.#done(this.core.newExtremeFromPose(), 'No extreme was made: '); }
  setName(id, name) { return this.#done(this.core.setApproxObjectName(id, String(name)), 'The object keeps its name: '); }
  setShape(id, shape) { return this.#done(this.core.setApproxObjectShape(id, String(shape)), 'The object stays as it was: '); }
  setDepth(id, depth) { return this.#done(this.core.setApproxObjectDepth(id, Number(depth)), 'The object stays as it was: '); }
  deleteObject(id) { return this.#done(this.core.deleteApproxObject(id), 'Nothing was deleted: '); }
  deletePaint(id) { return this.#done(this.core.deletePaintStroke(id), 'Nothing was deleted: '); }
  /// The nine numbers (translate, rotate, scale) of the selected object, or the whole model, in the extreme edited.
  setTransform(nine, objectId) {
    const id = objectId ?? this.#read()?.selectedObject ?? '';
    return this.#done(this.core.setApproxTransform(id, nine), 'The objects stay where they were: ');
  }
  setTransformField(index, text) {
    const next = typedTransform(transformShown(this.#read()), index, text);
    if (!next) { this.watch.last = null; return false; }
    return this.setTransform(next);
  }

  #read() {
    const r = this.core.approxInfo('');
    this.info = r.ok ? r.value : null;
    return this.info;
  }

  refresh(state) {
    const order = state.document?.sortingOrder ?? null;
    if (!this.watch.changed([this.core.documentRevision(), state.selection, state.tools, order])) return;
    const info = this.#read();
    setText($('approx-summary'), approxSummary(info));
    $('approx-fields').hidden = !info;
    if (!info) return;
    $('approx-new').setAttribute('aria-pressed', String(info.mode === 'object' && !info.selectedObject));
    $('approx-paint').setAttribute('aria-pressed', String(info.mode === 'paint'));
    $('approx-gizmo').setAttribute('aria-pressed', String(info.mode === 'transform'));
    $('approx-show-silhouettes').checked = info.showSilhouettes;
    $('approx-objects').replaceChildren(...info.objects.map((o) => el('li', { testid: `approx-object-${o.id}`, 'aria-selected': String(o.id === info.selectedObject) },
      el('button', { class: 'name', testid: `approx-select-${o.id}`, title: 'Select: the transform applies to it', onclick: () => this.selectObject(o.id === info.selectedObject ? '' : o.id) }, o.name),
      el('select', { testid: `approx-shape-${o.id}`, 'aria-label': 'Shape', onchange: (e) => this.setShape(o.id, e.target.value) },
        ...SHAPES.map((s) => el('option', { value: s.value, title: s.title, selected: s.value === o.shape }, s.label))),
      el('input', { type: 'number', min: '0.05', max: '4', step: '0.05', value: String(o.depth), testid: `approx-depth-${o.id}`, 'aria-label': 'Depth',
        onkeydown: (e) => { if (e.key === 'Enter') e.target.blur(); }, onchange: (e) => this.setDepth(o.id, e.target.value) }),
      el('span', { class: 'count', title: o.problem || 'triangles of its mesh' }, o.problem ? '!' : `${o.triangles}`),
      el('button', { class: 'mini', testid: `approx-redraw-${o.id}`, title: 'Draw its outline again with the pen', onclick: () => this.setMode('object', o.id) }, 'Redraw'),
      el('button', { class: 'mini', testid: `approx-delete-${o.id}`, title: 'Delete the object, its paint and its silhouette records', onclick: () => this.deleteObject(o.id) }, '×'))));
    const shown = transformShown(info);
    const o = info.objects.find((x) => x.id === info.selectedObject);
    setText($('approx-transform-of'), o ? o.name : 'whole model');
    TRANSFORM_FIELDS.forEach((f, i) => {
      const input = $(`approx-${f.key}`);
      if (document.activeElement !== input) input.value = String(shown[i]);
      input.disabled = !info.extreme || !info.objects.length;
    });
    const curves = order?.curves ?? [];
    $('approx-primitive').replaceChildren(el('option', { value: '', selected: info.primitive === '' }, 'on top'),
      ...curves.filter((c) => c.id).map((c) => el('option', { value: c.id, selected: c.id === info.primitive }, c.name || c.id)));
    $('approx-paint-strokes').replaceChildren(...info.paint.map((p) => el('li', { testid: `approx-paint-${p.id}` },
      el('span', { class: 'name' }, p.id), el('span', { class: 'count', testid: `approx-particles-${p.id}` }, `${p.particles}`),
      el('button', { class: 'mini', testid: `approx-delete-paint-${p.id}`, title: 'Delete this paint stroke', onclick: () => this.deletePaint(p.id) }, '×'))));
  }
}
