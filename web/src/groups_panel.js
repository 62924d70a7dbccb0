// The Groups section: lasso or box picking for the Group tool, the numeric transform of the
// picked points about the pivot, saving the pick as a named group ("only in this group"), and
// the groups of the drawing edited: click restores, double-click renames, a parent picker links
// the hierarchy, ⚓ puts the anchor at the pivot, ∠ opens the group's joint limits (on/off, min and
// max degrees relative to its parent), × deletes. Every call is the core's; a refusal shows the
// core's message in the status line and changes nothing.
import { $, editInline, el, fmt, Watch } from './dom.js';

const TRANSFORM_FIELDS = { dx: 'point-dx', dy: 'point-dy', rotate: 'point-rotate', scaleX: 'point-sx', scaleY: 'point-sy' };
const IDENTITY = { dx: 0, dy: 0, rotate: 0, scaleX: 1, scaleY: 1 };

export class GroupsPanel {
  constructor(studio, panels) {
    this.studio = studio;
    this.core = studio.core;
    this.panels = panels;
    this.watch = new Watch();
    this.shownToolMessage = '';
    this.limitsGroup = '';  // the group whose joint limits the form shows ("" = none)
  }

  bind() {
    for (const b of document.querySelectorAll('[data-pick-shape]')) {
      b.addEventListener('click', () => this.setPickShape(b.dataset.pickShape));
    }
    $('point-apply').addEventListener('click', () => this.applyTransformFields());
    $('point-pivot-set').addEventListener('click', () => this.setPivot(+$('point-pivot-x').value, +$('point-pivot-y').value));
    $('group-save').addEventListener('click', () => {
      if (this.save($('group-name').value.trim(), $('group-exclusive').checked)) $('group-name').value = '';
    });
    $('group-name').addEventListener('keydown', (e) => { if (e.key === 'Enter') $('group-save').click(); });
    $('group-show-structure').addEventListener('input', (e) => this.panels.setBrush({ showStructure: e.target.checked }));
    $('group-limits-set').addEventListener('click', () => this.applyLimitFields());
    $('group-limits-on').addEventListener('change', () => this.applyLimitFields());
    for (const id of ['group-limit-min', 'group-limit-max']) {
      $(id).addEventListener('keydown', (e) => { if (e.key === 'Enter') this.applyLimitFields(); });
    }
  }

  /// Shows the joint limits form for group `id` ("" hides it).
  showLimits(id) {
    this.limitsGroup = String(id ?? '');
    this.watch.last = null;  // the rows show which group's limits are open
    this.studio.requestFrame();
  }

  /// The group's joint limits: on or off, least and greatest angle (degrees from its parent).
  setLimits(id, on, min, max) { return this.#check(this.core.setGroupLimits(String(id), Boolean(on), +min, +max)); }

  /// The form's limits; empty fields are not numbers and are refused before the core is asked.
  applyLimitFields() {
    const min = $('group-limit-min').value.trim(), max = $('group-limit-max').value.trim();
    if (min === '' || max === '' || !Number.isFinite(+min) || !Number.isFinite(+max)) {
      this.studio.status.error('Joint limits need a number of degrees for min and max.');
      return false;
    }
    const ok = this.setLimits(this.limitsGroup, $('group-limits-on').checked, +min, +max);
    if (!ok) this.#showLimits(this.core.groups());  // refused: the fields show the limits kept
    return ok;
  }

  setPickShape(shape) { return this.#check(this.core.setPickShape(String(shape))); }

  /// Moves, turns (degrees) and scales the picked points about the pivot: one undo step.
  transform(t = {}) {
    const v = { ...IDENTITY, ...t };
    return this.#check(this.core.transformPoints(+v.dx, +v.dy, +v.rotate, +v.scaleX, +v.scaleY));
  }

  /// The numeric fields' transform; the fields go back to "no change" once it is done.
  applyTransformFields() {
    const t = Object.fromEntries(Object.entries(TRANSFORM_FIELDS).map(([k, id]) => [k, $(id).value.trim() === '' ? NaN : +$(id).value]));
    const ok = this.transform(t);
    if (ok) for (const [k, id] of Object.entries(TRANSFORM_FIELDS)) $(id).value = IDENTITY[k];
    return ok;
  }

  setPivot(x, y) { return this.#check(this.core.setPointPivot(+x, +y)); }

  save(name, exclusive = false) {
    const r = this.core.saveGroup(String(name), Boolean(exclusive));
    if (!this.#check(r)) return '';
    this.studio.status.info(`Saved group “${name}”.`);
    return r.value;
  }

  /// Picks the group's points in the drawing edited, with its anchor as the pivot.
  restore(id) {
    const ok = this.#check(this.core.restoreGroup(id));
    if (ok && !['group', 'deform'].includes(this.panels.tool)) this.panels.setTool('group');
    return ok;
  }

  rename(id, name) { return this.#check(this.core.renameGroup(id, String(name))); }
  remove(id) { return this.#check(this.core.deleteGroup(id)); }
  setParent(id, parentId) { return this.#check(this.core.setGroupParent(id, parentId ?? '')); }

  /// The anchor at (x, y), or at the pivot when no point is given.
  setAnchor(id, x, y) {
    const [px, py] = x === undefined ? this.core.pointPivot() : [x, y];
    return this.#check(this.core.setGroupAnchor(id, +px, +py));
  }

  /// The pick, the pivot and the groups of the drawing edited, when they moved.
  refresh(state, changed) {
    const tools = state.tools;
    this.#showToolMessage(tools.toolMessage);
    const showStructure = Boolean(this.panels.brush.showStructure);
    if (!this.watch.changed([state.document.groups, tools.pickedPointCount, tools.pointPivot, tools.pickShape,
      tools.restoredGroup, showStructure])) return;
    const groups = state.document.groups;
    const picked = tools.pickedPointCount;
    const pivot = picked ? tools.pointPivot : null;
    $('group-pick-count').textContent = picked ? `${picked} points picked` : '';
    for (const b of document.querySelectorAll('[data-pick-shape]')) {
      b.setAttribute('aria-checked', String(b.dataset.pickShape === tools.pickShape));
    }
    for (const id of ['point-apply', 'point-pivot-set', 'group-save']) $(id).disabled = picked === 0;
    for (const [axis, id] of [[0, 'point-pivot-x'], [1, 'point-pivot-y']]) {
      if (document.activeElement !== $(id)) $(id).value = pivot ? fmt(pivot[axis], 2) : '';
    }
    $('group-show-structure').checked = showStructure;
    if (tools.restoredGroup && tools.restoredGroup !== this.lastRestored) this.limitsGroup = tools.restoredGroup;
    this.lastRestored = tools.restoredGroup;
    this.#showList(groups, tools.restoredGroup, picked);
    this.#showLimits(groups);
  }

  #showLimits(groups) {
    const g = groups.find((x) => x.id === this.limitsGroup);
    $('group-limits').hidden = !g;
    if (!g) return;
    $('group-limits-name').textContent = g.name;
    $('group-limits-on').checked = g.limits.on;
    for (const [id, v] of [['group-limit-min', g.limits.min], ['group-limit-max', g.limits.max]]) {
      if (document.activeElement !== $(id)) $(id).value = fmt(v, 3);
      $(id).disabled = !g.limits.on;
    }
  }

  #showList(groups, restored, picked) {
    const rows = groups.map((g) => {
      const name = el('span', { class: 'name', title: 'Click to pick its points, double-click to rename' }, g.name);
      name.addEventListener('dblclick', (e) => { e.stopPropagation(); editInline(name, g.name, (v) => this.rename(g.id, v)); });
      const parent = el('select', { class: 'parent', testid: `group-parent-${g.id}`, title: 'Hangs from', 'aria-label': `Parent of ${g.name}`,
        onchange: (e) => this.setParent(g.id, e.target.value) },
      el('option', { value: '' }, '— root'),
      ...groups.filter((o) => o.id !== g.id).map((o) => el('option', { value: o.id, selected: o.id === g.parentId }, `↳ ${o.name}`)));
      return el('li', { testid: `group-${g.id}`, 'aria-selected': String(g.id === restored && picked > 0),
        title: `anchor ${fmt(g.anchor[0])}, ${fmt(g.anchor[1])}`,
        onclick: (ev) => { if (!['BUTTON', 'SELECT', 'OPTION', 'INPUT'].includes(ev.target.tagName)) this.restore(g.id); } },
      name, parent,
      el('button', { class: 'mini', testid: `group-limits-${g.id}`, 'aria-pressed': String(g.id === this.limitsGroup),
        title: g.limits.on ? `Joint limits ${fmt(g.limits.min)}° to ${fmt(g.limits.max)}°` : 'Joint limits (off)',
        onclick: () => this.showLimits(g.id === this.limitsGroup ? '' : g.id) }, g.limits.on ? '∠•' : '∠'),
      el('button', { class: 'mini', testid: `group-anchor-${g.id}`, title: 'Put the anchor (what children hang from) at the pivot',
        disabled: picked === 0, onclick: () => this.setAnchor(g.id) }, '⚓'),
      el('button', { class: 'mini', testid: `group-delete-${g.id}`, title: 'Delete group (its children hang from its parent)',
        onclick: () => this.remove(g.id) }, '×'));
    });
    if (rows.length === 0) rows.push(el('li', { class: 'empty' }, 'No groups: pick points, name them, Save'));
    $('group-list').replaceChildren(...rows);
  }

  /// Why the last Group or Deform gesture did nothing, once per new message.
  #showToolMessage(m) {
    if (m && m !== this.shownToolMessage) this.studio.status.error(capitalise(m));
    this.shownToolMessage = m;
  }

  #check(result) {
    const ok = this.studio.report(result);
    this.studio.requestFrame();
    return ok;
  }
}

export const capitalise = (s) => (s ? s[0].toUpperCase() + s.slice(1) : s);
