// Keyboard shortcuts as data: which command a key press means. Bound in main.js.
const plain = {
  p: 'tool.pen', e: 'tool.eraser', v: 'tool.select', g: 'tool.group', d: 'tool.deform',
  b: 'tool.bone', o: 'tool.pose', l: 'selection.toggleClosed',
  delete: 'selection.delete', backspace: 'selection.delete',
  0: 'view.fit', f: 'view.fit', '+': 'view.zoomIn', '=': 'view.zoomIn', '-': 'view.zoomOut',
  4: 'view.rotateLeft', 6: 'view.rotateRight', 5: 'view.resetRotation',
  escape: 'selection.clear', k: 'anim.play', ',': 'anim.prevFrame', '.': 'anim.nextFrame',
  '[': 'brush.smaller', ']': 'brush.larger', '{': 'brush.fainter', '}': 'brush.stronger', i: 'brush.eyedropper',
};
// Where a layout gives the bracket keys other characters: the keys where US brackets sit.
const byCode = { BracketLeft: ['brush.smaller', 'brush.fainter'], BracketRight: ['brush.larger', 'brush.stronger'] };
const withCommand = {
  z: 'edit.undo', y: 'edit.redo', d: 'selection.duplicate', s: 'file.save', o: 'file.open', e: 'file.export',
  a: 'selection.all',
};

/// The command for a keydown event ({key, code, ctrlKey, metaKey, shiftKey, altKey}), or null.
export function commandForKey(e) {
  const key = String(e.key).toLowerCase();
  const command = e.ctrlKey || e.metaKey;
  if (e.altKey) return null;
  if (command) {
    if (key === 'z' && e.shiftKey) return 'edit.redo';
    if (key === 's' && e.shiftKey) return 'file.saveAs';
    if (key === '=' || key === '+' || key === '-' || key === '0') return null;  // browser zoom
    return withCommand[key] ?? null;
  }
  return plain[key] ?? byCode[e.code]?.[e.shiftKey ? 1 : 0] ?? null;
}
