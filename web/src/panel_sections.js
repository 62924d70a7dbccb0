// The properties panel shows what the tool in hand needs: that tool's sections come first and
// open, the rest stay below as closed headings. A click on a heading opens or closes its
// section, and that choice is remembered for that tool (localStorage), so each tool keeps the
// panel its animator left it with. Rule and table: docs/ui.md, "The panel".

const KEY = 'inkbetween.sections';

/// The sections (data-section names) each tool needs open, in the order they come first.
export const TOOL_SECTIONS = Object.freeze({
  pen: ['brush', 'drawing', 'fill'],
  eraser: ['eraser'],
  select: ['selection', 'models', 'sorting'],
  group: ['groups'],
  deform: ['deform', 'groups'],
  bone: ['skeleton', 'models'],
  pose: ['bone-pose', 'pose'],
});

/// What is on the paper puts a section first for every tool: with a model's drawing, Pose (it
/// says whether the paper shows an extreme, drawn on, or an in-between, view only, and holds
/// Create extreme here); in the camera view, Bone pose (the selected bone's pose at this frame);
/// with a tree in view (it has no extremes to pose), Trees; with a phenomenon in view, Gas and
/// then Pose (its extremes are its path, drawn and posed as any model's).
const LEAD = { camera: 'bone-pose', model: 'pose', tree: 'trees', gas: 'gas' };

/// The sections open by default and first, in order, for `tool` and what the paper shows
/// ({model: a model selected, camera: the camera view, tree: a tree in view, gas: a
/// phenomenon in view}).
export function toolSections(tool, { model = false, camera = false, tree = false, gas = false } = {}) {
  const own = TOOL_SECTIONS[tool] ?? [];
  const lead = tree ? LEAD.tree : camera ? LEAD.camera : model ? LEAD.model : null;
  const leads = (gas ? [LEAD.gas, lead] : [lead]).filter((s) => s && !own.includes(s));
  return [...new Set([...leads, ...own])];
}

/// Whether `section` is open: the animator's remembered choice for this tool, else the default.
export function isOpen(section, tool, mode, remembered) {
  const chosen = remembered?.[tool]?.[section];
  return typeof chosen === 'boolean' ? chosen : toolSections(tool, mode).includes(section);
}

export class PanelSections {
  constructor(panel, storage = globalThis.localStorage) {
    this.panel = panel;
    this.storage = storage;
    this.remembered = readRemembered(storage);
    this.tool = null;
    this.mode = { model: false, camera: false, tree: false, gas: false };
    this.shownFor = '';
  }

  bind() {
    for (const section of this.#sections()) {
      const heading = section.querySelector(':scope > h2');
      if (!heading) continue;
      heading.classList.add('section-heading');
      heading.tabIndex = 0;
      heading.setAttribute('role', 'button');
      heading.dataset.testid = `section-${section.dataset.section}`;
      const toggle = (e) => { e.preventDefault(); this.toggle(section.dataset.section); };
      heading.addEventListener('click', toggle);
      heading.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === ' ') toggle(e); });
    }
  }

  /// Lays the panel out for `tool` and `mode` ({model, camera}); nothing when neither changed.
  show(tool, mode) {
    const key = `${tool} ${Boolean(mode.model)} ${Boolean(mode.camera)} ${Boolean(mode.tree)} ${Boolean(mode.gas)}`;
    if (key === this.shownFor) return;
    this.shownFor = key;
    this.tool = tool;
    this.mode = { model: Boolean(mode.model), camera: Boolean(mode.camera), tree: Boolean(mode.tree), gas: Boolean(mode.gas) };
    const first = toolSections(tool, this.mode);
    this.#sections().forEach((section, i) => {
      const at = first.indexOf(section.dataset.section);
      section.style.order = String(at >= 0 ? at : first.length + i);
      this.#showOpen(section);
    });
  }

  /// Opens or closes a section for the tool in hand, and remembers it for that tool.
  toggle(name) {
    const section = this.panel.querySelector(`section[data-section="${name}"]`);
    if (!section || !this.tool) return false;
    const open = !isOpen(name, this.tool, this.mode, this.remembered);
    (this.remembered[this.tool] ??= {})[name] = open;
    try { this.storage?.setItem(KEY, JSON.stringify(this.remembered)); } catch { /* private mode: this session only */ }
    this.#showOpen(section);
    return open;
  }

  /// {section name: open} for the tool in hand, in the panel's order (for tests and automation).
  state() {
    return Object.fromEntries(this.#sections().sort((a, b) => a.style.order - b.style.order)
      .map((s) => [s.dataset.section, !s.classList.contains('collapsed')]));
  }

  #showOpen(section) {
    const open = isOpen(section.dataset.section, this.tool, this.mode, this.remembered);
    section.classList.toggle('collapsed', !open);
    section.querySelector(':scope > h2')?.setAttribute('aria-expanded', String(open));
  }

  #sections() { return [...this.panel.querySelectorAll(':scope > section[data-section]')]; }
}

/// The remembered choices; anything but {tool: {section: boolean}} is ignored, not trusted.
function readRemembered(storage) {
  let saved;
  try { saved = JSON.parse(storage?.getItem(KEY) ?? '{}'); } catch { return {}; }
  const out = {};
  if (!saved || typeof saved !== 'object') return out;
  for (const [tool, sections] of Object.entries(saved)) {
    if (!sections || typeof sections !== 'object') continue;
    for (const [name, open] of Object.entries(sections)) {
      if (typeof open === 'boolean') (out[tool] ??= {})[name] = open;
    }
  }
  return out;
}
