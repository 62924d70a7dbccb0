import test from 'node:test';
import assert from 'node:assert/strict';

import { BRUSH_KEY_BOUNDS, DEFAULT_BRUSH, rgbToHex, stepBrushOpacity, stepBrushSize } from '../src/brush.js';
import { readPenMode, writePenMode } from '../src/pen_mode.js';
import { MAX_RECENT_COLOURS, readRecentColours, withRecentColour } from '../src/recent_colours.js';
import { commandForKey } from '../src/shortcuts.js';

function memoryStorage(items = {}) {
  return { getItem: (k) => items[k] ?? null, setItem: (k, v) => { items[k] = String(v); }, items };
}

test('the brush keys: [ ] size, { } opacity (by character or, on other layouts, by the bracket keys), I eyedropper', () => {
  const k = (key, mods = {}) => commandForKey({ key, ...mods });
  assert.equal(k('['), 'brush.smaller');
  assert.equal(k(']'), 'brush.larger');
  assert.equal(k('{', { shiftKey: true }), 'brush.fainter');
  assert.equal(k('}', { shiftKey: true }), 'brush.stronger');
  assert.equal(k('i'), 'brush.eyedropper');
  assert.equal(k('I', { shiftKey: true }), 'brush.eyedropper');
  assert.equal(k('ü', { code: 'BracketLeft' }), 'brush.smaller');
  assert.equal(k('Ü', { code: 'BracketLeft', shiftKey: true }), 'brush.fainter');
  assert.equal(k('+', { code: 'BracketRight', shiftKey: true }), 'view.zoomIn', 'a character with a command keeps it');
  assert.equal(k('[', { ctrlKey: true }), null);
  assert.equal(k('[', { altKey: true }), null);
  assert.equal(k('i', { ctrlKey: true }), null);
});

test('[ and ] step Max width by about 1.25x on the slider\'s half pixels, Min width in proportion, within the panel\'s range', () => {
  const sizes = [];
  let b = { ...DEFAULT_BRUSH };
  for (let c = stepBrushSize(b, 1); c; c = stepBrushSize(b, 1)) { b = { ...b, ...c }; sizes.push(b.maxWidth); }
  assert.deepEqual(sizes, [7.5, 9.5, 12, 15, 19, 24, 30, 37.5, 47, 59, 74, 80]);
  assert.equal(b.maxWidth, BRUSH_KEY_BOUNDS.maxWidth[1]);
  assert.ok(Math.abs(b.minWidth / b.maxWidth - DEFAULT_BRUSH.minWidth / DEFAULT_BRUSH.maxWidth) < 0.01);
  for (let c = stepBrushSize(b, -1); c; c = stepBrushSize(b, -1)) {
    assert.ok(c.maxWidth < b.maxWidth && c.minWidth <= c.maxWidth);
    b = { ...b, ...c };
  }
  assert.equal(b.maxWidth, 0.5);
  assert.ok(b.minWidth >= BRUSH_KEY_BOUNDS.minWidth[0]);
  // Down and up again comes back to the same widths.
  let d = { ...DEFAULT_BRUSH, minWidth: 2, maxWidth: 20 };
  for (const dir of [1, 1, 1, -1, -1, -1]) d = { ...d, ...stepBrushSize(d, dir) };
  assert.equal(d.maxWidth, 20);
  assert.ok(Math.abs(d.minWidth - 2) < 0.05, `min width ${d.minWidth}`);
  assert.equal(stepBrushSize({ ...DEFAULT_BRUSH, maxWidth: 0.5, minWidth: 0.5 }, -1), null);
});

test('{ and } step opacity by 10% onto the tens, from 10% to opaque', () => {
  assert.deepEqual(stepBrushOpacity({ opacity: 1 }, -1), { opacity: 0.9 });
  assert.equal(stepBrushOpacity({ opacity: 1 }, 1), null);
  assert.deepEqual(stepBrushOpacity({ opacity: 0.25 }, 1), { opacity: 0.3 });
  assert.deepEqual(stepBrushOpacity({ opacity: 0.25 }, -1), { opacity: 0.2 });
  assert.equal(stepBrushOpacity({ opacity: 0.1 }, -1), null);
  assert.equal(stepBrushOpacity({ opacity: 0.05 }, -1), null, 'below 10% only by the slider');
  assert.deepEqual(stepBrushOpacity({ opacity: 0.05 }, 1), { opacity: 0.1 });
  let b = { opacity: 0.1 };
  for (let i = 0; i < 9; i++) b = stepBrushOpacity(b, 1);
  assert.equal(b.opacity, 1);
});

test('recent colours: newest first, each once whatever its case, at most eight, bad entries dropped', () => {
  let list = [];
  for (const c of ['#ff0000', '#00FF00', '#0000ff', '#FF0000', 'red', '#12345']) list = withRecentColour(list, c);
  assert.deepEqual(list, ['#ff0000', '#0000ff', '#00ff00']);
  for (let i = 0; i < 12; i++) list = withRecentColour(list, rgbToHex(i / 11, 0.5, 0));
  assert.equal(list.length, MAX_RECENT_COLOURS);
  assert.equal(list[0], '#ff8000');
  const storage = memoryStorage({ 'inkbetween.recentColours': JSON.stringify(['#AA0000', 'nope', '#aa0000', '#00bb00', 7]) });
  assert.deepEqual(readRecentColours(storage), ['#aa0000', '#00bb00']);
  assert.deepEqual(readRecentColours(memoryStorage({ 'inkbetween.recentColours': '{not json' })), []);
});

test('pen mode is remembered with whether a pen was ever seen; anything else reads as off', () => {
  const storage = memoryStorage();
  assert.deepEqual(readPenMode(storage), { penMode: false, penSeen: false });
  writePenMode({ penMode: true, penSeen: true }, storage);
  assert.deepEqual(readPenMode(storage), { penMode: true, penSeen: true });
  writePenMode({ penMode: false, penSeen: true }, storage);
  assert.deepEqual(readPenMode(storage), { penMode: false, penSeen: true });
  assert.deepEqual(readPenMode(memoryStorage({ 'inkbetween.penMode': '"yes"' })), { penMode: false, penSeen: false });
  assert.deepEqual(readPenMode(memoryStorage({ 'inkbetween.penMode': '{' })), { penMode: false, penSeen: false });
});

test('colours in 0..1 become #rrggbb, out of range clamped', () => {
  assert.equal(rgbToHex(1, 0.5, 0), '#ff8000');
  assert.equal(rgbToHex(-1, 2, NaN), '#00ff00');
});

test('every shortcut in the one table does what the ? sheet says, and no key means two things', async () => {
  const { SHORTCUTS, commandForKey, shortcutSections } = await import('../src/shortcuts.js');
  const seen = new Map();
  for (const s of SHORTCUTS.filter((x) => x.key)) {
    const ctrl = (s.mod ?? '').includes('ctrl'), shift = (s.mod ?? '').includes('shift') || s.shift === true;
    assert.equal(commandForKey({ key: s.key, code: '', ctrlKey: ctrl, metaKey: false, shiftKey: shift, altKey: false }), s.command, `${s.mod ?? ''} ${s.key}`);
    const combo = `${s.mod ?? ''} ${s.key}`;
    assert.ok(!seen.has(combo) || seen.get(combo) === s.command, `${combo} means ${seen.get(combo)} and ${s.command}`);
    seen.set(combo, s.command);
  }
  const listed = shortcutSections().flatMap((sec) => sec.rows);
  assert.equal(listed.length, SHORTCUTS.filter((s) => s.keys).length, 'the sheet lists every row of the table');
  for (const r of listed) assert.ok(r.what.length > 0, `${r.keys} says what it does`);
  // Each command of the table is listed on a row (its own or the row above it).
  let lastListed = null;
  for (const s of SHORTCUTS) { if (s.keys) lastListed = s; else if (s.key) assert.equal(s.section, lastListed.section, `${s.key} sits under a listed row`); }
  assert.equal(commandForKey({ key: 'p', altKey: true }), null, 'Alt is the oversketch modifier');
  assert.equal(commandForKey({ key: '=', ctrlKey: true }), null, 'Ctrl+= stays the browser zoom');
  assert.equal(commandForKey({ key: 'ü', code: 'BracketLeft' }), 'brush.smaller', 'the bracket key on another layout');
  assert.equal(commandForKey({ key: 'Ü', code: 'BracketLeft', shiftKey: true }), 'brush.fainter');
});
