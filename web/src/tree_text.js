// What the Trees section shows, without a page: which tree the panel is about, where a rule
// error's line and column are in the textarea's text, the error's wording, the keyable
// settings (level of detail, wind) with their ranges, and the counts line.

/// The levels of detail, by the value "tree:detail" takes (docs/trees.md, "Levels of detail").
export const DETAIL_NAMES = Object.freeze(['Global outline', 'Per branch', 'Every element']);

/// The settings keyed per tree instance at the current frame: property, label, range, step,
/// unit, and the treeInfo field holding the tree's value at rest.
export const TREE_KEYED = Object.freeze([
  { property: 'tree:detail', label: 'Level of detail', min: 0, max: 2, step: 1, unit: '', info: 'detail' },
  { property: 'tree:wind.strength', label: 'Wind strength', min: 0, max: 90, step: 0.5, unit: '°', info: 'windStrength' },
  { property: 'tree:wind.direction', label: 'Wind direction', min: 0, max: 360, step: 1, unit: '°', info: 'windDirection' },
  { property: 'tree:wind.gusts', label: 'Gusts', min: 0, max: 5, step: 0.05, unit: '/s', info: 'windGusts' },
]);

/// What a keyed value reads as: a level of detail by its name, any other with its unit.
export function keyedText(row, value) {
  if (!Number.isFinite(value)) return '—';
  if (row.property === 'tree:detail') return DETAIL_NAMES[Math.max(0, Math.min(2, Math.round(value)))];
  return `${+value.toFixed(row.step < 1 ? 2 : 0)}${row.unit}`;
}

/// The tree the panel shows: the selected model when it is a tree, else the timeline
/// instance's model when that is a tree; with the instance that keys it (the timeline's
/// instance when it is of that tree, else the tree's first instance, '' when it has none).
/// `models`: [{id, tree}], `instances`: [{id, modelId}]. Null when no tree is in view.
export function treeInView(models, instances, selectedModel, timelineInstance) {
  const isTree = (id) => models.some((m) => m.id === id && m.tree);
  const shown = instances.find((i) => i.id === timelineInstance);
  const modelId = isTree(selectedModel) ? selectedModel : shown && isTree(shown.modelId) ? shown.modelId : '';
  if (!modelId) return null;
  const instance = shown?.modelId === modelId ? shown : instances.find((i) => i.modelId === modelId);
  return { modelId, instanceId: instance?.id ?? '' };
}

/// The offset in `text` (UTF-16 units, as a textarea's selection counts) of line `line`,
/// column `column` (both from 1, columns counting characters as the core's reader does);
/// clamped to the line's end and the text's end.
export function caretOffset(text, line, column) {
  const lines = String(text).split('\n');
  const l = Math.max(1, Math.min(lines.length, Math.floor(Number(line) || 1)));
  let offset = 0;
  for (let i = 0; i < l - 1; i++) offset += lines[i].length + 1;
  const chars = [...lines[l - 1]];
  const c = Math.max(1, Math.min(chars.length + 1, Math.floor(Number(column) || 1)));
  return offset + chars.slice(0, c - 1).join('').length;
}

/// A refusal of the rules as the panel words it: "line L, column C: message" (the core's
/// message may carry its position already).
export function ruleErrorText({ error, line, column }) {
  const message = String(error ?? 'the rules could not be read');
  if (/^line \d+, column \d+: /.test(message) || !(line > 0)) return message;
  return `line ${line}, column ${column > 0 ? column : 1}: ${message}`;
}

const count = (n, one, many = `${one}s`) => `${Number(n).toLocaleString('en')} ${n === 1 ? one : many}`;

/// The tree's figures: "1,457 branches · oldest age 13 · highest order 6".
export function countsText(info) {
  return `${count(info.branches, 'branch', 'branches')} · oldest age ${info.oldestAge} · highest order ${info.highestOrder}`;
}

/// The repository's figures and, when the tree is drawn as sticks, what to do about it.
export function repositoryText(info) {
  const line = `Repository: ${count(info.repositoryBranches, 'branch drawing')}, ${count(info.repositoryFoliage, 'foliage drawing')}`;
  if (!info.sticks) return { line, note: '' };
  return { line, note: 'Drawn as sticks. Draw a branch as a model and mark it Branch in the Model panel (Tree repository).' };
}
