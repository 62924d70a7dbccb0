// Named commands shared by the toolbar, the File menu, keyboard shortcuts and automation.
import { ROTATION_STEP } from './view.js';

export function makeCommands(studio, view, files, panels) {
  const core = studio.core;
  const act = (f) => () => { f(); studio.requestFrame(); };
  return {
    'tool.pen': () => panels.setTool('pen'),
    'tool.eraser': () => panels.setTool('eraser'),
    'tool.select': () => panels.setTool('select'),
    'tool.group': () => panels.setTool('group'),
    'tool.deform': () => panels.setTool('deform'),
    'edit.undo': act(() => core.undo()),
    'edit.redo': act(() => core.redo()),
    'selection.all': act(() => { panels.setTool('select'); studio.report(core.selectAll()); }),
    'selection.clear': act(() => core.clearSelection()),
    'selection.delete': act(() => studio.report(core.deleteSelection())),
    'selection.duplicate': act(() => studio.report(core.duplicateSelection())),
    'selection.toggleClosed': act(() => studio.report(core.toggleClosed())),
    'view.fit': () => view.fitToDrawing(),
    'view.zoomIn': () => view.zoomBy(1.25),
    'view.zoomOut': () => view.zoomBy(1 / 1.25),
    'view.rotateLeft': () => view.rotateBy(-ROTATION_STEP),
    'view.rotateRight': () => view.rotateBy(ROTATION_STEP),
    'view.resetRotation': () => view.resetRotation(),
    'file.new': () => { if (studio.mayReplace('Start a new project')) { studio.newProject(); files.forgetFile(); } },
    'file.open': () => files.chooseFile(),
    'file.save': () => files.save(),
    'file.saveAs': () => files.saveAs(),
  };
}

/// Binds keyboard shortcuts (see shortcuts.js) to the commands.
export function bindShortcuts(commands, commandForKey) {
  window.addEventListener('keydown', (e) => {
    const t = e.target;
    const typing = t && (t.isContentEditable || /^(TEXTAREA|SELECT)$/.test(t.tagName) ||
      (t.tagName === 'INPUT' && !/^(range|checkbox|color|button)$/.test(t.type)));
    const name = commandForKey(e);
    if (!name || (typing && !(e.ctrlKey || e.metaKey))) return;
    // A dialog open (the ? sheet, Export) has the keys: Escape closes it, the rest wait for it.
    if (document.querySelector('dialog[open]') && name !== 'help.shortcuts') return;
    e.preventDefault();
    commands[name]?.();
  });
}
