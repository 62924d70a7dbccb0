// The Timeline panel: transport (play/pause, loop, step, previous/next key, frame, length, fps,
// camera view, onion skin), the scene rows (the shown instance's transform and custom channels,
// the hierarchy's groups (turn in degrees, keyed from the pose panel too), the skeleton's bones
// (one row per bone: its yaw, pitch and roll tracks' keys together), the camera's transform
// and zoom: value fields with a key button each) with their keys as
// diamonds on a frame ruler (click to choose, drag to retime), scrubbing on the ruler, and the
// chosen key's interpolation.
import { $, el, fmt, setAttr, setText, setValue, Watch } from './dom.js';
import { TREE_KEYED } from './tree_text.js';
import { deleteDiamond, easeDiamond, keysOfChoice, moveDiamond, rowKeys, rowProperties } from './timeline_keys.js';

const HEAD_PX = 236;  // width of the row heads (label, value, key button) before the lanes
const INSTANCE_PROPS = ['position.x', 'position.y', 'position.z', 'yaw', 'pitch', 'roll'];
const CAMERA_PROPS = [...INSTANCE_PROPS, 'zoom'];
const LABELS = { 'position.x': 'x', 'position.y': 'y', 'position.z': 'z (depth)', yaw: 'Y rotation',
  pitch: 'X rotation', roll: 'roll', zoom: 'zoom' };
export const INTERPOLATIONS = Object.freeze(['hold', 'linear', 'ease', 'tcb']);
/// The frame rates a project can have (core/anim/timeline.hpp kFrameRates).
export const FRAME_RATES = Object.freeze([12, 24, 25, 30]);

const ONION_KEY = 'inkbetween.onion';

/// Lane x (px) of frame f, and the frame under lane x, for `count` frames across `width` px.
export const frameX = (f, count, width) => ((f + 0.5) * width) / Math.max(1, count);
export const xFrame = (x, count, width) => Math.min(count - 1, Math.max(0, Math.floor((x / width) * count)));

export class TimelinePanel {
  constructor(studio, animator) {
    this.studio = studio;
    this.core = studio.core;
    this.animator = animator;
    this.rows = new Watch();  // what the rows were drawn from
    this.values = new Watch();  // what the values at the frame were shown from
    this.selectedKey = null;  // {object, property, frame}
    this.onion = readOnion();
  }

  bind() {
    const click = { 'tl-play': () => this.animator.toggle(), 'tl-prev-frame': () => this.animator.step(-1),
      'tl-next-frame': () => this.animator.step(1), 'tl-prev-key': () => this.animator.goToKey(-1),
      'tl-next-key': () => this.animator.goToKey(1),
      'tl-loop': () => this.animator.setLoop(!this.animator.loop),
      'tl-camera-view': () => {
        if (this.core.cameraView()) { this.core.setCameraView(false); this.studio.requestFrame(); } else this.animator.goToFrame(this.animator.frame);
      },
      'scene-add-instance': () => this.addInstance(), 'key-delete': () => this.#deleteKey() };
    for (const [id, f] of Object.entries(click)) $(id).addEventListener('click', f);
    $('tl-frame').addEventListener('change', (e) => this.animator.goToFrame(+e.target.value));
    // The scrub bar: the ruler's job when the rows are folded away, and on a phone.
    $('tl-scrub').addEventListener('input', (e) => { this.animator.pause(); this.animator.goToFrame(+e.target.value); });
    $('tl-frame-count').addEventListener('change', (e) => {
      this.studio.report(this.core.setFrameCount(Math.round(+e.target.value)));
      this.studio.requestFrame();
    });
    $('tl-fps').replaceChildren(...FRAME_RATES.map((f) => el('option', { value: f }, `${f} fps`)));
    $('tl-fps').addEventListener('change', (e) => { this.studio.report(this.core.setFps(+e.target.value)); this.studio.requestFrame(); });
    $('scene-instance').addEventListener('change', (e) => {
      this.studio.report(this.core.setTimelineInstance(e.target.value));
      this.studio.requestFrame();
    });
    for (const id of ['onion-toggle', 'onion-before', 'onion-after', 'onion-opacity']) {
      $(id).addEventListener('input', () => this.#readOnionControls());
    }
    for (const id of ['key-value', 'key-interp', 'key-tension', 'key-continuity', 'key-bias']) {
      $(id).addEventListener('change', () => this.#editKey());
    }
    this.#bindScrub();
    this.#showOnion();
    // The lanes' width, watched rather than read each frame (a read after DOM changes forces a layout).
    this.lanesWidth = $('tl-lanes').clientWidth;
    new ResizeObserver(() => {
      this.lanesWidth = $('tl-lanes').clientWidth;
      this.studio.requestFrame();
    }).observe($('tl-lanes'));
  }

  /// An instance of the selected model (else the first) at the scene origin: the timeline's now.
  addInstance() {
    const r = this.core.addInstance('');
    if (!r.ok) { this.studio.status.info(`${r.error.charAt(0).toUpperCase()}${r.error.slice(1)}.`); return ''; }
    this.studio.requestFrame();
    return r.value;
  }

  /// The rows when the document, the timeline's instance, the chosen key or the lanes' width
  /// changed; the values at the frame when the frame part or the playhead moved.
  refresh(state, changed) {
    const playhead = state.playhead;
    const inst = state.timelineInstance();
    const { models, scene, timeline } = state.document;
    const rowsMoved = this.rows.changed([models, scene, timeline, inst?.id, this.selectedKey, this.lanesWidth]);
    if (rowsMoved) {
      this.#render(state.document.timeline, state.document.scene, inst, this.#rows(state, inst), state);
      this.rows.changed([models, scene, timeline, inst?.id, this.selectedKey, this.lanesWidth]);  // the key editor may drop the key
    }
    if (!rowsMoved && !this.values.changed([state.atFrame, playhead])) return;
    if (rowsMoved) this.values.changed([state.atFrame, playhead]);
    this.#showFrame(state, playhead);
  }

  #rows(state, inst) {
    const rows = [];
    if (inst) {
      const m = state.model(inst.modelId);
      rows.push({ header: `${m?.name ?? inst.modelId} (${inst.id})` });
      for (const p of INSTANCE_PROPS) rows.push({ object: inst.id, property: p, label: LABELS[p] });
      for (const c of (m?.channels ?? []).filter((x) => x.kind === 'custom')) {
        rows.push({ object: inst.id, property: `channel:${c.id}`, label: c.name });
      }
      for (const g of m?.groups ?? []) {
        rows.push({ object: inst.id, property: `group:${g.id}`, label: g.name });
      }
      for (const b of m?.skeleton.bones ?? []) {
        rows.push({ object: inst.id, property: `bone:${b.id}`, bone: b.id, label: b.name });
      }
      // A tree's level of detail and wind (the Trees section's sliders key the same tracks).
      if (m?.tree) for (const r of TREE_KEYED) rows.push({ object: inst.id, property: r.property, label: r.label });
    }
    rows.push({ header: 'Camera' });
    for (const p of CAMERA_PROPS) rows.push({ object: 'camera', property: p, label: LABELS[p] });
    return rows;
  }

  #render(tl, scene, inst, rows, state) {
    $('tl-fps').value = String(tl.fps);
    if (document.activeElement !== $('tl-frame-count')) $('tl-frame-count').value = tl.frameCount;
    $('tl-scrub').max = String(Math.max(0, tl.frameCount - 1));
    $('scene-instance').replaceChildren(...scene.instances.map((i) =>
      el('option', { value: i.id, selected: i.id === inst?.id }, `${i.id} · ${state.model(i.modelId)?.name ?? i.modelId}`)));
    $('scene-instance').disabled = scene.instances.length === 0;
    const width = this.lanesWidth - HEAD_PX;
    this.laneWidth = Math.max(50, width);
    this.#renderRuler(tl);
    // Rows are kept and updated in place, not made anew: a key set from one row's field redraws
    // the rows, and a field the animator has gone on to (Tab) must keep its focus and its text.
    const kept = this.rowElements ?? new Map();
    this.rowElements = new Map();
    const body = rows.map((r) => {
      const key = r.header ? `header:${r.header}` : `${r.bone ? 'bone' : 'track'}:${r.object}-${r.property}`;
      const old = kept.get(key);
      const row = old ? this.#updateRow(old, r, tl) : r.header ? el('div', { class: 'tl-row tl-header' }, r.header) : this.#trackRow(r, tl);
      this.rowElements.set(key, row);
      return row;
    });
    placeChildren($('tl-rows'), body);
    this.#showKeyEditor(tl);
  }

  /// A kept row brought up to date: its label, its key diamonds and whether it is animated.
  #updateRow(row, r, tl) {
    if (r.header) return row;
    setText(row.label, r.label);
    const keys = this.#laneDiamonds(r, tl);
    row.lane.replaceChildren(...keys);
    row.classList.toggle('animated', keys.length > 0);
    return row;
  }

  /// The diamonds of a row's keys.
  #laneDiamonds(r, tl) {
    if (r.bone) return rowKeys(tl, r.object, rowProperties(r)).map((k) => this.#keyDiamond(r, k, tl));
    const track = tl.tracks.find((t) => t.object === r.object && t.property === r.property);
    return (track?.keys ?? []).map((k) => this.#keyDiamond(r, { frame: k.frame, keys: [{ property: r.property, key: k }] }, tl));
  }

  #renderRuler(tl) {
    const n = tl.frameCount, w = this.laneWidth;
    const every = [1, 2, 5, 10, 12, 24, 25, 30, 50, 100, 250, 500, 1000].find((s) => (w / n) * s >= 28) ?? 1000;
    const ticks = [];
    for (let f = 0; f < n; f += every) ticks.push(el('span', { class: 'tick', style: `left:${frameX(f, n, w)}px` }, `${f}`));
    $('tl-ruler').replaceChildren(...ticks);
  }

  #trackRow(r, tl) {
    if (r.bone) return this.#boneRow(r, tl);
    const track = tl.tracks.find((t) => t.object === r.object && t.property === r.property);
    const id = `${r.object}-${r.property}`;
    const input = el('input', { type: 'number', step: 'any', class: 'tl-value', testid: `prop-${id}`,
      onchange: (e) => this.animator.setValue(r.object, r.property, +e.target.value) });
    const keyButton = el('button', { class: 'mini key-button', testid: `setkey-${id}`, title: 'Set a key at this frame',
      onclick: () => this.animator.setValue(r.object, r.property, +input.value, { key: true }) }, '◆');
    const lane = el('div', { class: 'tl-lane' }, ...this.#laneDiamonds(r, tl));
    const label = el('span', { class: 'tl-label' }, r.label);
    const row = el('div', { class: 'tl-row', 'data-object': r.object, 'data-property': r.property }, label, input, keyButton, lane);
    Object.assign(row, { valueInput: input, label, lane });
    row.classList.toggle('animated', Boolean(track?.keys.length));
    return row;
  }

  /// A bone's row: its pose (yaw · pitch · roll at this frame), ◆ keys all three here, and a
  /// diamond at every frame where any of its three tracks has a key.
  #boneRow(r, tl) {
    const keys = this.#laneDiamonds(r, tl);
    const value = el('span', { class: 'tl-value tl-pose', testid: `prop-${r.object}-${r.property}`, title: 'yaw · pitch · roll (degrees from rest)' });
    const keyButton = el('button', { class: 'mini key-button', testid: `setkey-${r.object}-${r.property}`, title: 'Key the bone\'s pose at this frame',
      onclick: () => {
        const p = this.core.bonePose(r.object, r.bone);
        this.studio.report(p.ok ? this.core.poseBone(r.object, r.bone, p.value.yaw, p.value.pitch, p.value.roll) : p);
        this.studio.requestFrame();
      } }, '◆');
    const lane = el('div', { class: 'tl-lane' }, ...keys);
    const label = el('span', { class: 'tl-label' }, r.label);
    const row = el('div', { class: 'tl-row', 'data-object': r.object, 'data-property': r.property, 'data-bone': r.bone },
      label, value, keyButton, lane);
    Object.assign(row, { poseValue: value, label, lane });
    row.classList.toggle('animated', keys.length > 0);
    return row;
  }

  /// `k`: {frame, keys: [{property, key}]}, the keys of the row's tracks at one frame, moved together.
  #keyDiamond(r, k, tl) {
    const selected = this.selectedKey && this.selectedKey.object === r.object &&
      this.selectedKey.property === r.property && this.selectedKey.frame === k.frame;
    const first = k.keys[0].key;
    const values = k.keys.map((x) => (r.bone ? `${x.property.split('.').pop()} ${fmt(x.key.value, 2)}` : fmt(x.key.value, 2))).join(', ');
    const d = el('div', { class: `key key-${first.interpolation}`, testid: `key-${r.object}-${r.property}-${k.frame}`,
      'aria-selected': String(Boolean(selected)), title: `frame ${k.frame}: ${values} (${first.interpolation})`,
      style: `left:${frameX(k.frame, tl.frameCount, this.laneWidth)}px` });
    d.addEventListener('pointerdown', (e) => {
      e.stopPropagation();
      d.setPointerCapture?.(e.pointerId);
      const lane = d.parentElement.getBoundingClientRect();
      let to = k.frame;
      const move = (ev) => {
        to = xFrame(ev.clientX - lane.left, tl.frameCount, this.laneWidth);
        d.style.left = `${frameX(to, tl.frameCount, this.laneWidth)}px`;
      };
      const up = () => {
        d.removeEventListener('pointermove', move);
        d.removeEventListener('pointerup', up);
        if (to !== k.frame && !moveDiamond(this.core, { object: r.object, property: r.property, frame: k.frame }, to).ok) {
          this.studio.status.info(`There is already a key at frame ${to}.`);
          to = k.frame;
        }
        this.selectedKey = { object: r.object, property: r.property, frame: to };
        this.studio.requestFrame();
      };
      d.addEventListener('pointermove', move);
      d.addEventListener('pointerup', up);
    });
    return d;
  }

  #showKeyEditor(tl) {
    const s = this.selectedKey;
    const keys = keysOfChoice(tl, this.selectedKey);
    const key = keys[0]?.key;
    $('key-editor').hidden = !key;
    if (!key) { this.selectedKey = null; return; }
    const row = [...$('tl-rows').children].find((r) => r.dataset.object === s.object && r.dataset.property === s.property);
    const label = row?.querySelector('.tl-label')?.textContent ?? LABELS[s.property] ?? s.property;
    $('key-title').textContent = `${s.object} ${label} · frame ${key.frame}`;
    // A bone's pose key is three values: the Bone pose fields edit them, the editor the timing.
    $('key-value').disabled = keys.length > 1;
    $('key-value').value = keys.length > 1 ? '' : fmt(key.value, 3);
    $('key-interp').value = key.interpolation;
    $('key-tension').value = key.tension;
    $('key-continuity').value = key.continuity;
    $('key-bias').value = key.bias;
    $('key-tcb').hidden = key.interpolation !== 'tcb';
  }

  #editKey() {
    const s = this.selectedKey;
    const keys = keysOfChoice(this.core.timelineInfo(), this.selectedKey);
    if (!s || keys.length === 0) return;
    const num = (id, lo, hi) => Math.min(hi, Math.max(lo, Number($(id).value) || 0));
    this.studio.report(easeDiamond(this.core, s, { value: Number($('key-value').value), interpolation: $('key-interp').value,
      tension: num('key-tension', -1, 1), continuity: num('key-continuity', -1, 1), bias: num('key-bias', -1, 1) }));
    this.studio.requestFrame();
  }

  #deleteKey() {
    const s = this.selectedKey;
    const keys = keysOfChoice(this.core.timelineInfo(), this.selectedKey);
    if (s && keys.length > 0 && this.studio.report(deleteDiamond(this.core, s))) this.selectedKey = null;
    this.studio.requestFrame();
  }

  /// The frame number, the playhead, play state and the values at this frame. It runs every
  /// frame of playback: only what moved is written (a write costs even when it changes nothing).
  #showFrame(state, playhead) {
    const f = playhead.frame;
    const tl = state.document.timeline;
    // The page's own elements, looked up once (a lookup searches the whole page).
    const e = (this.frameElements ??= Object.fromEntries(['tl-frame', 'tl-playhead', 'tl-play', 'tl-loop',
      'tl-camera-view', 'tl-rows', 'tl-scrub'].map((id) => [id, $(id)])));
    if (document.activeElement !== e['tl-frame']) setValue(e['tl-frame'], String(f));
    setValue(e['tl-scrub'], String(f));
    e['tl-playhead'].style.left = `${HEAD_PX + frameX(f, tl.frameCount, this.laneWidth ?? 50)}px`;
    setText(e['tl-play'], playhead.playing ? '❚❚' : '▶');
    setAttr(e['tl-play'], 'aria-pressed', String(playhead.playing));
    setAttr(e['tl-loop'], 'aria-pressed', String(playhead.loop));
    setAttr(e['tl-camera-view'], 'aria-pressed', String(playhead.cameraView));
    for (const row of e['tl-rows'].children) {
      if (row.poseValue) {
        const p = state.atFrame.bonePoses.find((b) => b.boneId === row.dataset.bone);
        setText(row.poseValue, p ? `${fmt(p.yaw)} · ${fmt(p.pitch)} · ${fmt(p.roll)}` : '');
      }
      if (!row.valueInput || document.activeElement === row.valueInput) continue;
      const v = state.valueAt(row.dataset.object, row.dataset.property);
      setValue(row.valueInput, v === undefined ? '' : fmt(v, 2));
    }
  }

  #bindScrub() {
    const ruler = $('tl-ruler');
    const at = (e) => xFrame(e.clientX - ruler.getBoundingClientRect().left, this.core.timelineInfo().frameCount, this.laneWidth ?? 50);
    ruler.addEventListener('pointerdown', (e) => {
      ruler.setPointerCapture?.(e.pointerId);
      this.animator.pause();
      this.animator.goToFrame(at(e));
      const move = (ev) => this.animator.goToFrame(at(ev));
      const up = () => { ruler.removeEventListener('pointermove', move); ruler.removeEventListener('pointerup', up); };
      ruler.addEventListener('pointermove', move);
      ruler.addEventListener('pointerup', up);
    });
    $('tl-rows').addEventListener('click', (e) => {
      const d = e.target.closest('.key');
      if (!d) return;
      const row = d.closest('.tl-row');
      const frame = Number(d.dataset.testid.split('-').at(-1));
      this.selectedKey = { object: row.dataset.object, property: row.dataset.property, frame };
      this.studio.requestFrame();
    });
  }

  #readOnionControls() {
    this.onion = { on: $('onion-toggle').checked, before: Math.round(+$('onion-before').value || 0),
      after: Math.round(+$('onion-after').value || 0), opacity: +$('onion-opacity').value };
    this.#showOnion();
  }

  #showOnion() {
    const o = this.onion;
    $('onion-toggle').checked = o.on;
    $('onion-before').value = o.before;
    $('onion-after').value = o.after;
    $('onion-opacity').value = o.opacity;
    this.core.setOnion(o.on ? o.before : 0, o.on ? o.after : 0, o.opacity);
    try { localStorage.setItem(ONION_KEY, JSON.stringify(o)); } catch { /* private mode */ }
    this.studio.requestFrame();
  }
}

/// `parent`'s children made `nodes`, in order, moving only what is out of place: a node that
/// stays where it is is never taken out of the page (which would drop its focus).
function placeChildren(parent, nodes) {
  let at = parent.firstChild;
  for (const node of nodes) {
    if (node === at) { at = at.nextSibling; continue; }
    parent.insertBefore(node, at);
  }
  while (at) { const next = at.nextSibling; at.remove(); at = next; }
}

function readOnion() {
  const fallback = { on: false, before: 2, after: 2, opacity: 0.35 };
  try { return { ...fallback, ...JSON.parse(localStorage.getItem(ONION_KEY) ?? '{}') }; } catch { return fallback; }
}
