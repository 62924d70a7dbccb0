// Level 3: the Group tool's point pick and transform, named groups and their hierarchy, the
// Deform tool's settings.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

void bindGroups(StudioClass& c) {
  c.function("setPickShape", +[](Page& p, std::string shape) { return toJs(p.studio.setPickShape(shape)); })
      .function("pickShape", +[](const Page& p) { return toJs(p.studio.pickShape()); })
      .function("pickedPointCount", +[](const Page& p) { return int(p.studio.pickedPointCount()); })
      .function("pointPick", +[](const Page& p) { return toJs(p.studio.pointPick()); })
      .function("clearPointPick", +[](Page& p) { p.studio.clearPointPick(); })
      .function("transformPoints", +[](Page& p, double dx, double dy, double rotate, double sx, double sy) {
        return toJs(p.studio.transformPoints(dx, dy, rotate, sx, sy));
      })
      .function("pointPivot", +[](const Page& p) { return toJs(p.studio.pointPivot()); })
      .function("setPointPivot", +[](Page& p, double x, double y) { return toJs(p.studio.setPointPivot(x, y)); })
      .function("groups", +[](const Page& p) { return toJs(p.studio.groups()); })
      .function("modelGroups", +[](const Page& p, std::string model) { return toJs(p.studio.modelGroups(model)); })
      .function("saveGroup", +[](Page& p, std::string name, bool exclusive) {
        return toJs(p.studio.saveGroup(name, exclusive));
      })
      .function("restoreGroup", +[](Page& p, std::string id) { return toJs(p.studio.restoreGroup(id)); })
      .function("restoredGroup", +[](const Page& p) { return p.studio.restoredGroup(); })
      .function("renameGroup", +[](Page& p, std::string id, std::string name) { return toJs(p.studio.renameGroup(id, name)); })
      .function("deleteGroup", +[](Page& p, std::string id) { return toJs(p.studio.deleteGroup(id)); })
      .function("setGroupParent", +[](Page& p, std::string id, std::string parent) {
        return toJs(p.studio.setGroupParent(id, parent));
      })
      .function("setGroupAnchor", +[](Page& p, std::string id, double x, double y) {
        return toJs(p.studio.setGroupAnchor(id, x, y));
      })
      .function("setGroupLimits", +[](Page& p, std::string id, bool on, double lo, double hi) {
        return toJs(p.studio.setGroupLimits(id, on, lo, hi));
      })
      .function("reachWithGroups", +[](Page& p, std::string instance, double fx, double fy, double tx, double ty) {
        return toJs(p.studio.reachWithGroups(instance, fx, fy, tx, ty));
      })
      .function("setGroupChainLength", +[](Page& p, double n) { return toJs(p.studio.setGroupChainLength(n)); })
      .function("groupChainLength", +[](const Page& p) { return int(p.studio.groupChainLength()); })
      .function("setGroupAngle", +[](Page& p, std::string instance, std::string group, double degrees) {
        return toJs(p.studio.setGroupAngle(instance, group, degrees));
      })
      .function("hierarchyInstance", +[](const Page& p, std::string model) { return p.studio.hierarchyInstance(model); })
      .function("deformSettings", +[](const Page& p) { return toJs(p.studio.deformSettings()); })
      .function("setDeformSettings", +[](Page& p, double cx, double cy, double segments, bool local, double reach) {
        return toJs(p.studio.setDeformSettings(cx, cy, segments, local, reach));
      })
      .function("deformSourceReady", +[](const Page& p) { return p.studio.deformSourceReady(); })
      .function("clearDeformSource", +[](Page& p) { p.studio.clearDeformSource(); })
      .function("toolMessage", +[](const Page& p) { return p.studio.toolMessage(); });
}

}  // namespace ink
