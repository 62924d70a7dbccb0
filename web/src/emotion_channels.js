// The Models panel's facial emotion channels (docs/faces.md, "Blend and mixing"): a channel of
// some parts only, made with a name and the parts ticked, and its parts changed later. The core
// checks every part and says why it refuses.
import { $, el } from './dom.js';

/// Checkboxes of the model's parts, `ticked` ticked; `prefix` names their test ids.
export function partBoxes(parts, ticked, prefix) {
  return parts.map((p) => el('label', { class: 'emotion-part' },
    el('input', { type: 'checkbox', value: p.id, testid: `${prefix}${p.id}`, checked: ticked.includes(p.id) }), p.name));
}

/// The ids ticked among `root`'s checkboxes.
export function tickedParts(root) {
  return [...root.querySelectorAll('input[type=checkbox]')].filter((b) => b.checked).map((b) => b.value);
}

/// The creation row's parts, kept ticked across redraws while the model's parts stay the same.
export function showEmotionForm(m) {
  const box = $('emotion-parts');
  const parts = m?.parts ?? [];
  const key = parts.map((p) => `${p.id}:${p.name}`).join('|');
  if (box.dataset.parts === key) return;
  const ticked = tickedParts(box);
  box.dataset.parts = key;
  box.replaceChildren(...partBoxes(parts, ticked, 'emotion-part-'));
  $('emotion-add').disabled = !m || parts.length === 0;
  $('emotion-add').title = parts.length ? '' : 'Make parts first (eyes, mouth, ...): an emotion channel is of some parts';
}

/// Adds the emotion channel the row describes; the result for the status line.
export function addEmotionChannel(core, m) {
  const name = $('emotion-name').value.trim() || `emotion ${m.channels.length - 1}`;
  const r = core.addEmotionChannel(m.id, name, tickedParts($('emotion-parts')));
  if (r.ok) $('emotion-name').value = '';
  return r;
}

/// The editing row of one emotion channel's parts: checkboxes and a Set button.
export function emotionPartsEditor(core, m, c, done) {
  const row = el('div', { class: 'emotion-edit', testid: `channel-parts-edit-${c.id}` },
    ...partBoxes(m.parts, c.parts, `channel-part-${c.id}-`));
  row.append(el('button', { class: 'mini', testid: `channel-parts-set-${c.id}`,
    onclick: () => done(core.setEmotionChannelParts(m.id, c.id, tickedParts(row))) }, 'Set'));
  return row;
}
