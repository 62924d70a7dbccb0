// Every method the wasm module's Studio class exports (wasm/bind_*.cpp, one file per area). A
// node test checks the built module exports exactly these; docs/automation.md describes the
// page's surface built on them. Calls that can be refused return {ok, value?, error?}.
export const STUDIO_METHODS = Object.freeze([
  // Input, frames, view, tools, pen, history, selection, files (wasm/bind_frames.cpp)
  'init', 'pointer', 'frame', 'stats', 'resize', 'setView', 'getView', 'fitToDrawing',
  'shown', 'canDraw', 'posing', 'setTool', 'getTool',
  'setBrushColor', 'setWidthRange', 'setPressure', 'setPressureOpacity', 'setStabiliser', 'setTolerance',
  'setFill', 'setEraser', 'setShowCurveStructure', 'setOversketch', 'oversketchPreview',
  'undo', 'redo', 'canUndo', 'canRedo',
  'selectionCount', 'selectedIds', 'selectAll', 'clearSelection', 'deleteSelection', 'duplicateSelection',
  'setSelectionColor', 'setSelectionFill', 'scaleSelectionWidth', 'toggleClosed', 'transformSelection', 'strokePath', 'drawingPath',
  'saveProject', 'loadProject', 'newProject', 'projectIsBlank', 'projectName', 'documentRevision',
  // The panels' snapshot (wasm/bind_snapshot.cpp)
  'snapshotRevision', 'snapshotSince',
  // 2.5D models (wasm/bind_models.cpp)
  'models', 'modelInfo', 'createModel', 'renameModel', 'deleteModel',
  'addPart', 'renamePart', 'deletePart', 'assignSelectionToPart', 'setCurrentPart', 'currentPart',
  'addChannel', 'removeChannel', 'renameChannel', 'setModelBlend',
  'selectModel', 'selectedModel', 'setChannel', 'sliders', 'createExtreme', 'editExtreme', 'deleteExtreme',
  'sortingOrder', 'moveCurve', 'movePart', 'setCurveVisible',
  // Scene, timeline, playhead (wasm/bind_timeline.cpp)
  'sceneInfo', 'timelineInfo', 'addInstance', 'deleteInstance', 'setTimelineInstance', 'timelineInstance',
  'setProperty', 'setValue', 'propertyValue', 'setKey', 'deleteKey', 'moveKey', 'setFps', 'setFrameCount',
  'goToFrame', 'currentFrame', 'goToKey', 'setCameraView', 'cameraView', 'setOnion',
  'play', 'pause', 'setLoop', 'playing', 'looping', 'tick', 'removeMotionPath', 'hasMotionPath', 'instancePositionAt',
  // Brushes and tips (wasm/bind_brushes.cpp)
  'setBrushStyle', 'getBrushStyle', 'setBrushOpacity', 'setRenderQuality', 'renderQuality', 'shownDabs',
  'strokeColourAt', 'addBrushTip', 'renameBrushTip', 'removeBrushTip', 'brushTips', 'brushTipPng',
  // Groups and deformation (wasm/bind_groups.cpp)
  'setPickShape', 'pickShape', 'pickedPointCount', 'pointPick', 'clearPointPick', 'transformPoints',
  'pointPivot', 'setPointPivot', 'groups', 'modelGroups', 'saveGroup', 'restoreGroup', 'restoredGroup',
  'renameGroup', 'deleteGroup', 'setGroupParent', 'setGroupAnchor', 'setGroupLimits', 'reachWithGroups', 'setGroupChainLength', 'groupChainLength', 'setGroupAngle', 'hierarchyInstance',
  'deformSettings', 'setDeformSettings', 'deformSourceReady', 'clearDeformSource', 'toolMessage',
  // Skeletons and posing (wasm/bind_skeleton.cpp)
  'skeleton', 'selectedBone', 'selectBone', 'addBone', 'renameBone', 'deleteBone', 'setBoneParent',
  'setBoneRest', 'setBoneLimits', 'bindPart', 'bindCurve', 'bindCurves', 'setBindingWeights', 'unbind',
  'addOrderOverride', 'removeOrderOverride', 'setShowWeights', 'showWeights',
  'setPoseInstance', 'poseInstance', 'bonePose', 'poseBone', 'reachFor', 'flipBend', 'setIkChainLength',
  'ikChainLength', 'copyPose', 'pastePose', 'createPartExtreme', 'partOrder', 'screenBones',
  'moveBoneKey', 'deleteBoneKey', 'setBoneKeyInterpolation',
  // The camera's output and exports (wasm/bind_export.cpp)
  'setOutput', 'fitCameraFrame', 'renderOutput', 'svgOfFrame', 'beginLottie', 'addLottieFrames', 'finishLottie',
  'cancelLottie',
  // The autosave's records (wasm/bind_autosave.cpp)
  'autosaveChanges', 'autosaveStamp', 'assembleAutosave',
  // Trees (wasm/bind_trees.cpp)
  'treePresets', 'addTree', 'treeInfo', 'setTreeRules', 'setTreeSettings', 'newTreeSeed', 'setTreeRole', 'treeRole',
  // Faces: blend (wasm/bind_faces_blend.cpp)
  'addEmotionChannel', 'setEmotionChannelParts',
  // Faces: expressions for new viewpoints (wasm/bind_faces_generate.cpp)
  'generateExpressions',
  // Faces: emotion groups (wasm/bind_faces_groups.cpp)
  'emotionGroups', 'newEmotionGroup', 'renameEmotionGroup', 'deleteEmotionGroup', 'applyEmotionGroup',
  // Gaseous phenomena (wasm/bind_gas.cpp)
  'newPhenomenon', 'gasInfo', 'gasRules', 'setGasSettings', 'drawGasPart', 'clearGasPart',
  // Approximate 3D models (wasm/bind_approx.cpp)
  'setApproxMode', 'selectApproxObject', 'setPaintPrimitive', 'setShowSilhouettes', 'approxInfo',
  'setApproxObjectName', 'setApproxObjectShape', 'setApproxObjectDepth', 'setApproxTransform',
  'deleteApproxObject', 'copySilhouettes', 'newExtremeFromPose', 'deletePaintStroke',
  // All extremes side by side (wasm/bind_extreme_tiles.cpp)
  'setExtremeTiles', 'extremeTilesOn', 'extremeTileInfo',
]);

/// Module-level names the page and the tests rely on (besides the Studio class).
export const MODULE_NAMES = Object.freeze(['Studio', '_malloc', '_free', 'HEAPF64', 'HEAPU8']);
