// App: the 2.5D model calls of the page (models, parts, channels, the channel sliders,
// extremes and the sorting order), each one Editor edit plus the page's view state (which
// model is selected, where its sliders stand).
#include <cmath>

#include "core/model/inbetween.hpp"
#include "wasm/app.hpp"

namespace ink {
namespace {

bool sameCoords(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i] - b[i]) > 1e-9) return false;
  }
  return true;
}

}  // namespace

bool App::done(const Result<>& r) {
  lastError_ = r.ok() ? std::string() : r.error();
  sync();
  return r.ok();
}

const DocumentModel* App::model(const std::string& modelId) const {
  if (modelId.empty()) return nullptr;
  for (const DocumentModel& m : editor_.document().models) {
    if (m.id == modelId) return &m;
  }
  return nullptr;
}

void App::sync() {
  const DrawingRef& t = editor_.target();
  // Undo/redo of a drawing edit re-targets its drawing: follow it.
  if (!t.isSketch() && t.modelId != selected_) selected_ = t.modelId;
  const DocumentModel* m = model(selected_);
  if (!m) {
    selected_.clear();
    return;
  }
  std::vector<double>& c = coords_[m->id];
  if (c.size() != m->channels.size()) c = m->defaultCoords();
  if (!t.isSketch()) {
    if (auto e = m->extremeIndex(t.extremeId)) c = m->extremes[*e].coords;
  }
}

std::string App::createModel(const std::string& name, bool fromSelection) {
  auto r = editor_.createModel(name, fromSelection);
  if (!r) { done(r); return {}; }
  selected_ = r.value();
  cameraView_ = false;
  coords_.erase(r.value());
  done(r);
  return r.value();
}

bool App::renameModel(const std::string& id, const std::string& name) { return done(editor_.renameModel(id, name)); }
bool App::deleteModel(const std::string& id) {
  if (id == selected_ && !editor_.target().isSketch()) editor_.setTarget(DrawingRef{});
  return done(editor_.deleteModel(id));
}

std::string App::addPart(const std::string& modelId, const std::string& name) {
  auto r = editor_.addPart(modelId, name);
  return done(r) ? r.value() : std::string();
}
bool App::renamePart(const std::string& modelId, const std::string& partId, const std::string& name) {
  return done(editor_.renamePart(modelId, partId, name));
}
bool App::deletePart(const std::string& modelId, const std::string& partId) {
  if (editor_.currentPart() == partId) editor_.setCurrentPart({});
  return done(editor_.deletePart(modelId, partId));
}
bool App::assignSelectionToPart(const std::string& partId) { return done(editor_.assignSelectionToPart(partId)); }
void App::setCurrentPart(const std::string& partId) { editor_.setCurrentPart(partId); }
const std::string& App::currentPart() const { return editor_.currentPart(); }

std::string App::addChannel(const std::string& modelId, const std::string& name, double min, double max,
                            double defaultValue) {
  auto r = editor_.addChannel(modelId, name, min, max, defaultValue);
  return done(r) ? r.value() : std::string();
}
bool App::removeChannel(const std::string& modelId, const std::string& channelId) {
  return done(editor_.removeChannel(modelId, channelId));
}

bool App::renameChannel(const std::string& modelId, const std::string& channelId, const std::string& name) {
  return done(editor_.renameChannel(modelId, channelId, name));
}
bool App::setModelBlend(const std::string& modelId, const std::string& blend) {
  if (blend != "linear" && blend != "smooth") {
    lastError_ = "the blend is 'linear' or 'smooth', not '" + blend + "'";
    return false;
  }
  return done(editor_.setModelBlend(modelId, blend == "smooth" ? BlendMode::Smooth : BlendMode::Linear));
}

bool App::selectModel(const std::string& modelId) {
  if (modelId.empty()) {
    selected_.clear();
    editor_.setTarget(DrawingRef{});
    return true;
  }
  const DocumentModel* m = model(modelId);
  if (!m) { lastError_ = "no model " + modelId; return false; }
  selected_ = modelId;
  cameraView_ = false;
  sync();
  editExtremeAt(*m);
  return true;
}

/// Edits the extreme at the sliders' values, if one sits there; else nothing is edited.
void App::editExtremeAt(const Model& m) {
  const std::vector<double>& c = coords_[m.id];
  for (const Extreme& e : m.extremes) {
    if (sameCoords(e.coords, c)) {
      editor_.setTarget(DrawingRef{m.id, e.id});
      return;
    }
  }
  editor_.setTarget(DrawingRef{});
}

bool App::setChannel(const std::string& channelId, double value) {
  const DocumentModel* m = model(selected_);
  if (!m || !std::isfinite(value)) { lastError_ = m ? "not a number" : "no model selected"; return false; }
  auto i = m->channelIndex(channelId);
  if (!i) { lastError_ = "no channel " + channelId; return false; }
  const Channel& ch = m->channels[*i];
  if (ch.periodic()) value = std::fmod(std::fmod(value, 360.0) + 360.0, 360.0);
  else value = std::fmin(ch.max, std::fmax(ch.min, value));
  cameraView_ = false;
  coords_[m->id][*i] = value;
  editExtremeAt(*m);
  lastError_.clear();
  return true;
}

PoseState App::poseState() const {
  PoseState p;
  const DocumentModel* m = model(selected_);
  if (!m) return p;
  p.modelId = m->id;
  auto c = coords_.find(m->id);
  p.coords = c != coords_.end() && c->second.size() == m->channels.size() ? c->second : m->defaultCoords();
  const DrawingRef& t = editor_.target();
  if (t.modelId == m->id) p.editing = t.extremeId;
  if (!m->extremes.empty()) {
    if (nearestModel_ != m->id || nearestRevision_ != editor_.documentRevision()) {
      nearestOf_.build(*m);
      nearestModel_ = m->id;
      nearestRevision_ = editor_.documentRevision();
    }
    const std::size_t nearest = nearestOf_.linear(p.coords).nearest;
    if (nearest < m->extremes.size()) p.nearest = m->extremes[nearest].id;
  }
  return p;
}

std::string App::createExtreme() {
  const DocumentModel* m = model(selected_);
  if (!m) { lastError_ = "no model selected"; return {}; }
  auto r = editor_.createExtreme(m->id, coords_[m->id]);
  cameraView_ = false;
  return done(r) ? r.value() : std::string();
}

bool App::editExtreme(const std::string& extremeId) {
  const DocumentModel* m = model(selected_);
  // An extreme of another model selects that model.
  if (!m || !m->extremeIndex(extremeId)) {
    for (const DocumentModel& other : editor_.document().models) {
      if (other.extremeIndex(extremeId)) m = &other;
    }
  }
  if (!m || !editor_.setTarget(DrawingRef{m->id, extremeId})) {
    lastError_ = "no extreme " + extremeId;
    return false;
  }
  selected_ = m->id;
  cameraView_ = false;
  sync();
  lastError_.clear();
  return true;
}

bool App::deleteExtreme(const std::string& extremeId) {
  const DocumentModel* m = model(selected_);
  if (!m) { lastError_ = "no model selected"; return false; }
  bool ok = done(editor_.deleteExtreme(m->id, extremeId));
  if (ok && (m = model(selected_))) editExtremeAt(*m);
  return ok;
}

std::vector<OrderEntry> App::sortingOrder() const {
  std::vector<OrderEntry> out;
  const DocumentModel* m = model(editor_.target().modelId);
  if (!m) return out;
  for (const Stroke& c : editor_.targetCurves()) {
    const Part* p = m->partOf(c.id);
    out.push_back({c.id, p ? p->id : std::string(), c.visible});
  }
  return out;
}

bool App::moveCurve(const std::string& curveId, int position) {
  if (position < 0) { lastError_ = "negative position"; return false; }
  return done(editor_.moveCurveInOrder(editor_.target(), curveId, std::size_t(position)));
}
bool App::movePart(const std::string& partId, int position) {
  if (position < 0) { lastError_ = "negative position"; return false; }
  return done(editor_.movePartInOrder(editor_.target(), partId, std::size_t(position)));
}
bool App::setCurveVisible(const std::string& curveId, bool visible) {
  return done(editor_.setCurveVisible(editor_.target(), curveId, visible));
}

}  // namespace ink
