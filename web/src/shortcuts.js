// Keyboard shortcuts as one table: which command a key press means (bound in main.js) and what
// the ? sheet lists (shortcuts_sheet.js), so the two never disagree. An entry with `key` is a key
// press (with `mod` 'ctrl' for Ctrl or Cmd, 'ctrl+shift' for both); one without is a held key or
// a gesture, listed on the sheet only. `code`: the physical key that does the same on a layout
// whose characters differ (the US bracket keys), `shift` the command when Shift is held there.
export const SHORTCUTS = Object.freeze([
  { section: 'Tools', keys: 'P', key: 'p', command: 'tool.pen', what: 'pen' },
  { section: 'Tools', keys: 'E', key: 'e', command: 'tool.eraser', what: 'eraser (the pen’s eraser end erases with any tool)' },
  { section: 'Tools', keys: 'V', key: 'v', command: 'tool.select', what: 'select' },
  { section: 'Tools', keys: 'G', key: 'g', command: 'tool.group', what: 'group: lasso control points' },
  { section: 'Tools', keys: 'D', key: 'd', command: 'tool.deform', what: 'deform with two strokes' },
  { section: 'Tools', keys: 'B', key: 'b', command: 'tool.bone', what: 'bone' },
  { section: 'Tools', keys: 'O', key: 'o', command: 'tool.pose', what: 'pose' },
  { section: 'Tools', keys: 'A', key: 'a', command: 'tool.path', what: 'path: draw an instance’s arc of motion' },

  { section: 'Drawing', keys: '[ / ]', key: '[', code: 'BracketLeft', command: 'brush.smaller', what: 'brush size smaller / larger' },
  { section: 'Drawing', keys: '', key: ']', code: 'BracketRight', command: 'brush.larger', what: '' },
  { section: 'Drawing', keys: '{ / }', key: '{', code: 'BracketLeft', shift: true, command: 'brush.fainter', what: 'brush opacity lower / higher' },
  { section: 'Drawing', keys: '', key: '}', code: 'BracketRight', shift: true, command: 'brush.stronger', what: '' },
  { section: 'Drawing', keys: 'I', key: 'i', command: 'brush.eyedropper', what: 'eyedropper: the next tap takes a stroke’s colour' },
  { section: 'Drawing', keys: 'Alt held at pen-down', what: 'a new stroke: no oversketch, no extending' },
  { section: 'Drawing', keys: 'L', key: 'l', command: 'selection.toggleClosed', what: 'close the selected strokes, or open them' },

  { section: 'Selection', keys: 'Delete, Backspace', key: 'delete', command: 'selection.delete', what: 'delete the selection' },
  { section: 'Selection', keys: '', key: 'backspace', command: 'selection.delete', what: '' },
  { section: 'Selection', keys: 'Ctrl+D', key: 'd', mod: 'ctrl', command: 'selection.duplicate', what: 'duplicate' },
  { section: 'Selection', keys: 'Ctrl+A', key: 'a', mod: 'ctrl', command: 'selection.all', what: 'select all' },
  { section: 'Selection', keys: 'Escape', key: 'escape', command: 'selection.clear', what: 'close the panel drawer, else put the eyedropper down, else clear the selection and picked points' },

  { section: 'View', keys: '0 or F', key: '0', command: 'view.fit', what: 'fit to drawing (in camera view: the output frame)' },
  { section: 'View', keys: '', key: 'f', command: 'view.fit', what: '' },
  { section: 'View', keys: '+ / −', key: '+', command: 'view.zoomIn', what: 'zoom in / out' },
  { section: 'View', keys: '', key: '=', command: 'view.zoomIn', what: '' },
  { section: 'View', keys: '', key: '-', command: 'view.zoomOut', what: '' },
  { section: 'View', keys: 'wheel, pinch', what: 'zoom about the pointer; Shift+wheel scrolls sideways' },
  { section: 'View', keys: 'Space+drag, middle drag, two fingers', what: 'pan' },
  { section: 'View', keys: '4 / 6', key: '4', command: 'view.rotateLeft', what: 'turn the paper 15° left / right' },
  { section: 'View', keys: '', key: '6', command: 'view.rotateRight', what: '' },
  { section: 'View', keys: '5', key: '5', command: 'view.resetRotation', what: 'straighten the paper' },
  { section: 'View', keys: 'R+drag, Shift+Space+drag, two-finger turn', what: 'turn the paper' },
  { section: 'View', keys: 'T', key: 't', command: 'view.timeline', what: 'show or hide the timeline’s rows (play and scrub stay)' },

  { section: 'Animation', keys: 'K', key: 'k', command: 'anim.play', what: 'play / pause' },
  { section: 'Animation', keys: ', / .', key: ',', command: 'anim.prevFrame', what: 'previous / next frame' },
  { section: 'Animation', keys: '', key: '.', command: 'anim.nextFrame', what: '' },
  { section: 'Animation', keys: 'Shift while dragging a pose slider', what: 'ten times finer, no snapping' },

  { section: 'Edit and files', keys: 'Ctrl+Z', key: 'z', mod: 'ctrl', command: 'edit.undo', what: 'undo' },
  { section: 'Edit and files', keys: 'Ctrl+Shift+Z, Ctrl+Y', key: 'z', mod: 'ctrl+shift', command: 'edit.redo', what: 'redo' },
  { section: 'Edit and files', keys: '', key: 'y', mod: 'ctrl', command: 'edit.redo', what: '' },
  { section: 'Edit and files', keys: 'Ctrl+S / Ctrl+Shift+S', key: 's', mod: 'ctrl', command: 'file.save', what: 'save / save as' },
  { section: 'Edit and files', keys: '', key: 's', mod: 'ctrl+shift', command: 'file.saveAs', what: '' },
  { section: 'Edit and files', keys: 'Ctrl+O', key: 'o', mod: 'ctrl', command: 'file.open', what: 'open' },
  { section: 'Edit and files', keys: 'Ctrl+E', key: 'e', mod: 'ctrl', command: 'file.export', what: 'export' },
  { section: 'Edit and files', keys: '?', key: '?', command: 'help.shortcuts', what: 'this sheet' },
]);

const modOf = (e) => (e.ctrlKey || e.metaKey ? (e.shiftKey ? 'ctrl+shift' : 'ctrl') : '');
const byKey = new Map(SHORTCUTS.filter((s) => s.key).map((s) => [`${s.mod ?? ''} ${s.key}`, s.command]));
const byCode = new Map(SHORTCUTS.filter((s) => s.code).map((s) => [`${s.code} ${Boolean(s.shift)}`, s.command]));

/// The command for a keydown event ({key, code, ctrlKey, metaKey, shiftKey, altKey}), or null.
/// Ctrl with + - 0 stays the browser's zoom; Alt is the oversketch modifier, never a shortcut.
export function commandForKey(e) {
  if (e.altKey) return null;
  const key = String(e.key).toLowerCase();
  const mod = modOf(e);
  if (mod && ['=', '+', '-', '0'].includes(key)) return null;
  // Shift only matters with Ctrl: plain keys already carry it ('{', '?').
  return byKey.get(`${mod} ${key}`) ?? (mod === '' ? byCode.get(`${e.code} ${Boolean(e.shiftKey)}`) : null) ?? null;
}

/// The sheet's rows: the table's sections in order, each with its listed entries (the ones with
/// a `keys` text; a blank one is a further key of the row above).
export function shortcutSections() {
  const sections = [];
  for (const s of SHORTCUTS) {
    if (!s.keys) continue;
    let section = sections.at(-1);
    if (!section || section.name !== s.section) sections.push(section = { name: s.section, rows: [] });
    section.rows.push({ keys: s.keys, what: s.what });
  }
  return sections;
}
