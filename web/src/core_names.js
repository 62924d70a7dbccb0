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
  'setSelectionColor', 'scaleSelectionWidth', 'transformSelection',
  'saveProject', 'loadProject', 'newProject', 'documentRevision',
  'stats', 'strokePath', 'lastError',
  // 2.5D models (wasm/app_model.cpp)
  'models', 'modelInfo', 'createModel', 'renameModel', 'deleteModel',
  'addPart', 'renamePart', 'deletePart', 'assignSelectionToPart', 'setCurrentPart', 'currentPart',
  'addChannel', 'removeChannel', 'renameChannel', 'setModelBlend',
  'selectModel', 'selectedModel', 'setChannel', 'getChannels', 'poseState', 'canDraw',
  'createExtreme', 'editExtreme', 'deleteExtreme',
  'sortingOrder', 'moveCurve', 'movePart', 'setCurveVisible', 'drawingPath',
  // Scene and timeline (wasm/app_timeline.cpp)
  'sceneInfo', 'addInstance', 'deleteInstance', 'setProperty', 'propertyValue',
  'timelineInfo', 'setFps', 'setFrameCount', 'setKey', 'deleteKey', 'moveKey',
  'goToFrame', 'currentFrame', 'setCameraView', 'cameraView', 'setOnion',
  // Brushes (wasm/app_brush.cpp)
  'setBrushStyle', 'getBrushStyle', 'setBrushOpacity', 'setRenderQuality', 'renderQuality', 'shownDabs',
  // Brush tips (wasm/app_tips.cpp)
  'addBrushTip', 'renameBrushTip', 'removeBrushTip', 'brushTips', 'brushTipPng',
  // Groups and deformation (wasm/app_groups.cpp)
  'setPickShape', 'pickShape', 'pickedPointCount', 'pointPick', 'clearPointPick', 'transformPoints',
  'pointPivot', 'setPointPivot', 'groups', 'modelGroups', 'saveGroup', 'restoreGroup', 'restoredGroup',
  'renameGroup', 'deleteGroup', 'setGroupParent', 'setGroupAnchor',
  'deformSettings', 'setDeformSettings', 'deformSourceReady', 'clearDeformSource', 'toolMessage',
  // Skeletons and posing (wasm/app_skeleton.cpp)
  'skeleton', 'selectedBone', 'selectBone', 'addBone', 'renameBone', 'deleteBone', 'setBoneParent',
  'setBoneRest', 'setBoneLimits', 'bindPart', 'bindCurve', 'setBindingWeights', 'unbind',
  'addOrderOverride', 'removeOrderOverride', 'setShowWeights', 'showWeights',
  'setPoseInstance', 'poseInstance', 'bonePose', 'poseBone', 'reachFor', 'flipBend', 'setIkChainLength', 'ikChainLength',
  'copyPose', 'pastePose', 'createPartExtreme', 'partOrder', 'screenBones',
  'moveBoneKey', 'deleteBoneKey', 'setBoneKeyInterpolation', 'selectedIds', 'bindCurves',
]);

/// Module-level names the page and the tests rely on (besides the App class).
export const MODULE_NAMES = Object.freeze(['App', '_malloc', '_free', 'HEAPF64', 'HEAPU8']);
