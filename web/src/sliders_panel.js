// The Pose section: the channel sliders of the selected model (Y rotation, X rotation, custom
// channels) showing the in-between live, the extremes list (click to edit one, create one at
// the sliders' values, delete) and which extreme is being edited. Hierarchy: a slider and a key
// button per group of the model, turning that group of the timeline's instance at this frame
// (the slider spans the group's joint limits when they are on), and the IK chain a Pose-tool
// drag on a group's point turns.
import { $, el, fmt, Watch } from './dom.js';
import { attachSliderDrag, FINE } from './slider_drag.js';

const SNAP = { yaw: 2, pitch: 2 };  // degrees within which a slider snaps onto an extreme

export class SlidersPanel {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.leaveCameraView = () => {};  // main.js: playback stops when a slider moves
    this.watch = new Watch();
    this.valuesWatch = new Watch();
    this.anglesWatch = new Watch();
  }

  bind() {
    $('extreme-create').addEventListener('click', () => this.createExtreme());
    $('group-chain').addEventListener('change', (e) => this.setGroupChainLength(e.target.value));
  }

  /// How many groups a Pose-tool drag on a group's point turns (0: up to the root).
  setGroupChainLength(n) {
    const v = String(n).trim() === '' ? NaN : Number(n);
    const r = this.core.setGroupChainLength(v);
    this.studio.report(r, 'The IK chain stays as it was: ');
    this.#changed();
    return r.ok;
  }

  createExtreme() {
    const r = this.core.createExtreme();
    if (!r.ok) this.studio.status.error(`An extreme could not be created here: ${r.error}.`);
    else this.studio.status.info('New extreme: the in-between here, drawn as an extreme. Redraw, oversketch or move its curves.');
    this.#changed();
    return r.ok ? r.value : '';
  }

  /// Moves channel `id` of the selected model; the in-between is drawn at the next frame.
  setChannel(id, value) {
    this.leaveCameraView();
    const r = this.core.setChannel(id, Number(value));
    this.studio.report(r);
    this.#changed();
    return r.ok;
  }

  editExtreme(id) {
    this.leaveCameraView();
    const r = this.core.editExtreme(id);
    this.studio.report(r);
    this.#changed();
    return r.ok;
  }

  /// Turns group `groupId` of instance `instanceId` to `degrees` at the current frame (a key)
  /// and shows the camera's picture there, where the hierarchy is posed.
  setGroupAngle(instanceId, groupId, degrees) {
    const r = this.core.setGroupAngle(instanceId, groupId, Number(degrees));
    this.studio.report(r, 'The group could not be turned: ');
    this.#changed();
    return r.ok;
  }

  /// The selected model's sliders and extremes when the document, the selection or the camera
  /// view moved; its hierarchy's angles when the frame part moved too.
  refresh(state, changed) {
    const cameraView = state.playhead.cameraView;
    const { sliders } = state.selection;
    const m = state.selectedModel();
    // Which extreme is edited (the list, the state line), where the sliders stand, and the
    // hierarchy's angles at the frame move separately: a slider dragged moves only its values.
    const extremes = this.watch.changed([m, cameraView, sliders.editing, sliders.nearest]);
    const values = this.valuesWatch.changed([m, sliders.coords]);
    const angles = this.anglesWatch.changed([m, state.atFrame.hierarchyInstance, state.atFrame.hierarchy.map((v) => v.value)]);
    if (document.activeElement !== $('group-chain')) $('group-chain').value = state.tools.groupChainLength;
    if (!extremes && !values && !angles) return;
    $('pose-section').hidden = !m;
    $('sorting-section').hidden = !m;
    if (!m) {
      $('paper').classList.remove('inbetween');
      $('inbetween-badge').hidden = true;
      return;
    }
    const shown = { sliders, cameraView };
    if (extremes) {
      this.#showState(m, shown);
      this.#showExtremes(m, shown);
    }
    if (values) this.#showSliders(m, sliders);
    if (angles) this.#showGroupAngles(m, state);
  }

  /// The model's groups with the hierarchy instance's angle of each at the current frame.
  #showGroupAngles(m, state) {
    const instance = state.atFrame.hierarchyInstance;
    const angle = (g) => state.atFrame.hierarchy.find((v) => v.property === `group:${g.id}`)?.value ?? 0;
    const groups = m.groups.map((g) => ({ id: g.id, name: g.name, parentId: g.parentId, limits: g.limits,
      value: instance ? angle(g) : 0 }));
    $('group-angles-section').hidden = groups.length === 0;
    $('group-angles-instance').textContent = instance ? `${instance} · frame ${fmt(state.atFrame.frame, 0)}` : '';
    $('group-angles-hint').textContent = instance ? ''
      : 'Add an instance (+ Instance in the timeline) to pose and key this hierarchy.';
    const depth = (g) => { let d = 0; for (let p = g; p?.parentId && d < groups.length; d++) p = groups.find((x) => x.id === p.parentId); return d; };
    $('group-angles').replaceChildren(...groups.map((g) => {
      const label = el('span', { class: 'value' }, `${fmt(g.value)}°`);
      const [lo, hi] = g.limits?.on ? [g.limits.min, g.limits.max] : [-180, 180];
      const input = el('input', { type: 'range', min: lo, max: hi, step: 1, value: g.value, disabled: !instance,
        testid: `group-angle-${g.id}`, 'aria-label': `Turn ${g.name}`, title: g.limits?.on ? `Joint limits ${fmt(lo)}° to ${fmt(hi)}°` : '',
        oninput: (e) => { label.textContent = `${fmt(+e.target.value)}°`; },
        onchange: (e) => this.setGroupAngle(instance, g.id, +e.target.value) });
      const key = el('button', { class: 'mini key-button', testid: `group-key-${g.id}`, disabled: !instance,
        title: 'Set a key at this frame', onclick: () => this.setGroupAngle(instance, g.id, +input.value) }, '◆');
      return el('label', { class: 'row group-angle', style: `padding-left:${depth(g) * 10}px` }, g.name, label, input, key);
    }));
  }

  #showState(m, shown) {
    const editing = m.extremes.findIndex((e) => e.id === shown.sliders.editing);
    const state = shown.cameraView ? 'camera view (timeline)'
      : editing >= 0 ? `editing extreme ${editing + 1}`
        : m.extremes.length ? 'in-between (an edit makes an extreme)' : 'no extremes yet';
    $('pose-state').textContent = state;
    $('pose-state').dataset.state = shown.cameraView ? 'camera' : editing >= 0 ? 'editing' : 'inbetween';
    $('pose-hint').hidden = editing >= 0 || shown.cameraView;
    const inbetween = !shown.cameraView && editing < 0 && m.extremes.length > 0;
    $('paper').classList.toggle('inbetween', inbetween);
    $('inbetween-badge').hidden = !inbetween;
    $('pose-hint').textContent = m.extremes.length
      ? 'Viewing an in-between: draw on it (or Create extreme here) to make an extreme at these values.'
      : 'Create extreme here to start drawing this model.';
  }

  /// Rebuilt only when the model's channels or extremes change; otherwise the values move in
  /// place, so a slider being dragged keeps its drag.
  #showSliders(m, pose) {
    if (!sameSliders(this.sliderModel, m)) {
      this.sliderModel = m;
      this.coords = pose.coords;
      const rows = m.channels.map((c, i) => {
        const step = c.kind === 'custom' ? (c.max - c.min) / 100 : 1;
        // An emotion channel's value is its degree, 0..100 % (docs/faces.md).
        const unit = c.kind === 'custom' ? (c.parts?.length ? '%' : '') : '°';
        // The value as a number to type (Enter or leaving it sets the channel).
        const number = el('input', {
          type: 'number', min: c.min, max: c.max, step: 'any', class: 'value', testid: `channel-value-${c.id}`,
          'aria-label': `${c.name} value`,
          onchange: (e) => this.#typed(c, e.target),
          onkeydown: (e) => { if (e.key === 'Enter') e.target.blur(); },
        });
        const marks = el('datalist', { id: `marks-${c.id}` },
          ...m.extremes.map((e) => el('option', { value: e.coords[i] })));
        // step 'any': a value set by a fine drag shows where it is; keys step as below.
        const input = el('input', {
          type: 'range', min: c.min, max: c.max, step: 'any', testid: `channel-slider-${c.id}`,
          list: `marks-${c.id}`, 'aria-label': c.name,
          // The browser's own changes (Home, End, Page keys, assistive tools).
          oninput: (e) => this.#slide(c, i, m, +e.target.value),
          onkeydown: (e) => {
            const dir = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1 }[e.key];
            if (!dir) return;
            e.preventDefault();
            const v = Math.min(c.max, Math.max(c.min, +input.value + dir * (e.shiftKey ? step / FINE : step)));
            this.#slide(c, i, m, v, { fine: true });
          },
        });
        attachSliderDrag(input, (v, how) => this.#slide(c, i, m, v, how));
        const row = el('label', { class: 'row channel' }, c.name, number, el('span', { class: 'unit' }, unit), input, marks);
        row.channelId = c.id;
        // Only what differs from the core's value is written (a slider dragged moves one row of
        // several); a value the core did not take is put back. A number being typed is left.
        row.show = (value) => {
          if (document.activeElement !== number && number.value !== fmt(value)) number.value = fmt(value);
          if (+input.value !== value) input.value = value;
        };
        return row;
      });
      $('channel-sliders').replaceChildren(...rows);
    }
    this.coords = pose.coords;
    [...$('channel-sliders').children].forEach((row, i) => row.show(pose.coords[i] ?? m.channels[i].defaultValue));
  }

  /// A slider moved to `v` (a drag or a key): snapped onto an extreme within a few degrees
  /// unless the move is a fine one (Shift), which goes exactly where the animator puts it.
  #slide(c, axis, m, v, { fine } = {}) {
    const value = fine ? v : snapToExtreme(v, axis, m, this.coords, SNAP[c.id] ?? 0);
    this.setChannel(c.id, value);
  }

  /// A value typed into a channel's box: a number within the channel's range sets it; anything
  /// else is refused with a message and the box shows the channel's value again.
  #typed(c, box) {
    const v = Number(box.value);
    if (box.value.trim() === '' || !Number.isFinite(v)) {
      this.studio.status.error(`${c.name}: type a number from ${fmt(c.min)} to ${fmt(c.max)}.`);
      box.value = fmt(this.coords?.[this.sliderModel.channels.indexOf(c)] ?? c.defaultValue);
      return;
    }
    this.setChannel(c.id, Math.min(c.max, Math.max(c.min, v)));
  }

  #showExtremes(m, shown) {
    const pose = shown.sliders;
    const names = m.channels.map((c) => c.name);
    $('extreme-list').replaceChildren(...m.extremes.map((e, i) => el('li', {
      testid: `extreme-${e.id}`, 'aria-selected': String(e.id === pose.editing && !shown.cameraView),
      title: e.coords.map((v, k) => `${names[k]} ${fmt(v)}`).join(', '),
      onclick: (ev) => { if (ev.target.tagName !== 'BUTTON') this.editExtreme(e.id); },
    }, el('span', { class: 'marker' }, e.id === pose.editing ? '✎' : e.id === pose.nearest ? '·' : ''),
    el('span', { class: 'name' }, `${i + 1}`),
    el('span', { class: 'coords' }, e.coords.map((v, k) => `${fmt(v)}${k < 2 ? '°' : ''}`).join(' · ')),
    generatedMark(m, e),
    el('button', { class: 'mini', testid: `extreme-delete-${e.id}`, title: 'Delete extreme',
      onclick: () => {
        if (window.confirm('Delete this extreme?')) { this.studio.report(this.core.deleteExtreme(e.id)); this.#changed(); }
      } }, '×'))));
    if (m.extremes.length === 0) $('extreme-list').append(el('li', { class: 'empty' }, 'No extremes yet'));
  }

  #changed() { this.studio.requestFrame(); }
}

/// A version the expression generator made: "generated", or "edited" once the animator changed
/// its parts (regenerating keeps it then); nothing for a drawn extreme.
function generatedMark(m, e) {
  if (!e.generated) return null;
  const channel = m.channels.find((c) => c.id === e.generated)?.name ?? e.generated;
  return el('span', {
    class: `generated${e.edited ? ' edited' : ''}`, testid: `extreme-generated-${e.id}`,
    title: e.edited ? `Generated for ${channel}, edited since: Generate expressions keeps it` : `Generated for ${channel}: Generate expressions makes it again`,
  }, e.edited ? 'edited' : 'generated');
}

/// Whether two models' sliders look alike: the same channels and extremes' places.
function sameSliders(a, b) {
  if (!a || a.id !== b.id || a.channels.length !== b.channels.length || a.extremes.length !== b.extremes.length) return false;
  const sameChannel = (c, i) => ['id', 'name', 'kind', 'min', 'max'].every((k) => c[k] === b.channels[i][k]);
  const samePlace = (e, i) => e.coords.every((v, k) => v === b.extremes[i].coords[k]);
  return a.channels.every(sameChannel) && a.extremes.every(samePlace);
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
