#include "core/anim/rigged_model.hpp"

// Placeholder so everything links; the rigged evaluation is being written.
namespace ink {

struct RiggedModel::State {
  std::vector<std::string> ids;
};

RiggedModel::RiggedModel() : s_(std::make_unique<State>()) {}
RiggedModel::~RiggedModel() = default;
RiggedModel::RiggedModel(RiggedModel&&) noexcept = default;
RiggedModel& RiggedModel::operator=(RiggedModel&&) noexcept = default;

void RiggedModel::build(const Model&) {}
bool RiggedModel::rigged() const { return false; }
std::size_t RiggedModel::curveCount() const { return 0; }
const std::vector<std::string>& RiggedModel::viewIds() const { return s_->ids; }
void RiggedModel::partViews(const Instance&, const Camera&, std::vector<PartView>& out) { out.clear(); }
std::vector<ScreenBone> RiggedModel::screenBones(const Instance&, const Camera&) { return {}; }
std::size_t RiggedModel::evaluateInto(const Instance&, const Camera&, double, std::vector<std::size_t>&,
                                      std::vector<Stroke>&, std::size_t) {
  return 0;
}

}  // namespace ink
