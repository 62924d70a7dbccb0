// The Models section's Emotion groups (docs/faces.md "Emotion groups"): the selected model's
// named sets of emotion degrees, made from its instance's values at the playhead (New from
// current), renamed, deleted, and applied to that instance at the playhead with an amount
// 0-100 % (keys every member). The instance is the timeline's when it shows this model, else
// the model's first. Every control is a button, input or slider, so Tab and Enter reach all.
import { $, editInline, el, fmt, setText, Watch } from './dom.js';

export class EmotionGroupsPanel {
  constructor(studio, onChange) {
    this.studio = studio;
    this.core = studio.core;
    this.onChange = onChange;  // after each change the panel makes
    this.watch = new Watch();
    this.selected = '';        // the group Apply applies
  }

  bind() {
    $('emotion-group-new').addEventListener('click', () => this.newFromCurrent($('emotion-group-name').value));
    $('emotion-group-name').addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.newFromCurrent(e.target.value);
      e.stopPropagation();  // typing a name is not a shortcut
    });
    $('emotion-group-amount').addEventListener('input', (e) => this.#showAmount(e.target.value));
    $('emotion-group-apply').addEventListener('click', () => this.apply(this.selected, $('emotion-group-amount').value));
  }

  /// A group of the selected model from its instance's emotion values at the playhead; its id or ''.
  newFromCurrent(name) {
    const m = this.#model();
    if (!m) return '';
    const instance = this.core.hierarchyInstance(m.id);
    if (!instance) {
      this.studio.status.info('Add an instance of this model (Timeline, + Instance) and set its emotion channels first.');
      return '';
    }
    const given = String(name ?? '').trim() || `expression ${m.emotionGroups.length + 1}`;
    const r = this.core.newEmotionGroup(instance, given);
    if (!this.studio.report(r, 'No emotion group was made: ')) return this.#act('');
    $('emotion-group-name').value = '';
    this.selected = r.value;
    const g = this.core.modelInfo(m.id)?.emotionGroups.find((x) => x.id === r.value);
    this.studio.status.info(`Emotion group “${given}”: ${describe(m, g)}.`);
    return this.#act(r.value);
  }

  rename(groupId, name) {
    const m = this.#model();
    if (!m) return false;
    const before = m.emotionGroups.find((g) => g.id === groupId)?.name;
    const ok = this.studio.report(this.core.renameEmotionGroup(m.id, groupId, String(name)), 'The group was not renamed: ');
    // The status line still named the group as it was made; it now says what changed.
    if (ok) this.studio.status.info(`Emotion group “${before}” renamed “${String(name).trim()}”.`);
    return this.#act(ok);
  }

  remove(groupId) {
    const m = this.#model();
    if (!m) return false;
    const ok = this.studio.report(this.core.deleteEmotionGroup(m.id, groupId));
    if (ok && this.selected === groupId) this.selected = '';
    return this.#act(ok);
  }

  /// Keys the group's members on the model's instance at the playhead at degree x amount %.
  apply(groupId, amount) {
    const m = this.#model();
    const g = m?.emotionGroups.find((x) => x.id === groupId);
    if (!g) {
      this.studio.status.info('Choose an emotion group first (click its name).');
      return false;
    }
    const instance = this.core.hierarchyInstance(m.id);
    if (!instance) {
      this.studio.status.info('Add an instance of this model (Timeline, + Instance) to key the expression on.');
      return false;
    }
    const r = this.core.applyEmotionGroup(instance, g.id, Number(amount));
    const ok = this.studio.report(r, `“${g.name}” was not applied: `);
    if (ok) this.studio.status.info(`“${g.name}” at ${fmt(amount, 0)} %: keyed at frame ${fmt(this.core.currentFrame(), 2)}.`);
    return this.#act(ok);
  }

  select(groupId) {
    this.selected = groupId;
    this.#act(true);
  }

  /// The list when the selected model's groups (or the selection) changed.
  refresh(state) {
    const m = state.selectedModel();
    if (!this.watch.changed([m, this.selected])) return;
    const groups = m?.emotionGroups ?? [];
    if (!groups.some((g) => g.id === this.selected)) this.selected = groups[0]?.id ?? '';
    $('emotion-group-list').replaceChildren(...groups.map((g) => this.#row(m, g)));
    if (m && groups.length === 0) {
      $('emotion-group-list').append(el('li', { class: 'empty' }, 'None yet: set the instance’s emotion channels, then New from current'));
    }
    for (const id of ['emotion-group-new', 'emotion-group-name']) $(id).disabled = !m;
    for (const id of ['emotion-group-apply', 'emotion-group-amount']) $(id).disabled = !this.selected;
    const chosen = groups.find((g) => g.id === this.selected);
    setText($('emotion-group-members'), chosen ? `${chosen.name}: ${describe(m, chosen)}` : '');
  }

  #row(m, g) {
    const name = el('button', { class: 'name link', testid: `emotion-group-select-${g.id}`, 'aria-pressed': String(g.id === this.selected),
      title: 'Choose it for Apply', onclick: () => this.select(g.id) }, g.name);
    return el('li', { testid: `emotion-group-${g.id}`, 'aria-selected': String(g.id === this.selected) },
      name, el('span', { class: 'count' }, `${g.members.length}`),
      el('button', { class: 'mini', testid: `emotion-group-rename-${g.id}`, title: 'Rename',
        onclick: () => editInline(name, g.name, (v) => this.rename(g.id, v)) }, '✎'),
      el('button', { class: 'mini', testid: `emotion-group-delete-${g.id}`, title: 'Delete the group (keys made with it stay)',
        onclick: () => this.remove(g.id) }, '×'));
  }

  /// Moves the Amount slider (0-100 %), as dragging it does.
  setAmount(v) {
    $('emotion-group-amount').value = String(v);
    this.#showAmount($('emotion-group-amount').value);
  }

  #showAmount(v) { setText($('emotion-group-amount-value'), `${fmt(v, 0)} %`); }

  #model() { return this.core.modelInfo(this.core.selectedModel()); }

  #act(result) {
    this.onChange();
    this.studio.requestFrame();
    return result;
  }
}

/// "smile 70 %, brows up 40 %": a group's members by channel name.
function describe(model, group) {
  if (!group) return '';
  if (group.members.length === 0) return 'no channels left';
  const name = (id) => model.channels.find((c) => c.id === id)?.name ?? id;
  return group.members.map((d) => `${name(d.channelId)} ${fmt(d.degree, 2)} %`).join(', ');
}
