// Small DOM helpers shared by the panels.
export const $ = (id) => document.querySelector(`[data-testid="${id}"]`);

/// el('button', {testid: 'x', title: 'y', onclick}, 'text', child...)
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'testid') e.dataset.testid = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (k === 'class') e.className = v;
    else if (k in e && typeof v !== 'string') e[k] = v;
    else e.setAttribute(k, v === true ? '' : v);
  }
  e.append(...children.filter((c) => c !== null && c !== undefined && c !== false));
  return e;
}

/// Replaces `label`'s text by an input; Enter or leaving it commits, Escape cancels.
export function editInline(label, value, commit) {
  const input = el('input', { type: 'text', value, class: 'inline-edit', testid: 'inline-edit' });
  let done = false;
  const finish = (ok) => {
    if (done) return;
    done = true;
    input.replaceWith(label);
    const v = input.value.trim();
    if (ok && v && v !== value) commit(v);
  };
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') finish(true);
    if (e.key === 'Escape') finish(false);
    e.stopPropagation();
  });
  input.addEventListener('blur', () => finish(true));
  label.replaceWith(input);
  input.focus();
  input.select();
}

/// What a panel drew from, to redraw only when it moves: `changed(values)` compares each value
/// with the last call's (===, or element by element for an array: a slider's coords), and
/// remembers them. Parts of the state are new objects only when they changed, so a part itself
/// is a value here.
export class Watch {
  constructor() { this.last = null; }
  changed(values) {
    const same = this.last && this.last.length === values.length && values.every((v, i) => sameValue(v, this.last[i]));
    this.last = values;
    return !same;
  }
}

function sameValue(a, b) {
  if (a === b) return true;
  return Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((x, i) => x === b[i]);
}

/// Writes that skip a value already shown: panels refreshed every frame of playback or of a
/// slider drag write mostly what is there already, and each write costs DOM work.
export function setText(e, text) { if (e.textContent !== text) e.textContent = text; }
export function setValue(input, value) { if (input.value !== value) input.value = value; }
export function setAttr(e, name, value) { if (e.getAttribute(name) !== value) e.setAttribute(name, value); }

export const fmt = (v, digits = 1) => String(+Number(v).toFixed(digits));
