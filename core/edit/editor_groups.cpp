// The Editor's level 3 commands: the point pick, its numeric transform, named groups with
// their hierarchy, and the deformation settings.
#include <cmath>

#include "core/edit/editor_state.hpp"

namespace ink {

namespace {
EditResult notYet() { return {false, "not available yet", {}}; }
}  // namespace

void Editor::setPickShape(PickShape shape) { s_->ctx.pickShape = shape; }
PickShape Editor::pickShape() const { return s_->ctx.pickShape; }
const PointPick& Editor::pointPick() const { return s_->ctx.pick(); }
std::size_t Editor::pickedPointCount() const { return pointCount(s_->ctx.pick()); }
void Editor::setPointPick(PointPick pick) { s_->ctx.setPick(std::move(pick)); }
void Editor::clearPointPick() { s_->ctx.setPick({}); }

EditResult Editor::transformPoints(double, double, double, double, double) { return notYet(); }
Vec2 Editor::pointPivot() const { return s_->ctx.pointPivot.value_or(Vec2(0)); }
void Editor::setPointPivot(Vec2 p) {
  if (std::isfinite(p.x) && std::isfinite(p.y)) s_->ctx.pointPivot = p;
}

const std::vector<PointGroup>& Editor::groups() const { return s_->ctx.doc.groups; }
EditResult Editor::saveGroup(std::string, bool) { return notYet(); }
EditResult Editor::restoreGroup(const std::string&) { return notYet(); }
const std::string& Editor::restoredGroup() const { return s_->ctx.restoredGroup; }
EditResult Editor::renameGroup(const std::string&, std::string) { return notYet(); }
EditResult Editor::deleteGroup(const std::string&) { return notYet(); }
EditResult Editor::setGroupParent(const std::string&, const std::string&) { return notYet(); }
EditResult Editor::setGroupAnchor(const std::string&, Vec2) { return notYet(); }

const DeformSettings& Editor::deformSettings() const { return s_->ctx.doc.deform; }
EditResult Editor::setDeformSettings(const DeformSettings&) { return notYet(); }
bool Editor::deformSourceReady() const { return false; }
void Editor::clearDeformSource() {}
const std::string& Editor::lastToolMessage() const { return s_->ctx.toolMessage; }

}  // namespace ink
