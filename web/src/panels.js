// The toolbar, tool rail and properties panel: each control shows a setting and changes it.
import { applyBrush, DEFAULT_BRUSH, hexToRgb, mergeBrush } from './brush.js';
import { setText, Watch } from './dom.js';

const SETTINGS_KEY = 'inkbetween.brush';
const $ = (id) => document.querySelector(`[data-testid="${id}"]`);

export class Panels {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.brush = mergeBrush(DEFAULT_BRUSH, readSaved());
    this.tool = 'pen';
    this.watch = new Watch();
    this.everyWatch = new Watch();
  }

  bind(commands, examples) {
    for (const b of document.querySelectorAll('[data-tool]')) {
      b.addEventListener('click', () => this.setTool(b.dataset.tool));
    }
    const clickable = {
      undo: 'edit.undo', redo: 'edit.redo', 'zoom-in': 'view.zoomIn', 'zoom-out': 'view.zoomOut',
      'rotation-reset': 'view.resetRotation',
      fit: 'view.fit', 'selection-all': 'selection.all', 'selection-delete': 'selection.delete',
      'selection-duplicate': 'selection.duplicate', 'selection-close': 'selection.toggleClosed',
    };
    for (const [id, name] of Object.entries(clickable)) $(id).addEventListener('click', commands[name]);
    $('selection-thinner').addEventListener('click', () => this.#scaleSelection(0.8));
    $('selection-thicker').addEventListener('click', () => this.#scaleSelection(1.25));
    const everyExtreme = () => !$('selection-every-extreme-row').hidden && $('selection-every-extreme').checked;
    $('selection-color').addEventListener('input', (e) => {
      this.studio.report(this.core.setSelectionColor(...hexToRgb(e.target.value), 1, everyExtreme()));
      this.studio.requestFrame();
    });
    $('selection-fill').addEventListener('input', (e) => {
      this.studio.report(this.core.setSelectionFill(true, ...hexToRgb(e.target.value), 1, everyExtreme()));
      this.studio.requestFrame();
    });
    $('selection-unfill').addEventListener('click', () => {
      this.studio.report(this.core.setSelectionFill(false, 0, 0, 0, 1, everyExtreme()));
      this.studio.requestFrame();
    });

    const inputs = {
      'brush-color': ['color', 'value'], 'width-min': ['minWidth', 'number'],
      'width-max': ['maxWidth', 'number'], 'pressure-enabled': ['pressure', 'checked'],
      'pressure-gamma': ['gamma', 'number'], 'pressure-opacity': ['pressureOpacity', 'checked'],
      stabiliser: ['stabiliser', 'number'], tolerance: ['tolerance', 'number'],
      'fill-closed': ['fillClosed', 'checked'], 'fill-color': ['fillColor', 'value'],
      'eraser-size': ['eraserSize', 'number'], 'show-structure': ['showStructure', 'checked'],
      'oversketch-enabled': ['oversketch', 'checked'],
    };
    this.inputs = inputs;
    for (const [id, [key, kind]] of Object.entries(inputs)) {
      $(id).addEventListener('input', (e) => {
        const v = kind === 'checked' ? e.target.checked : kind === 'number' ? +e.target.value : e.target.value;
        this.setBrush({ [key]: v });
      });
    }
    for (const b of document.querySelectorAll('.segmented [data-mode]')) {
      b.addEventListener('click', () => this.setBrush({ eraserMode: b.dataset.mode }));
    }
    this.#bindFileMenu(commands, examples);
    this.setBrush({});
    this.setTool(this.tool);
    this.studio.onFrame((state, changed) => this.refresh(state, changed));
  }

  /// The core decides which names are tools; a refusal changes nothing.
  setTool(name) {
    if (!this.core.setTool(String(name)).ok) return false;
    this.tool = name;
    this.onToolChosen?.(name);
    document.body.dataset.tool = name;
    for (const b of document.querySelectorAll('[data-tool]')) {
      b.setAttribute('aria-pressed', String(b.dataset.tool === name));
    }
    this.studio.requestFrame();
    return true;
  }

  setBrush(changes) {
    this.brush = mergeBrush(this.brush, changes);
    const refused = applyBrush(this.core, this.brush);
    if (refused) this.studio.report({ ok: false, error: refused });
    try { localStorage.setItem(SETTINGS_KEY, JSON.stringify(this.brush)); } catch { /* private mode */ }
    this.#showBrush();
    this.studio.requestFrame();
    return { ...this.brush };
  }

  /// The figures of the last frame, written a few times a second (a text written every frame
  /// costs the page more than the rest of an idle frame), and once more after the last frame of
  /// a burst, so the line never stays on a frame that is gone (a stroke drawn, a file opened).
  #showStatsSoon() {
    const wait = 250 - (performance.now() - (this.statsShownAt ?? -Infinity));
    if (wait <= 0) return this.#showStats();
    this.statsTimer ||= setTimeout(() => { this.statsTimer = 0; this.#showStats(); }, wait);
  }

  #showStats() {
    this.statsShownAt = performance.now();
    const s = this.core.stats();
    setText($('stats'), `${s.shownStrokes} strokes · ${s.drawCalls} draw calls · core ${s.coreFrameMs.toFixed(2)} ms`);
    setText($('project-name'), this.studio.name);
  }

  /// Undo/redo availability, selection and zoom when the tools' part changed; stats every frame.
  refresh(state, changed) {
    this.#showStatsSoon();
    const tools = state.tools;
    // "In every extreme" takes its default from the selection whenever the selection changes
    // (checked where each curve had one colour everywhere); the animator may untick it then.
    if (this.everyWatch.changed([tools.shown, tools.selectionCount, tools.colourEverywhere])) {
      $('selection-every-extreme-row').hidden = !['extreme', 'inbetween'].includes(tools.shown) || tools.selectionCount === 0;
      $('selection-every-extreme').checked = tools.colourEverywhere;
    }
    if (!this.watch.changed([tools.canUndo, tools.canRedo, tools.undoLabel, tools.redoLabel, tools.selectionCount, tools.view.zoom, tools.view.rotation])) return;
    $('undo').disabled = !tools.canUndo;
    $('undo').title = tools.undoLabel ? `Undo ${tools.undoLabel}` : 'Undo';
    $('redo').disabled = !tools.canRedo;
    $('redo').title = tools.redoLabel ? `Redo ${tools.redoLabel}` : 'Redo';
    const n = tools.selectionCount;
    $('selection-count').textContent = n ? `${n} selected` : '';
    for (const id of ['selection-delete', 'selection-duplicate', 'selection-close', 'selection-thinner', 'selection-thicker']) {
      $(id).disabled = n === 0;
    }
    for (const id of ['selection-color', 'selection-fill', 'selection-unfill']) $(id).disabled = n === 0;
    $('zoom-level').textContent = `${Math.round(tools.view.zoom * 100)}%`;
    const turn = Math.round(tools.view.rotation ?? 0);
    $('rotation-reset').textContent = `${turn === -180 ? 180 : turn}°`;
    $('rotation-reset').dataset.turned = String((tools.view.rotation ?? 0) !== 0);
  }

  #scaleSelection(f) { this.studio.report(this.core.scaleSelectionWidth(f)); this.studio.requestFrame(); }

  #showBrush() {
    const b = this.brush;
    for (const [id, [key, kind]] of Object.entries(this.inputs ?? {})) {
      const el = $(id);
      if (kind === 'checked') el.checked = b[key]; else el.value = b[key];
      const label = document.querySelector(`[data-for="${id}"]`);
      if (label) label.textContent = kind === 'number' ? formatValue(id, b[key]) : '';
    }
    for (const btn of document.querySelectorAll('.segmented [data-mode]')) {
      btn.setAttribute('aria-checked', String(btn.dataset.mode === b.eraserMode));
    }
    $('pressure-gamma').disabled = !b.pressure;
    $('fill-color').disabled = !b.fillClosed;
  }

  #bindFileMenu(commands, examples) {
    const button = $('file-menu-button');
    const items = button.nextElementSibling;
    const show = (open) => { items.hidden = !open; button.setAttribute('aria-expanded', String(open)); };
    button.addEventListener('click', (e) => { e.stopPropagation(); show(items.hidden); });
    document.addEventListener('pointerdown', (e) => { if (!items.contains(e.target) && e.target !== button) show(false); });
    document.addEventListener('keydown', (e) => { if (e.key === 'Escape') show(false); });
    const entries = { 'file-new': 'file.new', 'file-open': 'file.open', 'file-save': 'file.save', 'file-save-as': 'file.saveAs', 'file-export': 'file.export' };
    for (const [id, name] of Object.entries(entries)) {
      $(id).addEventListener('click', () => { show(false); commands[name](); });
    }
    examples.forEach((ex, i) => {
      const b = Object.assign(document.createElement('button'), { textContent: ex.title });
      b.setAttribute('role', 'menuitem');
      b.dataset.testid = `file-example-${i}`;
      b.addEventListener('click', () => { show(false); ex.open(); });
      $('file-examples').append(b);
    });
  }
}

function formatValue(id, v) {
  if (id === 'stabiliser') return v === 0 ? 'off' : `${Math.round(v * 100)}%`;
  if (id === 'pressure-gamma') return `γ ${v.toFixed(2)}`;
  if (id === 'tolerance') return `${v.toFixed(1)} px`;
  return `${+v.toFixed(1)} px`;
}

function readSaved() {
  try { return JSON.parse(localStorage.getItem(SETTINGS_KEY) ?? '{}') ?? {}; } catch { return {}; }
}
