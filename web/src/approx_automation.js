// window.inkbetween's approx members (chapter 5, docs/approximate-3d.md): each goes through the
// 3D section as its controls do (refusals show in the status line), then draws a frame.
export function approxAutomation(studio, approx) {
  const done = (r) => { studio.renderNow(); return r; };
  const info = (modelId = '') => { const r = studio.core.approxInfo(String(modelId)); return r.ok ? r.value : null; };
  return {
    approxInfo: info,
    // "draw", "object" (objectId '': a new object, else redraw that one's outline) or "paint".
    setApproxMode: (mode, objectId) => done(approx.setMode(String(mode), objectId === undefined ? undefined : String(objectId))),
    selectApproxObject: (id = '') => done(approx.selectObject(String(id))),
    setPaintPrimitive: (curveId = '') => done(approx.setPrimitive(String(curveId))),
    showSilhouettes: (on = true) => done(approx.showSilhouettes(on)),
    copySilhouettes: () => done(approx.copySilhouettes()),
    newExtremeFromPose: () => done(approx.newExtremeFromPose()),
    // Nine numbers: translate x, y, z, rotate yaw, pitch, roll (degrees), scale x, y, z.
    setApproxTransform: (nine, objectId) => done(approx.setTransform(Array.from(nine ?? [], Number), objectId)),
    setApproxObject: (id, { name, shape, depth } = {}) => done([
      name === undefined || approx.setName(id, name), shape === undefined || approx.setShape(id, shape),
      depth === undefined || approx.setDepth(id, depth)].every(Boolean)),
    deleteApproxObject: (id) => done(approx.deleteObject(String(id))),
    deletePaintStroke: (id) => done(approx.deletePaint(String(id))),
  };
}
