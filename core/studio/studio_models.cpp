// The studio's 2.5D model calls: models, parts, channels, the channel sliders, extremes and the
// drawing order of the extreme edited. Each edit is one Editor edit; the studio keeps which
// model is selected and where its sliders stand.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <unordered_map>

#include "core/studio/studio.hpp"
#include "core/studio/studio_names.hpp"

namespace ink {
namespace {

bool sameCoords(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-9) return false;
  return true;
}

/// A position in a drawing order: a whole number from 0.
Result<std::size_t> orderPosition(double position) {
  if (!(std::isfinite(position) && position >= 0 && position == std::floor(position) && position < 1e9))
    return refuse("a position in the drawing order is a whole number from 0");
  return std::size_t(position);
}

/// Stroke ids are a letter and a counter ("s9", "s10"): a shorter one was drawn earlier.
bool drawnEarlier(std::string_view a, std::string_view b) {
  return a.size() != b.size() ? a.size() < b.size() : a < b;
}

/// #rrggbb of a straight sRGB colour (its alpha left out: a swatch shows the hue). Written by
/// hand: the panel's order lists every curve's colour at every edit.
std::string hexColour(const Rgba& c) {
  auto byte = [](float v) { return std::isfinite(v) ? int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)) : 0; };
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(7, '#');
  const int bytes[3] = {byte(c.r), byte(c.g), byte(c.b)};
  for (int i = 0; i < 3; ++i) {
    text[std::size_t(1 + 2 * i)] = kDigits[bytes[i] >> 4];
    text[std::size_t(2 + 2 * i)] = kDigits[bytes[i] & 15];
  }
  return text;
}

}  // namespace

std::optional<ModelInfo> Studio::modelInfo(const std::string& modelId) const {
  const DocumentModel* m = model(modelId);
  if (!m) return std::nullopt;
  return infoOf(*m);
}

Result<std::string> Studio::createModel(const std::string& name, bool fromSelection) {
  Result<std::string> r = editor_.createModel(name, fromSelection);
  if (r) {
    selected_ = r.value();
    playhead_.setCameraView(false);
    sliders_.forget(r.value());
  }
  return done(r);
}

Result<> Studio::renameModel(const std::string& modelId, const std::string& name) {
  return done(editor_.renameModel(modelId, name));
}

Result<> Studio::deleteModel(const std::string& modelId) {
  if (modelId == selected_ && !editor_.target().isSketch()) editor_.setTarget(DrawingRef{});
  return done(editor_.deleteModel(modelId));
}

Result<std::string> Studio::addPart(const std::string& modelId, const std::string& name) {
  return done(editor_.addPart(modelId, name));
}

Result<> Studio::renamePart(const std::string& modelId, const std::string& partId, const std::string& name) {
  return done(editor_.renamePart(modelId, partId, name));
}

Result<> Studio::deletePart(const std::string& modelId, const std::string& partId) {
  return done(editor_.deletePart(modelId, partId));  // the editor lets go of it as the current part
}

Result<> Studio::assignSelectionToPart(const std::string& partId) {
  return done(editor_.assignSelectionToPart(partId));
}

void Studio::setCurrentPart(const std::string& partId) {
  editor_.setCurrentPart(partId);
  touch();
}

Result<std::string> Studio::addChannel(const std::string& modelId, const std::string& name, double min, double max,
                                       double defaultValue) {
  return done(editor_.addChannel(modelId, name, min, max, defaultValue));
}

Result<> Studio::removeChannel(const std::string& modelId, const std::string& channelId) {
  return done(editor_.removeChannel(modelId, channelId));
}

Result<> Studio::renameChannel(const std::string& modelId, const std::string& channelId, const std::string& name) {
  return done(editor_.renameChannel(modelId, channelId, name));
}

Result<> Studio::setModelBlend(const std::string& modelId, std::string_view blend) {
  Result<BlendMode> b = blendModeNamed(blend);
  if (!b) return b.refusal();
  return done(editor_.setModelBlend(modelId, b.value()));
}

Result<> Studio::selectModel(const std::string& modelId) {
  touch();
  if (modelId.empty()) {
    selected_.clear();
    editor_.setTarget(DrawingRef{});
    return {};
  }
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  // Off another model's drawing first: sync() follows the drawing edited, and would take the
  // selection back to that model.
  if (!editor_.target().isSketch() && editor_.target().modelId != modelId) editor_.setTarget(DrawingRef{});
  selected_ = modelId;
  playhead_.setCameraView(false);
  sync();
  editExtremeAt(*m);
  return {};
}

void Studio::editExtremeAt(const DocumentModel& m) {
  const std::vector<double>& c = sliders_.valuesOf(m);
  for (const Extreme& e : m.extremes) {
    if (sameCoords(e.coords, c)) {
      if (!(editor_.target() == DrawingRef{m.id, e.id})) editor_.setTarget(DrawingRef{m.id, e.id});
      return;
    }
  }
  // Between extremes the tools draw on the in-between (the first edit makes it an extreme).
  if (!editor_.targetInbetween(m.id, c) && !editor_.target().isSketch()) editor_.setTarget(DrawingRef{});
}

Result<> Studio::setChannel(const std::string& channelId, double value) {
  const DocumentModel* m = model(selected_);
  if (!m) return refuse("no model selected");
  Result<double> set = sliders_.set(*m, channelId, value);
  if (!set) return set.refusal();
  playhead_.setCameraView(false);
  editExtremeAt(*m);
  touch();
  return {};
}

SliderState Studio::sliders() const {
  SliderState p;
  const DocumentModel* m = model(selected_);
  if (!m) return p;
  p.model = m->id;
  p.coords = sliders_.peek(*m);
  const DrawingRef& t = editor_.target();
  if (t.modelId == m->id && !editor_.onInbetween()) p.editing = t.extremeId;
  if (!m->extremes.empty()) {
    if (nearestModel_ != m->id || nearestRevision_ != documentRevision()) {
      nearestOf_.build(*m);
      nearestModel_ = m->id;
      nearestRevision_ = documentRevision();
    }
    const std::size_t nearest = nearestOf_.linear(p.coords).nearest;
    if (nearest < m->extremes.size()) p.nearest = m->extremes[nearest].id;
  }
  return p;
}

Result<std::string> Studio::createExtreme() {
  const DocumentModel* m = model(selected_);
  if (!m) return refuse("no model selected");
  Result<std::string> r = editor_.createExtreme(m->id, sliders_.valuesOf(*m));
  if (r) playhead_.setCameraView(false);
  return done(r);
}

Result<> Studio::editExtreme(const std::string& extremeId) {
  const DocumentModel* m = model(selected_);
  // An extreme of another model selects that model.
  if (!m || !m->extremeIndex(extremeId)) m = modelOfExtreme(document(), extremeId);
  if (!m || !editor_.setTarget(DrawingRef{m->id, extremeId})) return refuse("no extreme " + extremeId);
  selected_ = m->id;
  playhead_.setCameraView(false);
  sync();
  touch();
  return {};
}

Result<> Studio::deleteExtreme(const std::string& extremeId) {
  if (!model(selected_)) return refuse("no model selected");
  Result<> r = done(editor_.deleteExtreme(selected_, extremeId));
  if (const DocumentModel* m = model(selected_); r && m) editExtremeAt(*m);
  return r;
}

std::optional<SortingOrder> Studio::sortingOrder() const {
  const DrawingRef& t = editor_.target();
  const DocumentModel* m = model(t.modelId);
  if (!m || editor_.targetCurves().empty()) return std::nullopt;
  SortingOrder order;
  order.extreme = t.extremeId;
  // Each curve's part and place in it (the first part naming it, as Model::partOf), found once:
  // the order is rebuilt at every edit of a model of hundreds of curves.
  struct InPart {
    const Part* part;
    std::size_t at;
  };
  std::unordered_map<std::string_view, InPart> parts;
  for (const Part& p : m->parts) {
    order.parts.push_back({p.id, p.name});
    for (std::size_t k = 0; k < p.curveIds.size(); ++k) parts.try_emplace(p.curveIds[k], InPart{&p, k});
  }
  const std::vector<Stroke>& curves = editor_.targetCurves();
  // Curves in no part are numbered by when they were drawn: ranks from one sort of their indices.
  std::vector<std::uint32_t> loose;
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (parts.empty() || !parts.contains(curves[i].id)) loose.push_back(std::uint32_t(i));
  std::sort(loose.begin(), loose.end(),
            [&](std::uint32_t a, std::uint32_t b) { return drawnEarlier(curves[a].id, curves[b].id); });
  std::vector<std::uint32_t> looseRank(curves.size(), 0);
  for (std::size_t k = 0; k < loose.size(); ++k)  // the same id twice: both take the first's number
    looseRank[loose[k]] = k > 0 && curves[loose[k]].id == curves[loose[k - 1]].id ? looseRank[loose[k - 1]] : std::uint32_t(k);
  order.curves.reserve(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Stroke& c = curves[i];
    const auto in = parts.empty() ? parts.end() : parts.find(c.id);
    const Part* p = in == parts.end() ? nullptr : in->second.part;
    std::string name = p ? p->name + " " + std::to_string(in->second.at + 1) : "curve " + std::to_string(looseRank[i] + 1);
    order.curves.push_back({c.id, p ? p->id : std::string(), c.visible, std::move(name), hexColour(c.style.color)});
  }
  return order;
}

Result<> Studio::moveCurve(const std::string& curveId, double position) {
  Result<std::size_t> at = orderPosition(position);
  if (!at) return at.refusal();
  return done(editor_.moveCurveInOrder(editor_.target(), curveId, at.value()));
}

Result<> Studio::movePart(const std::string& partId, double position) {
  Result<std::size_t> at = orderPosition(position);
  if (!at) return at.refusal();
  return done(editor_.movePartInOrder(editor_.target(), partId, at.value()));
}

Result<> Studio::setCurveVisible(const std::string& curveId, bool visible) {
  return done(editor_.setCurveVisible(editor_.target(), curveId, visible));
}

}  // namespace ink
