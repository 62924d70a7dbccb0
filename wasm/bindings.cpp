// embind adapters for wasm/app.hpp: each exported method converts JS values and calls one App
// function. The exported names are listed in web/src/core_names.js (checked by a node test) and
// documented in docs/automation.md.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <optional>
#include <string>

#include "core/anim/key_names.hpp"
#include "core/model/channel_names.hpp"

#include "wasm/app.hpp"
#include "wasm/bindings_skeleton.hpp"

using emscripten::val;
using namespace ink;

namespace {

std::optional<Tool> toolFromName(const std::string& name) {
  if (name == "pen") return Tool::Pen;
  if (name == "eraser") return Tool::Eraser;
  if (name == "select") return Tool::Select;
  if (name == "group") return Tool::Group;
  if (name == "deform") return Tool::Deform;
  if (name == "bone") return Tool::Bone;
  if (name == "pose") return Tool::Pose;
  return std::nullopt;
}

// Unknown names are refusals, as the App's own calls refuse: false and a message.
bool setTool(App& a, const std::string& name) {
  std::optional<Tool> t = toolFromName(name);
  if (!t) return a.refuse("the tool is 'pen', 'eraser', 'select', 'group', 'deform', 'bone' or 'pose', not '" + name + "'");
  a.setTool(*t);
  return true;
}

std::string toolName(Tool t) {
  switch (t) {
    case Tool::Eraser: return "eraser";
    case Tool::Select: return "select";
    case Tool::Group: return "group";
    case Tool::Deform: return "deform";
    case Tool::Bone: return "bone";
    case Tool::Pose: return "pose";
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
  o.set("evaluateMs", s.evaluateMs);
  o.set("shownStrokes", s.shownStrokes);
  o.set("dabs", s.dabs);
  o.set("brushStrokes", s.brushStrokes);
  o.set("gpuDrawCalls", s.gpuDrawCalls);
  return o;
}

val doubles(const std::vector<double>& v) {
  val a = val::array();
  for (double x : v) a.call<void>("push", x);
  return a;
}

val strings(const std::vector<std::string>& v) {
  val a = val::array();
  for (const std::string& x : v) a.call<void>("push", x);
  return a;
}

val vec3(const glm::dvec3& p) { return doubles({p.x, p.y, p.z}); }
val angles(const Orientation& o) { return doubles({o.yaw, o.pitch, o.roll}); }

val models(const App& a) {
  val list = val::array();
  for (const DocumentModel& m : a.document().models) {
    val o = val::object();
    o.set("id", m.id);
    o.set("name", m.name);
    list.call<void>("push", o);
  }
  return list;
}

val modelInfo(const App& a, const std::string& id) {
  const DocumentModel* m = a.model(id);
  if (!m) return val::null();
  val o = val::object();
  o.set("id", m->id);
  o.set("name", m->name);
  o.set("blend", std::string(toName(m->blend)));
  val channels = val::array();
  for (const Channel& c : m->channels) {
    val x = val::object();
    x.set("id", c.id);
    x.set("name", c.name);
    x.set("kind", std::string(toName(c.kind)));
    x.set("min", c.min);
    x.set("max", c.max);
    x.set("defaultValue", c.defaultValue);
    channels.call<void>("push", x);
  }
  o.set("channels", channels);
  val parts = val::array();
  for (const Part& p : m->parts) {
    val x = val::object();
    x.set("id", p.id);
    x.set("name", p.name);
    x.set("curveIds", strings(p.curveIds));
    parts.call<void>("push", x);
  }
  o.set("parts", parts);
  val extremes = val::array();
  for (const Extreme& e : m->extremes) {
    val x = val::object();
    x.set("id", e.id);
    x.set("coords", doubles(e.coords));
    x.set("curves", int(e.curves.size()));
    extremes.call<void>("push", x);
  }
  o.set("extremes", extremes);
  return o;
}

val poseState(const App& a) {
  PoseState p = a.poseState();
  val o = val::object();
  o.set("model", p.modelId);
  o.set("coords", doubles(p.coords));
  o.set("editing", p.editing);
  o.set("nearest", p.nearest);
  return o;
}

val getChannels(const App& a) {
  PoseState p = a.poseState();
  const DocumentModel* m = a.model(p.modelId);
  val o = val::object();
  if (!m) return o;
  for (std::size_t i = 0; i < m->channels.size() && i < p.coords.size(); ++i) o.set(m->channels[i].id, p.coords[i]);
  return o;
}

val sortingOrder(const App& a) {
  std::vector<OrderEntry> order = a.sortingOrder();
  const DocumentModel* m = a.model(a.poseState().modelId);
  if (order.empty() || !m) return val::null();
  val o = val::object();
  o.set("extreme", a.poseState().editing);
  val parts = val::array();
  for (const Part& p : m->parts) {
    val x = val::object();
    x.set("id", p.id);
    x.set("name", p.name);
    parts.call<void>("push", x);
  }
  o.set("parts", parts);
  val curves = val::array();
  for (const OrderEntry& e : order) {
    val x = val::object();
    x.set("id", e.curveId);
    x.set("partId", e.partId);
    x.set("visible", e.visible);
    curves.call<void>("push", x);
  }
  o.set("curves", curves);
  return o;
}

val sceneInfo(const App& a) {
  const Scene& s = a.document().scene;
  val o = val::object();
  val list = val::array();
  for (const Instance& i : s.instances) {
    val x = val::object();
    x.set("id", i.id);
    x.set("modelId", i.modelId);
    x.set("position", vec3(i.position));
    x.set("orientation", angles(i.orientation));
    list.call<void>("push", x);
  }
  o.set("instances", list);
  val cam = val::object();
  cam.set("position", vec3(s.camera.position));
  cam.set("orientation", angles(s.camera.orientation));
  cam.set("zoom", s.camera.zoom);
  o.set("camera", cam);
  return o;
}

val timelineInfo(const App& a) {
  const Timeline& t = a.document().timeline;
  val o = val::object();
  o.set("fps", t.fps);
  o.set("frameCount", t.frameCount);
  val tracks = val::array();
  for (const Track& tr : t.tracks) {
    val x = val::object();
    x.set("object", tr.target.object);
    x.set("property", tr.target.property);
    val keys = val::array();
    for (const Key& k : tr.keys) {
      val y = val::object();
      y.set("frame", k.frame);
      y.set("value", k.value);
      y.set("interpolation", std::string(toName(k.interpolation)));
      y.set("tension", k.tension);
      y.set("continuity", k.continuity);
      y.set("bias", k.bias);
      keys.call<void>("push", y);
    }
    x.set("keys", keys);
    tracks.call<void>("push", x);
  }
  o.set("tracks", tracks);
  return o;
}

bool setKey(App& a, const std::string& object, const std::string& property, double frame, double value,
            const std::string& interpolation, double tension, double continuity, double bias) {
  std::optional<KeyInterpolation> kind = keyInterpolationFromName(interpolation);
  if (!kind) return a.refuse("the interpolation is 'hold', 'linear', 'ease' or 'tcb', not '" + interpolation + "'");
  Key k;
  k.value = value;
  k.interpolation = *kind;
  k.tension = tension;
  k.continuity = continuity;
  k.bias = bias;
  return a.setKey(object, property, frame, k);
}

val pathOf(const Stroke& s) {
  const StrokePath& p = s.path;
  val o = val::object();
  o.set("points", copyOf(reinterpret_cast<const double*>(p.points.data()), p.points.size() * 2,
                         "Float64Array"));
  o.set("widths", copyOf(p.widths.data(), p.widths.size(), "Float32Array"));
  o.set("alphas", copyOf(p.alphas.data(), p.alphas.size(), "Float32Array"));
  o.set("id", s.id);
  o.set("opacity", s.style.color.a);
  return o;
}

val getBrushStyle(App& a) {
  const StrokeStyle& st = a.brush().style;
  const BrushStyle& b = st.brush;
  val o = val::object();
  o.set("kind", std::string(b.kind == BrushKind::Paint ? "paint" : b.kind == BrushKind::Air ? "air" : "solid"));
  o.set("softness", b.softness);
  o.set("spacing", b.spacing);
  o.set("flowRate", b.flowRate);
  o.set("jitter", b.jitter);
  o.set("tipId", b.tipId);
  o.set("opacity", st.color.a);
  return o;
}

// Dabs of stroke i of the drawing shown (x, y, radius, opacity, angle per dab) as a Float32Array.
val shownDabs(const App& a, int i) {
  std::vector<float> d = a.shownDabs(i);
  return copyOf(d.data(), d.size(), "Float32Array");
}

// Control points (x,y pairs), widths and alphas of stroke i in drawing order, or null.
val strokePath(const App& a, int i) {
  const auto& strokes = a.document().strokes;
  if (i < 0 || std::size_t(i) >= strokes.size()) return val::null();
  return pathOf(strokes[std::size_t(i)]);
}

// The same for stroke i of the drawing shown by the last frame (extreme, in-between, camera).
val drawingPath(const App& a, int i) {
  const Stroke* s = a.shownStroke(i);
  return s ? pathOf(*s) : val::null();
}

// The project's brush tips in order: id, name and size (the PNG bytes through brushTipPng).
val brushTips(const App& a) {
  val list = val::array();
  for (const BrushTip& t : a.document().tips) {
    val x = val::object();
    x.set("id", t.id);
    x.set("name", t.name);
    x.set("width", t.width);
    x.set("height", t.height);
    list.call<void>("push", x);
  }
  return list;
}

// A copy of the tip's PNG file (for the picker's thumbnail), or null.
val brushTipPng(const App& a, const std::string& id) {
  const BrushTip* t = a.brushTip(id);
  if (!t) return val::null();
  return copyOf(reinterpret_cast<const std::uint8_t*>(t->png.data()), t->png.size(), "Uint8Array");
}

// Groups as the groups panel lists them: id, name, parent, anchor [x, y] and the spans held.
val groupList(const std::vector<PointGroup>& groups) {
  val list = val::array();
  for (const PointGroup& g : groups) {
    val x = val::object();
    x.set("id", g.id);
    x.set("name", g.name);
    x.set("parentId", g.parentId);
    x.set("anchor", doubles({g.anchor.x, g.anchor.y}));
    val spans = val::array();
    for (const GroupSpan& sp : g.spans) {
      val y = val::object();
      y.set("curveId", sp.curveId);
      y.set("from", sp.from);
      y.set("to", sp.to);
      spans.call<void>("push", y);
    }
    x.set("spans", spans);
    list.call<void>("push", x);
  }
  return list;
}

val modelGroups(const App& a, const std::string& modelId) {
  const std::vector<PointGroup>* g = a.modelGroups(modelId);
  return g ? groupList(*g) : val::null();
}

// The picked control points per curve: [{curveId, indices}], curves in drawing order.
val pointPick(const App& a) {
  val list = val::array();
  for (const PickedPoints& p : a.pointPick()) {
    val x = val::object();
    x.set("curveId", p.curveId);
    val indices = val::array();
    for (std::uint32_t i : p.indices) indices.call<void>("push", i);
    x.set("indices", indices);
    list.call<void>("push", x);
  }
  return list;
}

val deformSettings(const App& a) {
  const DeformSettings& d = a.deformSettings();
  val o = val::object();
  o.set("cellsX", d.cellsX);
  o.set("cellsY", d.cellsY);
  o.set("segments", d.segments);
  o.set("local", d.local);
  o.set("reach", d.reach);
  return o;
}

}  // namespace

EMSCRIPTEN_BINDINGS(inkbetween) {
  emscripten::class_<App> app("App");
  app.constructor<>()
      .function("init", &App::init)
      .function("pointer", &App::pointer)
      .function("frame", &App::frame)
      .function("resize", &App::resize)
      .function("setView", &App::setView)
      .function("getView", &getView)
      .function("fitToDrawing", &App::fitToDrawing)
      .function("setTool", &setTool)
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
      .function("transformSelection", &App::transformSelection)
      .function("saveProject", &App::saveProject)
      .function("loadProject", &loadProject)
      .function("newProject", &App::newProject)
      .function("documentRevision", +[](const App& a) { return double(a.documentRevision()); })
      .function("stats", &stats)
      .function("strokePath", &strokePath)
      .function("lastError", +[](const App& a) { return a.lastError(); })
      .function("canDraw", &App::canDraw)
      .function("drawingPath", &drawingPath)
      // 2.5D models
      .function("models", &models)
      .function("modelInfo", &modelInfo)
      .function("createModel", &App::createModel)
      .function("renameModel", &App::renameModel)
      .function("deleteModel", &App::deleteModel)
      .function("addPart", &App::addPart)
      .function("renamePart", &App::renamePart)
      .function("deletePart", &App::deletePart)
      .function("assignSelectionToPart", +[](App& a, std::string, std::string part) {
        return a.assignSelectionToPart(part);
      })
      .function("setCurrentPart", &App::setCurrentPart)
      .function("currentPart", +[](const App& a) { return a.currentPart(); })
      .function("addChannel", &App::addChannel)
      .function("removeChannel", &App::removeChannel)
      .function("renameChannel", &App::renameChannel)
      .function("setModelBlend", &App::setModelBlend)
      .function("selectModel", &App::selectModel)
      .function("selectedModel", +[](const App& a) { return a.selectedModel(); })
      .function("setChannel", &App::setChannel)
      .function("getChannels", &getChannels)
      .function("poseState", &poseState)
      .function("createExtreme", &App::createExtreme)
      .function("editExtreme", &App::editExtreme)
      .function("deleteExtreme", &App::deleteExtreme)
      .function("sortingOrder", &sortingOrder)
      .function("moveCurve", &App::moveCurve)
      .function("movePart", &App::movePart)
      .function("setCurveVisible", &App::setCurveVisible)
      // Scene and timeline
      .function("sceneInfo", &sceneInfo)
      .function("addInstance", &App::addInstance)
      .function("deleteInstance", &App::deleteInstance)
      .function("setProperty", &App::setProperty)
      .function("propertyValue", &App::propertyValue)
      .function("timelineInfo", &timelineInfo)
      .function("setFps", &App::setFps)
      .function("setFrameCount", &App::setFrameCount)
      .function("setKey", &setKey)
      .function("deleteKey", &App::deleteKey)
      .function("moveKey", &App::moveKey)
      .function("goToFrame", &App::goToFrame)
      .function("currentFrame", &App::currentFrame)
      .function("setCameraView", &App::setCameraView)
      .function("cameraView", &App::cameraView)
      .function("setOnion", &App::setOnion)
      // Brushes (wasm/app_brush.cpp)
      .function("setBrushStyle", &App::setBrushStyle)
      .function("getBrushStyle", &getBrushStyle)
      .function("setBrushOpacity", &App::setBrushOpacity)
      .function("setRenderQuality", &App::setRenderQuality)
      .function("renderQuality", +[](const App& a) { return a.renderQuality(); })
      .function("shownDabs", &shownDabs)
      // Brush tips (the PNG arrives as a Uint8Array: embind copies it once into a std::string)
      .function("addBrushTip", &App::addBrushTip)
      .function("renameBrushTip", &App::renameBrushTip)
      .function("removeBrushTip", &App::removeBrushTip)
      .function("brushTips", &brushTips)
      .function("brushTipPng", &brushTipPng)
      // Groups and deformation (wasm/app_groups.cpp)
      .function("setPickShape", &App::setPickShape)
      .function("pickShape", &App::pickShape)
      .function("pickedPointCount", &App::pickedPointCount)
      .function("pointPick", &pointPick)
      .function("clearPointPick", &App::clearPointPick)
      .function("transformPoints", &App::transformPoints)
      .function("pointPivot", +[](const App& a) { Vec2 p = a.pointPivot(); return doubles({p.x, p.y}); })
      .function("setPointPivot", &App::setPointPivot)
      .function("groups", +[](const App& a) { return groupList(a.groups()); })
      .function("modelGroups", &modelGroups)
      .function("saveGroup", &App::saveGroup)
      .function("restoreGroup", &App::restoreGroup)
      .function("restoredGroup", +[](const App& a) { return a.restoredGroup(); })
      .function("renameGroup", &App::renameGroup)
      .function("deleteGroup", &App::deleteGroup)
      .function("setGroupParent", &App::setGroupParent)
      .function("setGroupAnchor", &App::setGroupAnchor)
      .function("deformSettings", &deformSettings)
      .function("setDeformSettings", &App::setDeformSettings)
      .function("deformSourceReady", &App::deformSourceReady)
      .function("clearDeformSource", &App::clearDeformSource)
      .function("toolMessage", +[](const App& a) { return a.toolMessage(); });
  // Skeletons and posing (wasm/bindings_skeleton.cpp)
  bindSkeleton(app);
}
