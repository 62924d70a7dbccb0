// The Editor's level 2 commands: the rest skeleton, bindings, order overrides and posing.
// Placeholder so everything links; the commands are being written.
#include "core/edit/editor_state.hpp"

namespace ink {

namespace {
EditResult notYet() { return {false, "Skeletons are not available yet.", ""}; }
const std::string kNone;
}  // namespace

const std::string& Editor::selectedBone() const { return kNone; }
void Editor::selectBone(std::string) {}
EditResult Editor::addBone(const std::string&, const std::string&, Vec2, Vec2, std::string) { return notYet(); }
EditResult Editor::renameBone(const std::string&, const std::string&, std::string) { return notYet(); }
EditResult Editor::deleteBone(const std::string&, const std::string&) { return notYet(); }
EditResult Editor::setBoneParent(const std::string&, const std::string&, const std::string&) { return notYet(); }
EditResult Editor::setBoneRest(const std::string&, const std::string&, double, BoneAngles) { return notYet(); }
EditResult Editor::setBoneLimits(const std::string&, const std::string&, const JointLimits&) { return notYet(); }
EditResult Editor::bindToBone(const std::string&, const std::string&, const std::string&, const std::string&) {
  return notYet();
}
EditResult Editor::setBindingWeights(const std::string&, const std::string&, const std::string&, const std::string&,
                                     std::vector<WeightKnot>) {
  return notYet();
}
EditResult Editor::unbind(const std::string&, const std::string&, const std::string&) { return notYet(); }
EditResult Editor::addOrderOverride(const std::string&, OrderOverride) { return notYet(); }
EditResult Editor::removeOrderOverride(const std::string&, const std::string&) { return notYet(); }
void Editor::setShowWeights(bool) {}
bool Editor::showWeights() const { return false; }
void Editor::setPoseContext(std::string, double) {}
std::optional<BoneAngles> Editor::bonePoseAt(const std::string&, const std::string&, double) const {
  return std::nullopt;
}
EditResult Editor::poseBone(const std::string&, const std::string&, BoneAngles, double, KeyInterpolation) {
  return notYet();
}
EditResult Editor::reachFor(const std::string&, const std::string&, std::size_t, Vec2, double) { return notYet(); }
void Editor::setIkChainLength(std::size_t) {}
std::size_t Editor::ikChainLength() const { return 1; }
std::vector<BonePose> Editor::poseAt(const std::string&, double) const { return {}; }
EditResult Editor::pastePose(const std::string&, const std::vector<BonePose>&, double) { return notYet(); }
EditResult Editor::createPartExtreme(const std::string&, const std::string&, double) { return notYet(); }

}  // namespace ink
