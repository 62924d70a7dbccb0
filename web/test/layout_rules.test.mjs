// The layout's rules without a browser: which panel sections a tool opens, which layout a screen
// gets, whether the timeline's rows show, and which theme applies (docs/ui.md, "Layout").
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { isOpen, TOOL_SECTIONS, toolSections } from '../src/panel_sections.js';
import { layoutFor, timelineOpenByDefault } from '../src/layout.js';
import { chosenTheme } from '../src/theme.js';

test('the pen opens the brush first, not the models; with a model Pose leads; in camera view Bone pose', () => {
  assert.deepEqual(toolSections('pen'), ['brush', 'drawing', 'fill']);
  assert.ok(!toolSections('pen').includes('models'));
  assert.deepEqual(toolSections('pen', { model: true }), ['pose', 'brush', 'drawing', 'fill']);
  assert.deepEqual(toolSections('select', { model: true, camera: true }), ['bone-pose', 'selection', 'models', 'sorting']);
  assert.deepEqual(toolSections('pose', { model: true }), ['bone-pose', 'pose'], 'no section twice');
  assert.deepEqual(toolSections('pose', { camera: true }), ['bone-pose', 'pose']);
  assert.deepEqual(toolSections('nope'), [], 'an unknown tool opens nothing');
  assert.deepEqual(toolSections('pen', { model: true, tree: true }), ['trees', 'brush', 'drawing', 'fill'], 'a tree has no extremes to pose: Trees leads');
  assert.deepEqual(toolSections('select', { camera: true, tree: true }), ['trees', 'selection', 'models', 'sorting']);
  assert.deepEqual(toolSections('pen', { model: true, gas: true }), ['gas', 'pose', 'brush', 'drawing', 'fill'],
    'a phenomenon: Gas leads, then Pose for its path extremes');
  assert.deepEqual(toolSections('pose', { model: true, gas: true }), ['gas', 'bone-pose', 'pose'], 'no section twice');
});

test('every tool has its own sections, named as the panel names them', async () => {
  const { readFileSync } = await import('node:fs');
  const html = readFileSync(new URL('../../public/index.html', import.meta.url), 'utf8');
  const names = new Set([...html.matchAll(/<section data-section="([a-z-]+)"/g)].map((m) => m[1]));
  for (const tool of ['pen', 'eraser', 'select', 'group', 'deform', 'bone', 'pose']) {
    assert.ok(TOOL_SECTIONS[tool].length > 0, tool);
    for (const s of TOOL_SECTIONS[tool]) assert.ok(names.has(s), `${tool}: ${s} is a section of the panel`);
  }
});

test('a heading clicked is remembered for its tool; other tools keep their default', () => {
  const remembered = { pen: { models: true, brush: false } };
  assert.equal(isOpen('models', 'pen', {}, remembered), true);
  assert.equal(isOpen('brush', 'pen', {}, remembered), false);
  assert.equal(isOpen('models', 'eraser', {}, remembered), false);
  assert.equal(isOpen('eraser', 'eraser', {}, remembered), true);
  assert.equal(isOpen('brush', 'pen', {}, { pen: { brush: 'yes' } }), true, 'a non-boolean is no choice');
  assert.equal(isOpen('brush', 'pen', {}, null), true);
});

test('desk, tablet or phone from the window and the pointer', () => {
  assert.equal(layoutFor({ width: 1366, height: 768, coarse: false }), 'desk');
  assert.equal(layoutFor({ width: 1000, height: 920, coarse: false }), 'desk');
  assert.equal(layoutFor({ width: 1366, height: 1024, coarse: true }), 'tablet');
  assert.equal(layoutFor({ width: 1024, height: 768, coarse: true }), 'tablet');
  assert.equal(layoutFor({ width: 768, height: 1024, coarse: true }), 'tablet');
  assert.equal(layoutFor({ width: 900, height: 700, coarse: false }), 'tablet', 'a narrow window gets the drawer');
  assert.equal(layoutFor({ width: 390, height: 844, coarse: true }), 'phone');
  assert.equal(layoutFor({ width: 844, height: 390, coarse: true }), 'phone');
  assert.equal(timelineOpenByDefault('desk'), true);
  assert.equal(timelineOpenByDefault('tablet'), false);
  assert.equal(timelineOpenByDefault('phone'), false);
});

test('the theme: the saved choice, else the system preference; junk is no choice', () => {
  assert.equal(chosenTheme('dark', false), 'dark');
  assert.equal(chosenTheme('light', true), 'light');
  assert.equal(chosenTheme(null, true), 'dark');
  assert.equal(chosenTheme('purple', false), 'light');
  assert.equal(chosenTheme(undefined, false), 'light');
});
