// App: the level 3 calls of the page (the Group tool's point pick and its numeric transform,
// named groups and their hierarchy, the Deform tool's settings). The Editor checks and makes
// every edit; this adapts names and numbers from the page and refuses what the page cannot mean
// (an in-between or the camera's picture has no points to pick), with nothing changed.
#include <cmath>

#include "wasm/app.hpp"

namespace ink {
namespace {

const char* kNotEditable =
    "there is no drawing to edit here: pick an extreme (Pose) or leave the camera view";

/// A whole number within int range, as the deformation's counts must be.
bool wholeNumber(double v) { return std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e6; }

}  // namespace

bool App::setPickShape(const std::string& shape) {
  if (shape != "lasso" && shape != "box") return refuse("the pick shape is 'lasso' or 'box', not '" + shape + "'");
  editor_.setPickShape(shape == "box" ? PickShape::Box : PickShape::Lasso);
  lastError_.clear();
  return true;
}

std::string App::pickShape() const { return editor_.pickShape() == PickShape::Box ? "box" : "lasso"; }
int App::pickedPointCount() const { return int(editor_.pickedPointCount()); }
const PointPick& App::pointPick() const { return editor_.pointPick(); }
void App::clearPointPick() { editor_.clearPointPick(); }

bool App::transformPoints(double dx, double dy, double rotateDeg, double scaleX, double scaleY) {
  if (!canDraw()) return refuse(kNotEditable);
  return done(editor_.transformPoints(dx, dy, rotateDeg, scaleX, scaleY));
}

Vec2 App::pointPivot() const { return editor_.pointPivot(); }

bool App::setPointPivot(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return refuse("the pivot needs finite numbers");
  if (editor_.pointPick().empty()) return refuse("nothing is picked: pick control points with the Group tool first");
  editor_.setPointPivot({x, y});
  lastError_.clear();
  return true;
}

const std::vector<PointGroup>& App::groups() const { return editor_.groups(); }

const std::vector<PointGroup>* App::modelGroups(const std::string& modelId) const {
  if (modelId.empty()) return &editor_.document().groups;
  const DocumentModel* m = model(modelId);
  return m ? &m->groups : nullptr;
}

std::string App::saveGroup(const std::string& name, bool exclusive) {
  if (!canDraw()) { refuse(kNotEditable); return {}; }
  auto r = editor_.saveGroup(name, exclusive);
  return done(r) ? r.value() : std::string();
}

bool App::restoreGroup(const std::string& groupId) {
  if (!canDraw()) return refuse(kNotEditable);
  return done(editor_.restoreGroup(groupId));
}

const std::string& App::restoredGroup() const { return editor_.restoredGroup(); }

bool App::renameGroup(const std::string& groupId, const std::string& name) {
  return done(editor_.renameGroup(groupId, name));
}
bool App::deleteGroup(const std::string& groupId) { return done(editor_.deleteGroup(groupId)); }
bool App::setGroupParent(const std::string& childId, const std::string& parentId) {
  return done(editor_.setGroupParent(childId, parentId));
}

bool App::setGroupAnchor(const std::string& groupId, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return refuse("the anchor needs finite numbers");
  return done(editor_.setGroupAnchor(groupId, {x, y}));
}

const DeformSettings& App::deformSettings() const { return editor_.deformSettings(); }

bool App::setDeformSettings(double cellsX, double cellsY, double segments, bool local, double reach) {
  if (!wholeNumber(cellsX) || !wholeNumber(cellsY) || !wholeNumber(segments))
    return refuse("the cells and segments are whole numbers");
  DeformSettings s;
  s.cellsX = int(cellsX);
  s.cellsY = int(cellsY);
  s.segments = int(segments);
  s.local = local;
  s.reach = reach;
  return done(editor_.setDeformSettings(s));
}

bool App::deformSourceReady() const { return editor_.deformSourceReady(); }
void App::clearDeformSource() { editor_.clearDeformSource(); }
const std::string& App::toolMessage() const { return editor_.lastToolMessage(); }

}  // namespace ink
