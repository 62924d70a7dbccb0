// Every method the wasm module's App class exports (wasm/bindings.cpp). A node test checks the
// built module exports exactly these; docs/automation.md describes them.
export const APP_METHODS = Object.freeze([
  'init', 'pointer', 'frame', 'resize',
  'setView', 'getView', 'fitToDrawing',
  'setTool', 'getTool',
  'setBrushColor', 'setWidthRange', 'setPressure', 'setPressureOpacity', 'setStabiliser',
  'setTolerance', 'setFill', 'setEraser', 'setShowCurveStructure',
  'undo', 'redo', 'canUndo', 'canRedo',
  'selectionCount', 'selectAll', 'clearSelection', 'deleteSelection', 'duplicateSelection',
  'setSelectionColor', 'scaleSelectionWidth',
  'saveProject', 'loadProject', 'newProject', 'documentRevision',
  'stats', 'strokePath',
]);

/// Module-level names the page and the tests rely on (besides the App class).
export const MODULE_NAMES = Object.freeze(['App', '_malloc', '_free', 'HEAPF64', 'HEAPU8']);
