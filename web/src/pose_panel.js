// The Pose section: channel sliders of the selected model (Y rotation, X rotation, custom
// channels) showing the in-between live, the extremes list (click to edit one, create one at
// the sliders' values, delete) and which extreme is being edited. Hierarchy: a slider and a key
// button per group of the model, turning that group of the timeline's instance at this frame.
import { $, el, fmt, RenderGate } from './dom.js';

const SNAP = { yaw: 2, pitch: 2 };  // degrees within which a slider snaps onto an extreme

export class PosePanel {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.gate = new RenderGate();
    this.leaveCameraView = () => {};
    this.animator = null;  // set by main.js: group angles are keyed at its frame
  }

  bind() {
    $('extreme-create').addEventListener('click', () => this.createExtreme());
  }

  createExtreme() {
    const id = this.core.createExtreme();
    if (!id) this.studio.status.error('An extreme could not be created here (one may already be at these values).');
    else this.studio.status.info('New extreme: a copy of the nearest one. Redraw, oversketch or move its curves.');
    this.#changed();
    return id;
  }

  /// Moves channel `id` of the selected model; the in-between is drawn at the next frame.
  setChannel(id, value) {
    this.leaveCameraView();
    const ok = this.core.setChannel(id, Number(value));
    this.#changed();
    return ok;
  }

  editExtreme(id) {
    this.leaveCameraView();
    const ok = this.core.editExtreme(id);
    this.#changed();
    return ok;
  }

  /// The instance whose groups the Hierarchy sliders turn: the timeline's, if it is of model
  /// `modelId`, else the model's first instance (null when it has none).
  groupInstance(modelId) {
    const shown = this.animator?.currentInstance();
    if (shown && shown.modelId === modelId) return shown;
    return this.core.sceneInfo().instances.find((i) => i.modelId === modelId) ?? null;
  }

  /// Turns group `groupId` of instance `instanceId` to `degrees` at the current frame (a key)
  /// and shows the camera's picture there, where the hierarchy is posed.
  setGroupAngle(instanceId, groupId, degrees) {
    const frame = this.animator?.frame ?? this.core.currentFrame();
    const ok = this.core.setKey(instanceId, `group:${groupId}`, frame, Number(degrees), 'linear', 0, 0, 0);
    if (!ok) this.studio.status.error(`The group could not be turned: ${this.core.lastError()}`);
    else if (this.animator) this.animator.goToFrame(frame);
    this.#changed();
    return ok;
  }

  refresh() {
    const modelId = this.core.selectedModel();
    const m = modelId ? this.core.modelInfo(modelId) : null;
    const pose = this.core.poseState();
    const angles = m ? this.#groupAngles(m.id) : null;
    const signature = JSON.stringify([m, pose, this.core.cameraView(), angles]);
    if (!this.gate.changed('pose', signature)) return;
    $('pose-section').hidden = !m;
    $('sorting-section').hidden = !m;
    if (!m) return;
    this.#showState(m, pose);
    this.#showSliders(m, pose);
    this.#showExtremes(m, pose);
    this.#showGroupAngles(m, angles);
  }

  /// The model's groups with the instance's angle of each at the current frame.
  #groupAngles(modelId) {
    const inst = this.groupInstance(modelId);
    const groups = this.core.modelGroups(modelId) ?? [];
    return { instance: inst?.id ?? '', frame: this.core.currentFrame(),
      groups: groups.map((g) => ({ id: g.id, name: g.name, parentId: g.parentId,
        value: inst ? this.core.propertyValue(inst.id, `group:${g.id}`) : 0 })) };
  }

  #showGroupAngles(m, { instance, groups }) {
    $('group-angles-section').hidden = groups.length === 0;
    $('group-angles-instance').textContent = instance ? `${instance} · frame ${fmt(this.core.currentFrame(), 0)}` : '';
    $('group-angles-hint').textContent = instance ? ''
      : 'Add an instance (+ Instance in the timeline) to pose and key this hierarchy.';
    const depth = (g) => { let d = 0; for (let p = g; p?.parentId && d < groups.length; d++) p = groups.find((x) => x.id === p.parentId); return d; };
    $('group-angles').replaceChildren(...groups.map((g) => {
      const label = el('span', { class: 'value' }, `${fmt(g.value)}°`);
      const input = el('input', { type: 'range', min: -180, max: 180, step: 1, value: g.value, disabled: !instance,
        testid: `group-angle-${g.id}`, 'aria-label': `Turn ${g.name}`,
        oninput: (e) => { label.textContent = `${fmt(+e.target.value)}°`; },
        onchange: (e) => this.setGroupAngle(instance, g.id, +e.target.value) });
      const key = el('button', { class: 'mini key-button', testid: `group-key-${g.id}`, disabled: !instance,
        title: 'Set a key at this frame', onclick: () => this.setGroupAngle(instance, g.id, +input.value) }, '◆');
      return el('label', { class: 'row group-angle', style: `padding-left:${depth(g) * 10}px` }, g.name, label, input, key);
    }));
  }

  #showState(m, pose) {
    const editing = m.extremes.findIndex((e) => e.id === pose.editing);
    const state = this.core.cameraView() ? 'camera view (timeline)'
      : editing >= 0 ? `editing extreme ${editing + 1}`
        : m.extremes.length ? 'in-between (view only)' : 'no extremes yet';
    $('pose-state').textContent = state;
    $('pose-state').dataset.state = this.core.cameraView() ? 'camera' : editing >= 0 ? 'editing' : 'inbetween';
    $('pose-hint').hidden = editing >= 0 || this.core.cameraView();
    $('pose-hint').textContent = m.extremes.length
      ? 'Viewing an in-between: Create extreme here to draw at these values.'
      : 'Create extreme here to start drawing this model.';
  }

  #showSliders(m, pose) {
    const rows = m.channels.map((c, i) => {
      const value = pose.coords[i] ?? c.defaultValue;
      const step = c.kind === 'custom' ? (c.max - c.min) / 100 : 1;
      const label = el('span', { class: 'value' }, `${fmt(value)}${c.kind === 'custom' ? '' : '°'}`);
      const marks = el('datalist', { id: `marks-${c.id}` },
        ...m.extremes.map((e) => el('option', { value: e.coords[i] })));
      const input = el('input', {
        type: 'range', min: c.min, max: c.max, step, value, testid: `channel-slider-${c.id}`,
        list: `marks-${c.id}`,
        oninput: (e) => {
          const v = snapToExtreme(+e.target.value, i, m, pose.coords, SNAP[c.id] ?? step);
          label.textContent = `${fmt(v)}${c.kind === 'custom' ? '' : '°'}`;
          this.setChannel(c.id, v);
        },
      });
      return el('label', { class: 'row' }, c.name, label, input, marks);
    });
    $('channel-sliders').replaceChildren(...rows);
  }

  #showExtremes(m, pose) {
    const names = m.channels.map((c) => c.name);
    $('extreme-list').replaceChildren(...m.extremes.map((e, i) => el('li', {
      testid: `extreme-${e.id}`, 'aria-selected': String(e.id === pose.editing && !this.core.cameraView()),
      title: e.coords.map((v, k) => `${names[k]} ${fmt(v)}`).join(', '),
      onclick: (ev) => { if (ev.target.tagName !== 'BUTTON') this.editExtreme(e.id); },
    }, el('span', { class: 'marker' }, e.id === pose.editing ? '✎' : e.id === pose.nearest ? '·' : ''),
    el('span', { class: 'name' }, `${i + 1}`),
    el('span', { class: 'coords' }, e.coords.map((v, k) => `${fmt(v)}${k < 2 ? '°' : ''}`).join(' · ')),
    el('button', { class: 'mini', testid: `extreme-delete-${e.id}`, title: 'Delete extreme',
      onclick: () => {
        if (window.confirm('Delete this extreme?')) { this.core.deleteExtreme(e.id); this.#changed(); }
      } }, '×'))));
    if (m.extremes.length === 0) $('extreme-list').append(el('li', { class: 'empty' }, 'No extremes yet'));
  }

  #changed() { this.studio.requestFrame(); }
}

/// A slider value on axis `axis` moved onto the nearest extreme's coordinate when it is within
/// `tolerance` and the extreme sits at the other channels' current values.
export function snapToExtreme(value, axis, model, coords, tolerance) {
  let best = value, bestDist = tolerance;
  for (const e of model.extremes) {
    const others = e.coords.every((v, k) => k === axis || Math.abs(v - (coords[k] ?? v)) < 1e-6);
    const d = Math.abs(e.coords[axis] - value);
    if (others && d <= bestDist) { best = e.coords[axis]; bestDist = d; }
  }
  return best;
}
