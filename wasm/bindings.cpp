// embind adapters for wasm/app.hpp: each exported method converts JS values and calls one App
// function. The exported names are listed in web/src/core_names.js (checked by a node test) and
// documented in docs/automation.md.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <string>

#include "wasm/app.hpp"

using emscripten::val;
using namespace ink;

namespace {

Tool toolFromName(const std::string& name) {
  if (name == "eraser") return Tool::Eraser;
  if (name == "select") return Tool::Select;
  return Tool::Pen;
}

std::string toolName(Tool t) {
  switch (t) {
    case Tool::Eraser: return "eraser";
    case Tool::Select: return "select";
    case Tool::Pen: break;
  }
  return "pen";
}

Rgba rgba(double r, double g, double b, double a) { return {float(r), float(g), float(b), float(a)}; }

// A fresh JS typed array holding a copy (a view into wasm memory would detach when it grows).
template <class T>
val copyOf(const T* data, std::size_t n, const char* arrayType) {
  return val::global(arrayType).new_(emscripten::typed_memory_view(n, data));
}

val getView(const App& a) {
  const View& v = a.view();
  val o = val::object();
  o.set("panX", v.panX);
  o.set("panY", v.panY);
  o.set("zoom", v.zoom);
  o.set("widthCss", v.widthCss);
  o.set("heightCss", v.heightCss);
  o.set("devicePixelRatio", v.devicePixelRatio);
  return o;
}

val loadProject(App& a, const std::string& text) {
  AppLoadResult r = a.loadProject(text);
  val o = val::object();
  o.set("ok", r.ok);
  if (!r.ok) o.set("error", r.error);
  return o;
}

val stats(const App& a) {
  AppStats s = a.stats();
  val o = val::object();
  o.set("strokes", s.strokes);
  o.set("drawCalls", s.drawCalls);
  o.set("coreFrameMs", s.coreFrameMs);
  return o;
}

// Control points (x,y pairs), widths and alphas of stroke i in drawing order, or null.
val strokePath(const App& a, int i) {
  const auto& strokes = a.document().strokes;
  if (i < 0 || std::size_t(i) >= strokes.size()) return val::null();
  const StrokePath& p = strokes[std::size_t(i)].path;
  val o = val::object();
  o.set("points", copyOf(reinterpret_cast<const double*>(p.points.data()), p.points.size() * 2,
                         "Float64Array"));
  o.set("widths", copyOf(p.widths.data(), p.widths.size(), "Float32Array"));
  o.set("alphas", copyOf(p.alphas.data(), p.alphas.size(), "Float32Array"));
  o.set("id", strokes[std::size_t(i)].id);
  return o;
}

}  // namespace

EMSCRIPTEN_BINDINGS(inkbetween) {
  emscripten::class_<App>("App")
      .constructor<>()
      .function("init", &App::init)
      .function("pointer", &App::pointer)
      .function("frame", &App::frame)
      .function("resize", &App::resize)
      .function("setView", &App::setView)
      .function("getView", &getView)
      .function("fitToDrawing", &App::fitToDrawing)
      .function("setTool", +[](App& a, std::string n) { a.setTool(toolFromName(n)); })
      .function("getTool", +[](const App& a) { return toolName(a.tool()); })
      .function("setBrushColor", +[](App& a, double r, double g, double b, double al) {
        a.brush().style.color = rgba(r, g, b, al);
      })
      .function("setWidthRange", +[](App& a, double minW, double maxW) {
        a.brush().style.pressure.minWidth = float(minW);
        a.brush().style.pressure.maxWidth = float(maxW);
      })
      .function("setPressure", +[](App& a, bool enabled, double gamma) {
        a.brush().style.pressure.enabled = enabled;
        a.brush().style.pressure.gamma = float(gamma);
      })
      .function("setPressureOpacity", +[](App& a, bool on, double minOpacity) {
        a.brush().style.pressure.drivesOpacity = on;
        a.brush().style.pressure.minOpacity = float(minOpacity);
      })
      .function("setStabiliser", +[](App& a, double s) { a.brush().fit.stabiliser = s; })
      .function("setTolerance", +[](App& a, double t) { a.brush().fit.tolerance = t; })
      .function("setFill", +[](App& a, bool on, double r, double g, double b, double al) {
        a.brush().fillClosed = on;
        a.brush().style.fill = rgba(r, g, b, al);
      })
      .function("setEraser", +[](App& a, std::string mode, double radiusCssPx) {
        a.setEraser(mode == "partial" ? EraserMode::Partial : EraserMode::WholeStroke, radiusCssPx);
      })
      .function("setShowCurveStructure", &App::setShowCurveStructure)
      .function("undo", &App::undo)
      .function("redo", &App::redo)
      .function("canUndo", &App::canUndo)
      .function("canRedo", &App::canRedo)
      .function("selectionCount", &App::selectionCount)
      .function("selectAll", &App::selectAll)
      .function("clearSelection", &App::clearSelection)
      .function("deleteSelection", &App::deleteSelection)
      .function("duplicateSelection", &App::duplicateSelection)
      .function("setSelectionColor", +[](App& a, double r, double g, double b, double al) {
        a.setSelectionColor(rgba(r, g, b, al));
      })
      .function("scaleSelectionWidth", &App::scaleSelectionWidth)
      .function("saveProject", &App::saveProject)
      .function("loadProject", &loadProject)
      .function("newProject", &App::newProject)
      .function("documentRevision", +[](const App& a) { return double(a.documentRevision()); })
      .function("stats", &stats)
      .function("strokePath", &strokePath);
}
