// Input, frames, the view, tools and the pen, history, the selection of strokes and files.
#include <cstdint>

#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

void bindFrames(StudioClass& c) {
  c.function("init", +[](Page& p, std::string selector) { return p.init(selector); })
      // `records` points at `count` pointer records (pointer_record::kSize doubles) in wasm memory.
      .function("pointer", +[](Page& p, std::uintptr_t records, int count) {
        return toJs(p.studio.pointer(reinterpret_cast<const double*>(records), count > 0 ? std::size_t(count) : 0));
      })
      .function("frame", +[](Page& p) { p.frame(); })
      .function("stats", +[](const Page& p) {
        val s = toJs(p.studio.stats());
        s.set("gpuDrawCalls", p.gl ? p.gl->lastDrawCalls() : 0);
        s.set("layer", std::string(p.gl ? p.gl->lastLayer() : "drawn"));
        return s;
      })
      .function("resize", +[](Page& p, double w, double h, double dpr) { return toJs(p.resize(w, h, dpr)); })
      .function("setView", +[](Page& p, double x, double y, double zoom, double rotation) {
        return toJs(p.studio.setView(x, y, zoom, rotation));
      })
      .function("getView", +[](const Page& p) { return toJs(p.studio.view()); })
      .function("fitToDrawing", +[](Page& p) { p.studio.fitToDrawing(); })
      .function("shown", +[](const Page& p) { return toJs(p.studio.shown()); })
      .function("canDraw", +[](const Page& p) { return p.studio.canDraw(); })
      .function("posing", +[](const Page& p) { return p.studio.posing(); })
      .function("setTool", +[](Page& p, std::string name) { return toJs(p.studio.setTool(name)); })
      .function("getTool", +[](const Page& p) { return toJs(p.studio.tool()); })
      .function("setBrushColor", +[](Page& p, double r, double g, double b, double a) {
        return toJs(p.studio.setBrushColour(r, g, b, a));
      })
      .function("setWidthRange", +[](Page& p, double lo, double hi) { return toJs(p.studio.setWidthRange(lo, hi)); })
      .function("setPressure", +[](Page& p, bool on, double gamma) { return toJs(p.studio.setPressure(on, gamma)); })
      .function("setPressureOpacity", +[](Page& p, bool on, double lo) {
        return toJs(p.studio.setPressureOpacity(on, lo));
      })
      .function("setStabiliser", +[](Page& p, double s) { return toJs(p.studio.setStabiliser(s)); })
      .function("setTolerance", +[](Page& p, double t) { return toJs(p.studio.setTolerance(t)); })
      .function("setFill", +[](Page& p, bool on, double r, double g, double b, double a) {
        return toJs(p.studio.setFill(on, r, g, b, a));
      })
      .function("setEraser", +[](Page& p, std::string mode, double radius) {
        return toJs(p.studio.setEraser(mode, radius));
      })
      .function("setShowCurveStructure", +[](Page& p, bool on) { p.studio.setShowCurveStructure(on); })
      .function("setOversketch", +[](Page& p, bool on) { p.studio.setOversketch(on); })
      .function("oversketchPreview", +[](const Page& p) { return toJs(p.studio.oversketchPreview()); })
      .function("undo", +[](Page& p) { return toJs(p.studio.undo()); })
      .function("redo", +[](Page& p) { return toJs(p.studio.redo()); })
      .function("canUndo", +[](const Page& p) { return p.studio.canUndo(); })
      .function("canRedo", +[](const Page& p) { return p.studio.canRedo(); })
      .function("selectionCount", +[](const Page& p) { return int(p.studio.selectionCount()); })
      .function("selectedIds", +[](const Page& p) { return toJs(p.studio.selectedIds()); })
      .function("selectAll", +[](Page& p) { return toJs(p.studio.selectAll()); })
      .function("clearSelection", +[](Page& p) { p.studio.clearSelection(); })
      .function("deleteSelection", +[](Page& p) { return toJs(p.studio.deleteSelection()); })
      .function("duplicateSelection", +[](Page& p) { return toJs(p.studio.duplicateSelection()); })
      .function("setSelectionColor", +[](Page& p, double r, double g, double b, double a, bool everyExtreme) {
        return toJs(p.studio.setSelectionColour(r, g, b, a, everyExtreme));
      })
      .function("setSelectionFill", +[](Page& p, bool filled, double r, double g, double b, double a, bool everyExtreme) {
        return toJs(p.studio.setSelectionFill(filled, r, g, b, a, everyExtreme));
      })
      .function("scaleSelectionWidth", +[](Page& p, double f) { return toJs(p.studio.scaleSelectionWidth(f)); })
      .function("toggleClosed", +[](Page& p) { return toJs(p.studio.toggleClosed()); })
      .function("transformSelection", +[](Page& p, double dx, double dy, double rotate, double sx, double sy) {
        return toJs(p.studio.transformSelection(dx, dy, rotate, sx, sy));
      })
      .function("strokePath", +[](const Page& p, int i) {
        return i < 0 ? val::null() : toJs(p.studio.strokePath(std::size_t(i)));
      })
      // Stroke i of the drawing shown by the last frame (extreme, in-between, camera with onion skins first).
      .function("drawingPath", +[](Page& p, int i) {
        const Stroke* s = i < 0 ? nullptr : p.studio.shownStroke(std::size_t(i));
        return s ? toJs(pathInfoOf(*s)) : val::null();
      })
      .function("saveProject", +[](const Page& p) { return p.studio.saveProject(); })
      .function("loadProject", +[](Page& p, std::string text) { return toJs(p.studio.openProject(text)); })
      .function("newProject", +[](Page& p) { p.studio.newProject(); })
      .function("projectIsBlank", +[](const Page& p) { return p.studio.projectIsBlank(); })
      .function("projectName", +[](const Page& p) { return p.studio.document().name; })
      .function("documentRevision", +[](const Page& p) { return double(p.studio.documentRevision()); });
}

}  // namespace ink
