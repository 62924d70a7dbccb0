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

/// Re-renders only when `signature` changed since the last call for this key.
export class RenderGate {
  constructor() { this.last = new Map(); }
  changed(key, signature) {
    if (this.last.get(key) === signature) return false;
    this.last.set(key, signature);
    return true;
  }
}

export const fmt = (v, digits = 1) => String(+Number(v).toFixed(digits));
